// Track observables of several samples side by side (paper §4, figs. 11–14): the number of
// HT tracks per event, the track length in λ_I and the angle ψ to the incoming hadron, per
// sample and beam energy, as normalised distributions and means with statistical errors.
// The first sample is the reference of the ratios and relative differences.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <span>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "core/features.h"
#include "io/tracks_csv.h"
#include "analysis/compare_stats.h"

namespace sdhcal::report {

/// One LABEL=FEATURES.csv:TRACKS.csv item. A label may repeat (e.g. one item per energy):
/// its files are read in turn into the same sample.
struct CompareInput {
  std::string label;
  std::string features;  ///< features CSV (sdhcal reco --features)
  std::string tracks;    ///< tracks CSV of the same reco run (sdhcal reco --tracks)
};

/// One item of a --samples list, split at its first '='.
struct LabelledItem {
  std::string item;   ///< the whole item, trimmed (for messages)
  std::string label;  ///< before the '=', trimmed, never empty
  std::string value;  ///< after the '=', trimmed
};

/// The error for a bad --samples item: "--samples: bad item 'ITEM' (WHY; expected EXPECTED)".
std::invalid_argument BadSampleItem(const std::string& item, const std::string& why,
                                    const std::string& expected);

/// Splits a --samples list "LABEL=VALUE,…" into its non-empty items. Throws
/// std::invalid_argument (BadSampleItem with `expected`) for an item without '=' or with an
/// empty label, and for a list without items.
std::vector<LabelledItem> SplitSampleList(const std::string& text, const std::string& expected);

/// Parses "LABEL=F.csv:T.csv,LABEL=…". Throws std::invalid_argument naming the bad item
/// (missing '=' or ':', empty parts, more than one ':').
std::vector<CompareInput> ParseCompareInputs(const std::string& text);

/// The three observables, in figure order.
enum class Observable { kTracks = 0, kLength = 1, kAngle = 2 };
inline constexpr int kNumObservables = 3;

struct CompareConfig {
  int max_tracks = 40;              ///< track-count histogram 0 … max_tracks (last bin: ≥)
  double length_bin_lambda = 0.2;   ///< track-length bin width, λ_I
  double length_max_lambda = 10.0;  ///< length axis end, λ_I (last bin holds the overflow)
  double angle_bin_deg = 5.0;       ///< ψ bin width, degrees (ψ is 0 … 90°)
  double angle_max_deg = 90.0;
  std::string particle;             ///< only events of this particle column value ("" = all)
  /// Only events with more hits than this (−1 = all): e.g. 500 keeps the hadron showers of
  /// a real run that mixes them with muons (run 715480, docs/SIMULATION.md).
  int64_t nhit_above = -1;
};

/// One observable of one sample at one energy.
struct ObservableData {
  BinnedCounts hist;
  RunningMean mean;
};

/// A sample at one beam energy.
struct SampleEnergy {
  double energy_gev = 0;
  int64_t events = 0;
  int64_t tracks = 0;
  std::array<ObservableData, kNumObservables> obs;
  const ObservableData& at(Observable o) const { return obs[static_cast<int>(o)]; }
};

/// Everything measured, by sample (label order of first appearance) and beam energy.
struct CompareResult {
  std::vector<std::string> labels;  ///< labels[0] is the reference
  std::vector<double> energies;     ///< union over samples, ascending
  std::vector<std::map<double, SampleEnergy>> samples;  ///< per label: energy → data
  /// The data of label `s` at `energy_gev`, or nullptr when that sample lacks the energy.
  const SampleEnergy* Find(size_t s, double energy_gev) const;
};

/// Accumulates events (features plus their tracks) into the result, one sample at a time.
class CompareAccumulator {
 public:
  explicit CompareAccumulator(const CompareConfig& config) : config_(config) {}
  /// Adds one event of sample `label` (created on first use): its track count, and each
  /// track's length_lambda and angle_deg. Events of another particle than
  /// config.particle, or with config.nhit_above hits or fewer, are skipped.
  void Add(const std::string& label, const EventFeatures& event,
           std::span<const TrackRecord> tracks);
  /// The result so far (energies sorted).
  CompareResult Result() const;

 private:
  SampleEnergy NewCell(double energy_gev) const;
  CompareConfig config_;
  CompareResult result_;
};

/// Reads every input (features and tracks files in step: the tracks of an event follow the
/// order of the features rows, as `sdhcal reco` writes them) into a CompareResult. Throws
/// InputError on a malformed file or when a tracks file does not match its features file
/// (a track count differs, or tracks are left over), std::invalid_argument on a bad config.
CompareResult ReadCompareSamples(const std::vector<CompareInput>& inputs,
                                 const CompareConfig& config = {});

/// One plotted distribution: per bin the normalised fraction (binomial error) and the
/// ratio to the reference (NaN unless both bins have entries).
struct DistributionSeries {
  std::vector<double> lo, hi;
  std::vector<int64_t> counts;
  std::vector<Measured> fraction;
  std::vector<Measured> ratio;
};

/// Normalises `h` to unit area (fraction = n_b / N, σ = √(p(1−p)/N)) and divides by the
/// normalised `reference` bin by bin (Ratio: independent samples; NaN where either bin is
/// empty, since an empty bin has no binomial error). `reference` may be null (ratios NaN).
/// Both must have the same binning (std::invalid_argument otherwise).
DistributionSeries NormalisedWithRatio(const BinnedCounts& h, const BinnedCounts* reference);

}  // namespace sdhcal::report
