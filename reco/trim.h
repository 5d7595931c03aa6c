// Stage 6c (not in the paper; on by default since issue 32, off in configs/hough_paper.flags):
// trimming of a fitted track. Removes clusters lying far from the fitted line, refitting until
// none is left, so that a track does not keep clusters of another particle taken in by the
// ±1-bin collections or by growth; then the large clusters at its ends. docs/RECO.md gives
// the measured effect.
#pragma once

#include <vector>

#include "reco/clustering.h"
#include "reco/track_fit.h"

namespace sdhcal {

/// Trimming settings. max_distance_cm = 0 disables the stage (the paper's algorithm).
struct TrimConfig {
  /// Drop clusters farther than this from the line (3D), cm; 0: off (the paper). The default
  /// 0.75 cm (issue 32, docs/RECO.md): a line passes within half a pad of the centre of a pad
  /// it crosses in x and in y, so a MIP's cluster lies within √2 × 0.52 = 0.74 cm of it.
  double max_distance_cm = 0.75;
  int max_iterations = 10;  ///< safety bound on drop-and-refit passes
  /// End trimming (issue 32), 0: off. A track's first and last clusters with more hits than
  /// this are dropped, up to end_max_clusters from each end: a MIP leaves 1–2 pads per layer
  /// (multiplicity ≈ 1.8), while a line that runs on past its particle's end picks up the
  /// larger clusters of the interaction's products or of a stopping particle (measured with
  /// `evaluate --breakdown`: most foreign hits of matched tracks sit in their end clusters).
  int end_max_hits = 1;
  int end_max_clusters = 2;
};

/// Removes from *track (sorted cluster indices, kept sorted) the clusters whose barycentre
/// is farther than max_distance_cm from the line of *fit (DistanceToLine), refits (*fit),
/// and repeats until nothing is removed. Does nothing when disabled or when *fit is not ok.
/// Then drops the end clusters of end trimming (when on), never below min_clusters (it
/// cleans a track's ends, it does not drop tracks) and never at an end in layer 0 or
/// last_layer (there the particle entered or left the detector; it did not stop or
/// interact), and refits once. Returns the number of clusters removed.
int TrimTrack(const Clusters& clusters, const TrimConfig& config, double pad_pitch_cm,
              std::vector<int>* track, TrackFit* fit, int min_clusters = 0, int last_layer = -1);

}  // namespace sdhcal
