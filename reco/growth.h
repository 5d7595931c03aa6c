// Stage 6b (SPEC §3.6b, from the original SDHCAL code, not in the paper's text): grow a
// cleaned track with nearby unassigned small clusters, refitting until nothing changes.
#pragma once

#include <span>
#include <vector>

#include "reco/clustering.h"
#include "reco/track_fit.h"

namespace sdhcal {

/// Growth settings. enabled = false gives the paper's literal algorithm.
struct GrowthConfig {
  bool enabled = true;             ///< --ht_grow (SPEC §3.6b)
  int max_cluster_hits = 4;        ///< only clusters of fewer than 5 hits are added
  /// 3D distance from the cluster barycentre to the line. The original code's 2 cm
  /// (configs/hough_paper.flags) took clusters of other particles: a third of the foreign
  /// hits of matched tracks and clusters of segments found later (`evaluate --breakdown`);
  /// the default 0.75 cm, the trimming distance, only gives back the clusters of a long line
  /// whose votes drifted out of the ±1 ρ bins of its peak (issue 32).
  double max_distance_cm = 0.75;
  int layer_margin = 2;            ///< layers within ±2 of the track's ends, or inside it
  int max_iterations = 20;         ///< safety bound on add-and-refit passes
};

/// 3D distance (cm) from the point (x, y, z) to the line x(z), y(z) of `fit`.
double DistanceToLine(const TrackFit& fit, double x_cm, double y_cm, double z_cm);

/// Adds to *track every cluster c with owner[c] < 0 (unassigned), not already in the track,
/// with at most max_cluster_hits hits, within max_distance_cm of the fitted line and in a
/// layer within [first − layer_margin, last + layer_margin]; then refits (*fit) and repeats
/// until nothing is added. *track must be sorted ascending and stays so. Does nothing when
/// disabled or when *fit is not ok. Returns the number of clusters added.
int GrowTrack(const Clusters& clusters, const GrowthConfig& config, double pad_pitch_cm,
              std::span<const int> owner, std::vector<int>* track, TrackFit* fit);

}  // namespace sdhcal
