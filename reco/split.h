// Stage 6a (not in the paper; issue 32): a cleaned track candidate is split where it has a
// gap of layers without clusters that looks like a vertex. At a hadron's inelastic
// interaction the leading secondary often goes on within a few degrees, so one Hough line
// holds two particles; the interaction's products fill the layers around the vertex with
// dense clusters, which isolation removes, so the line's candidates stop for a layer or more
// there, with hits next to the line. A MIP that is not detected in a layer leaves that layer
// empty near the line instead: such a gap is kept inside the track, so that splitting does not
// bias the efficiency maps (a gap of an inefficient layer would otherwise split its tracks
// more often than they cross it efficiently). A gap longer than max_gap_layers always splits:
// a MIP in the clear misses three layers in a row with probability (1 − ε)^3 ≈ 1e-4.
#pragma once

#include <vector>

#include "reco/clustering.h"

namespace sdhcal {

/// Gap splitting. enabled = false gives the paper's algorithm (one candidate per peak).
struct SplitConfig {
  bool enabled = true;     ///< --ht_split (off in configs/hough_paper.flags)
  int max_gap_layers = 2;  ///< a gap of more layers without a track cluster always splits
  /// A shorter gap (≥ 1 layer) splits when a cluster of one of its layers lies within this
  /// distance (cm, in the layer's plane) of the straight line joining the clusters on either
  /// side of the gap.
  double activity_radius_cm = 2.0;
};

/// Cuts *track (cluster indices ascending, so by layer) at its vertex-like gaps (above) into
/// *pieces, keeping the pieces with at least min_clusters clusters, in layer order; the other
/// pieces' clusters go back to the pool. Disabled: *pieces holds one piece, *track's clusters
/// (swapped in: *track is left with unspecified contents). The pieces' buffers are reused
/// from call to call.
void SplitAtGaps(const Clusters& clusters, const SplitConfig& config, int min_clusters,
                 std::vector<int>* track, std::vector<std::vector<int>>* pieces);

/// Removes from *piece the clusters that a track already holds (owner[c] ≥ 0: the growth of
/// an earlier piece of the same candidate may have taken them); returns whether at least
/// min_clusters remain.
bool TakeUnowned(const std::vector<int>& owner, int min_clusters, std::vector<int>* piece);

}  // namespace sdhcal
