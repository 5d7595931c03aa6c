// Optional stage 6c (not in the paper; off by default): outlier trimming of a fitted track.
// Removes clusters lying far from the fitted line, refitting until none is left, so that a
// track does not keep clusters of another particle taken in by the ±1-bin collections or by
// growth. docs/RECO.md gives its measured effect.
#pragma once

#include <vector>

#include "reco/clustering.h"
#include "reco/track_fit.h"

namespace sdhcal {

/// Trimming settings. max_distance_cm = 0 disables the stage (the paper's algorithm).
struct TrimConfig {
  double max_distance_cm = 0;  ///< drop clusters farther than this from the line (3D), cm
  int max_iterations = 10;     ///< safety bound on drop-and-refit passes
};

/// Removes from *track (sorted cluster indices, kept sorted) the clusters whose barycentre
/// is farther than max_distance_cm from the line of *fit (DistanceToLine), refits (*fit),
/// and repeats until nothing is removed. Does nothing when disabled or when *fit is not ok.
/// Returns the number of clusters removed.
int TrimTrack(const Clusters& clusters, const TrimConfig& config, double pad_pitch_cm,
              std::vector<int>* track, TrackFit* fit);

}  // namespace sdhcal
