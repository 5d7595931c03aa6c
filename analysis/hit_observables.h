// Hit-level observables of a sample of events (the physicist's data/MC comparison, issue 13):
// the number of hits, the threshold fractions, the longitudinal and radial profiles, fired
// layers and hits per fired layer, accumulated event by event in bounded memory, and their
// χ² / Kolmogorov distances to a reference sample. Computation only (no plotting): the
// figures and tables are report/hit_comparison_report.h.
//
// Units and conventions: lengths in cm, layers 0-based (k = 0 … n_layers − 1), pad centres
// at x = (i + 0.5) · pad_pitch (Geometry::X). Per-event distributions count events; hit
// distributions count hits.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/event.h"
#include "core/geometry.h"
#include "io/hit_io.h"
#include "analysis/compare_stats.h"

namespace sdhcal::report {

/// Binning of the histograms. Every sample of one comparison must use the same config.
struct HitObservablesConfig {
  int nhit_bin = 10;                 ///< Nhit histogram bin width, hits
  int nhit_max = 5000;               ///< Nhit axis end (the last bin holds the overflow)
  double radial_max_cm = 40.0;       ///< radial profile range [0, max) in bins of 1 pad pitch;
                                     ///< hits farther out are counted in radial_overflow()
  double per_fired_layer_bin = 0.25;  ///< hits-per-fired-layer bin width
  double per_fired_layer_max = 30.0;  ///< its axis end (the last bin holds the overflow)

  /// Throws std::invalid_argument naming the field when a width or range is not positive or
  /// a range is not a whole number of bins' worth (nhit_max < nhit_bin).
  void Validate() const;
};

/// The histogram-type observables, in figure order.
enum class HitObservable {
  kNhit = 0,             ///< hits per event (events per Nhit bin)
  kThresholds,           ///< hits per threshold level 1, 2, 3 (the N1/N2/N3 fractions)
  kLayerProfile,         ///< hits per layer k (longitudinal profile)
  kFiredLayers,          ///< fired layers per event
  kEventMeanLayer,       ///< per event, the mean layer of its hits
  kRadial,               ///< hits per distance r from the event's barycentre axis
  kHitsPerFiredLayer,    ///< per event, Nhit / fired layers
  kThreshold2VsLayer,    ///< N2/N in layer k
  kThreshold3VsLayer,    ///< N3/N in layer k
};
inline constexpr int kNumHitObservables = 9;

/// File stem of an observable: "nhit", "thresholds", "layer_profile", "fired_layers",
/// "event_mean_layer", "radial", "hits_per_fired_layer", "n2_fraction_vs_layer",
/// "n3_fraction_vs_layer".
std::string HitObservableName(HitObservable o);

/// Accumulates the observables of one sample. Add events in any order, or fill several
/// accumulators (e.g. one per thread or file) and Merge them: the numbers do not depend on
/// how the events were split, except for the last bits of the per-event means (merging
/// adds sums in another order).
class HitObservables {
 public:
  /// Throws std::invalid_argument when `config` is invalid (HitObservablesConfig::Validate).
  explicit HitObservables(const Geometry& geometry, const HitObservablesConfig& config = {});

  /// Adds one event. Hits must lie inside the geometry (the hit readers guarantee it); a hit
  /// outside, or a threshold other than 1 … 3, throws std::out_of_range. An event without hits
  /// counts as an event with Nhit = 0 and no fired layer; it enters no per-event mean-layer,
  /// radial or hits-per-fired-layer entry.
  void Add(const Event& event);
  /// Adds every count of `other`; throws std::invalid_argument when the geometry or config
  /// differ.
  void Merge(const HitObservables& other);

  const Geometry& geometry() const { return geometry_; }
  const HitObservablesConfig& config() const { return config_; }

  // --- scalar observables ----------------------------------------------------------------
  int64_t events() const { return events_; }
  int64_t hits() const { return hits_; }
  /// Hits at threshold level t = 1, 2, 3 (a hit counts at its highest level only).
  int64_t hits_at_threshold(int t) const;
  /// Mean Nhit per event (error σ/√n); NaN when empty.
  Measured MeanNhit() const { return nhit_mean_.ToMeasured(); }
  /// RMS of Nhit: the sample standard deviation (n − 1); NaN for fewer than 2 events.
  double RmsNhit() const { return nhit_mean_.StdDev(); }
  /// RmsNhit / mean Nhit.
  double RelativeRmsNhit() const;
  /// RmsNhit with the Gaussian-approximation error RMS/√(2(n − 1)).
  Measured RmsNhitMeasured() const;
  /// RelativeRmsNhit with the errors of RMS and mean added in quadrature (relative).
  Measured RelativeRmsNhitMeasured() const;
  /// N_t / N over the whole sample, t = 1, 2, 3 (binomial error); NaN when no hits.
  Measured ThresholdFraction(int t) const;
  /// Mean number of fired layers (layers with ≥ 1 hit) per event, error σ/√n.
  Measured MeanFiredLayers() const { return fired_mean_.ToMeasured(); }
  /// Mean layer k of all hits of the sample (0-based), error σ_k/√N_hits.
  Measured MeanHitLayer() const;
  /// Mean over events (with hits) of the event's mean hit layer, error σ/√n.
  Measured MeanEventMeanLayer() const { return event_layer_mean_.ToMeasured(); }
  /// Mean distance of the hits to their event's barycentre axis, cm (hits beyond
  /// radial_max_cm included), error σ/√N_hits.
  Measured MeanHitRadius() const;
  /// Mean over events (with hits) of Nhit / fired layers, error σ/√n.
  Measured MeanHitsPerFiredLayer() const { return per_layer_mean_.ToMeasured(); }

