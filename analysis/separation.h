// Electron/pion separation with HT tracks (paper §3.3, fig. 10 `fig:elecTrack`): an EM
// shower has almost no track segments, a hadronic one has several. The selection "at least
// N tracks" tags a hadron; its e− rejection and π− efficiency are measured per beam energy.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/features.h"
#include "analysis/compare_stats.h"

namespace sdhcal::report {

/// A published reference point of the selection (paper §3.3).
struct SeparationReference {
  double energy_gev = 0;
  double electron_rejection = 0;  ///< fraction of e− showers with fewer than 1 track
  double hadron_efficiency = 0;   ///< fraction of π− showers with at least 1 track (a lower bound)
};

struct SeparationConfig {
  /// The selection: an event with at least min_tracks HT tracks is tagged hadronic
  /// (paper §3.3: 1). Must be ≥ 1.
  int min_tracks = 1;
  std::string electron = "e-";  ///< particle column value of the EM sample
  std::string hadron = "pi-";   ///< particle column value of the hadron sample
  /// Energies drawn in the track-count figure (fig. 10 shows 10, 30 and 50 GeV). Empty: every
  /// energy that has both species. Energies missing from the data are skipped.
  std::vector<double> figure_energies_gev;
  /// Largest N shown in the rejection/efficiency scan table (N = 1 … scan_max_tracks).
  int scan_max_tracks = 5;
  /// The paper's numbers (§3.3): "requiring at least one track segment rejects 99 % (97 %) of
  /// electromagnetic showers while keeping more than 95 % (99 %) of the hadronic showers at
  /// 10 (50) GeV". They apply to min_tracks = 1.
  std::vector<SeparationReference> paper = {{10, 0.99, 0.95}, {50, 0.97, 0.99}};
};

/// The track-count distribution of one (particle, beam energy) sample.
struct TrackCountSample {
  std::string particle;
  double energy_gev = 0;
  int64_t events = 0;
  std::vector<int64_t> counts;  ///< counts[n]: events with exactly n tracks (n = 0 … max)
  /// Events with at least n tracks.
  int64_t AtLeast(int n) const;
  /// Mean number of tracks per event with its standard error.
  Measured MeanTracks() const;
};

/// The selection at one beam energy where both species were measured.
struct SeparationPoint {
  double energy_gev = 0;
  Fraction electron_rejection;  ///< e− events with fewer than min_tracks tracks
  Fraction hadron_efficiency;   ///< π− events with at least min_tracks tracks
};

struct SeparationResult {
  int min_tracks = 1;
  /// Every (particle, energy) found, sorted by particle then energy. Events with an empty
  /// particle column are grouped under "".
  std::vector<TrackCountSample> samples;
  /// Energies with both species, ascending.
  std::vector<SeparationPoint> points;
  /// The same selection for N = 1 … scan_max_tracks: scan[k] has min_tracks = k + 1.
  std::vector<std::vector<SeparationPoint>> scan;

  /// The sample of (particle, energy), or nullptr.
  const TrackCountSample* Find(const std::string& particle, double energy_gev) const;
};

/// The paper's reference point at `energy_gev` (exact match), or nullptr; always nullptr
/// unless min_tracks = 1 (the paper quotes the ≥ 1 track selection only).
const SeparationReference* PaperReference(const SeparationConfig& config, int min_tracks,
                                          double energy_gev);

/// Fraction of the sample's events with at least n tracks (binomial error, Wilson interval).
Fraction FractionWithTracks(const TrackCountSample& sample, int n);

/// Most HT tracks an event may have here. The track-count distribution has one bin per
/// count, in memory, in track_counts.csv, the JSON and the figure; a real shower has fewer
/// than 50 tracks, so a larger count is a corrupt row (before this bound, one row with
/// ntracks=1e8 ran for minutes at 5 GB and wrote 3 GB).
inline constexpr int kMaxSeparationTracks = 1000;

/// Why `f` cannot enter the track-count distribution ("event 1 of run 7 has 2000 HT tracks,
/// outside 0 … 1000 (a corrupt features row?)"), or "". `sdhcal separation` checks every row
/// with it while it still knows the file and the row.
std::string SeparationRowProblem(const EventFeatures& f);

/// Counts tracks per (particle, beam energy) and evaluates the selection. Beam energies are
/// matched exactly (they are copied from the run metadata). Throws std::invalid_argument if
/// config.min_tracks < 1 or an event has a negative track count or more than
/// kMaxSeparationTracks (naming the run and event).
SeparationResult ComputeSeparation(const std::vector<EventFeatures>& features,
                                   const SeparationConfig& config = {});

}  // namespace sdhcal::report
