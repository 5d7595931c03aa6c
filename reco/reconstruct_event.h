// The Hough-transform reconstruction of one event (paper §2.2, SPEC §3), chaining the
// stages top to bottom. Stateless apart from the caller-owned scratch: thread-safe with one
// RecoScratch per thread.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "core/event.h"
#include "core/features.h"
#include "core/geometry.h"
#include "reco/clustering.h"
#include "reco/hough_accumulator.h"
#include "reco/hough_binning.h"
#include "reco/hough_peaks.h"
#include "reco/observables.h"
#include "reco/reco_config.h"
#include "reco/second_transform.h"
#include "reco/stage_times.h"
#include "reco/track.h"
#include "reco/zy_index.h"

namespace sdhcal {

/// Everything reconstructed in one event. Reuse one per thread: Clear keeps the capacity,
/// so a warm EventReco allocates nothing.
struct EventReco {
  Clusters clusters;                ///< all clusters, by layer
  std::vector<int> candidates;      ///< isolated clusters (MIP candidates), ascending
  std::vector<int> owner;           ///< per cluster: index of the track holding it, or −1
  std::vector<int> track_clusters;  ///< cluster indices of all tracks, track after track
  std::vector<Track> tracks;        ///< in acceptance order (decreasing (z, x) peak votes)
  IncomingDirection incoming;       ///< direction of the incoming hadron (first 10 layers)
  int shower_start = -1;            ///< 0-based layer, −1 if none
  EventFeatures features;           ///< SPEC §3.9 (particle and energy left empty)

  /// The clusters of track t, ascending.
  std::span<const int> TrackClusters(int t) const {
    return {track_clusters.data() + tracks[t].cluster_begin,
            static_cast<size_t>(tracks[t].cluster_end - tracks[t].cluster_begin)};
  }
  void Clear();
};

/// How far a peak of the first transform went through steps 5–7 (the first that stopped it,
/// or kAccepted). `sdhcal evaluate --breakdown` reads it to say where a segment was lost.
enum class PeakOutcome : uint8_t {
  kFewPoints,     ///< fewer than min_votes unused candidates within ±collect_rho_bins
  kNotConfirmed,  ///< no (z, y) peak among its clusters (step 5)
  kCleanedAway,   ///< topological cleaning left fewer than min_clusters (step 6)
  kFitFailed,     ///< the straight-line fit failed (step 7)
  kTrimmedAway,   ///< the optional trimming left too few clusters or no fit (step 6c)
  kAccepted,      ///< became EventReco::tracks[track]
};

/// One peak's passage through steps 5–7, for studies (RecoDiagnostics::peak_traces).
struct PeakTrace {
  HoughPeak peak;
  PeakOutcome outcome = PeakOutcome::kFewPoints;
  /// Clusters collected at the peak (cluster indices, ascending; after the (z, y) selection
  /// when it passed).
  std::vector<int> points;
  /// The candidate (a piece of it when split) after cleaning, before growth (empty when
  /// stopped before it). A split peak has one trace per piece.
  std::vector<int> cleaned;
  int track = -1;            ///< index into EventReco::tracks when accepted
};

/// Optional outputs of ReconstructEvent for displays and studies, filled only when asked
/// for (a null RecoDiagnostics* costs nothing).
struct RecoDiagnostics {
  /// The (z, x) accumulator of the first transform (points = EventReco::candidates in order).
  HoughAccumulator zx_accumulator;
  /// Its θ and ρ axes (engaged once filled).
  std::optional<HoughBinning> zx_binning;
  /// The candidate peaks found in it, in decreasing votes (before any track is accepted).
  std::vector<HoughPeak> zx_peaks;
  /// Every peak of zx_peaks in the order tried, with where it stopped.
  std::vector<PeakTrace> peak_traces;
};

/// Per-thread buffers: internal to ReconstructEvent, not outputs (see RecoDiagnostics).
struct RecoScratch {
  ClusterScratch cluster;
  HoughAccumulator first;
  ZyIndex zy_index;  ///< the (z, y) transform of all candidates (speeds up step 5)
  SecondTransformScratch second;
  LayerProfile profile;
  std::vector<double> z, x, y;
  std::vector<HoughPeak> peaks;
  std::vector<int> points;
  std::vector<int> track;
  std::vector<std::vector<int>> pieces;  ///< the cleaned candidate's pieces (SplitAtGaps)
  std::vector<int> cleaned;              ///< a piece before growth (kept for diagnostics)
  std::vector<uint8_t> used;
  /// Binnings built for the last config/geometry seen (rebuilt when those change).
  std::unique_ptr<HoughBinning> zx_binning, zy_binning;
  HoughConfig binning_config;
  double binning_width_x = 0, binning_width_y = 0, binning_pitch = 0;
};

/// Reconstructs `event` into *out. Steps: clusters → isolation → (z, x) transform and peaks
/// → per peak, in decreasing votes: collect unused clusters (±1 ρ bin), (z, y) transform,
/// topological cleaning, fit, growth, observables → features. The config must have passed
/// ValidateRecoConfig for this geometry. Throws std::invalid_argument for a hit outside the
/// geometry. With a non-null `diagnostics`, the (z, x) accumulator, its binning and its peaks
/// are copied there. With a non-null `times`, each stage's time is added there.
void ReconstructEvent(const Event& event, const Geometry& geometry, const RecoConfig& config,
                      RecoScratch* scratch, EventReco* out, RecoDiagnostics* diagnostics = nullptr,
                      RecoStageTimes* times = nullptr);

/// Convenience form returning a fresh EventReco.
EventReco ReconstructEvent(const Event& event, const Geometry& geometry, const RecoConfig& config,
                           RecoScratch* scratch);

}  // namespace sdhcal