  // --- profiles ------------------------------------------------------------------------
  /// Mean hits per event in layer k (error √N_k / n_events), k = 0 … n_layers − 1.
  std::vector<Measured> LayerProfile() const;
  /// N_t / N in layer k with binomial errors (NaN for a layer without hits), t = 1, 2, 3.
  std::vector<Measured> ThresholdFractionByLayer(int t) const;
  /// Hits per event per radial bin (error √N_b / n_events). Bin b covers
  /// [b · pad_pitch, (b + 1) · pad_pitch) cm of distance r to the event's barycentre axis:
  /// the line parallel to z through (x̄, ȳ), the unweighted mean of the event's pad centres.
  std::vector<Measured> RadialProfile() const;
  /// Hits farther than the last radial bin's upper edge.
  int64_t radial_overflow() const { return radial_overflow_; }

  /// The histogram behind a distribution-type observable (kNhit, kThresholds, kLayerProfile,
  /// kFiredLayers, kEventMeanLayer, kRadial, kHitsPerFiredLayer): entries are events or hits
  /// as the observable says. For kThreshold2VsLayer / kThreshold3VsLayer (not
  /// distributions) throws std::invalid_argument.
  const BinnedCounts& Histogram(HitObservable o) const;

 private:
  Geometry geometry_;
  HitObservablesConfig config_;
  int64_t events_ = 0;
  int64_t hits_ = 0;
  int64_t sum_layer_ = 0, sum_layer2_ = 0;  // Σk, Σk² over hits (exact)
  double sum_r_ = 0, sum_r2_ = 0;           // Σr, Σr² over hits, cm
  int64_t radial_overflow_ = 0;
  std::vector<std::array<int64_t, 3>> layer_threshold_hits_;  // [k][t − 1]
  RunningMean nhit_mean_, fired_mean_, event_layer_mean_, per_layer_mean_;
  std::array<BinnedCounts, kNumHitObservables> hist_;  // distributions (index HitObservable)
  std::vector<uint8_t> layer_fired_;                   // scratch for Add (per layer)
};

/// One observable of a sample against the reference: the χ² (ShapeChi2 for distributions,
/// PointsChi2 for the threshold fractions against layer) and the Kolmogorov distance
/// (distributions only; NaN otherwise).
struct HitObservableComparison {
  Chi2 chi2;
  double ks = kNaN;
};

/// Compares observable `o` of `sample` to `reference` (same geometry and config; throws
/// std::invalid_argument otherwise). kLayerProfile and kRadial compare the shapes of the
/// hit distributions over layers and radii; kThresholds the N1:N2:N3 shape.
HitObservableComparison CompareHitObservable(const HitObservables& sample,
                                             const HitObservables& reference, HitObservable o);

/// Streams the events of hit file `path` (.csv, .h5, .slcio; OpenHitReader with `options`)
/// with more than `nhit_above` hits (−1: every event) into observables: the first
/// `max_events` of them, or all for 0. Memory stays bounded.
/// Throws InputError naming the file on a missing or malformed file. When
/// `dropped_out_of_geometry` is given, it receives the number of hits the reader skipped as
/// outside the geometry (OutOfGeometry::kDrop; 0 under kError, which throws instead).
HitObservables ReadHitObservables(const std::string& path, const Geometry& geometry,
                                  const HitObservablesConfig& config,
                                  const HitReaderOptions& options, int64_t max_events,
                                  uint64_t* dropped_out_of_geometry = nullptr,
                                  int64_t nhit_above = -1);

/// One sample of a comparison: a name, its file and its observables.
struct HitSample {
  std::string name;
  std::string path;
  HitObservables observables;
  uint64_t dropped_out_of_geometry = 0;  ///< hits the reader skipped (not in observables)
};

/// One row of the comparison table: a scalar observable of a sample, its ratio to the
/// reference (samples[0]) and the reference comparison of the observable's distribution.
struct HitSummaryRow {
  std::string sample;
  std::string observable;  ///< e.g. "mean_nhit", "n2_fraction" (HitSummary lists them)
  Measured value;
  Measured ratio;          ///< value / reference value (NaN for the reference itself)
  Chi2 chi2;               ///< of the distribution behind the observable (NaN: none)
  double ks = kNaN;        ///< Kolmogorov distance of that distribution (NaN: none)
};

/// The table, sample by sample, rows in this order: events, hits, dropped_out_of_geometry
/// (no ratio), mean_nhit, rms_nhit,
/// rms_over_mean_nhit, n1_fraction, n2_fraction, n3_fraction, mean_fired_layers,
/// mean_hit_layer, mean_event_mean_layer, mean_hit_radius_cm, mean_hits_per_fired_layer,
/// n2_fraction_vs_layer, n3_fraction_vs_layer (the last two: no value, χ² only).
/// The χ² and KS columns are empty (NaN) for the reference.
std::vector<HitSummaryRow> HitSummary(const std::vector<HitSample>& samples);

}  // namespace sdhcal::report
