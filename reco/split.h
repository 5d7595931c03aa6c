// Stage 6a (not in the paper; issue 32): a cleaned track candidate is split where it has a
// gap of layers without clusters. At a hadron's inelastic interaction the leading secondary
// often goes on within a few degrees, so one Hough line holds two particles; the interaction's
// products fill the layers around the vertex with dense clusters, which isolation removes, so
// the line's candidates stop for a few layers there. A MIP in the clear misses three layers in
// a row with probability (1 − ε)^3 ≈ 1e-4 (ε ≈ 0.96), so a gap longer than that is a vertex or
// the line leaving one particle for another.
#pragma once

#include <vector>

#include "reco/clustering.h"

namespace sdhcal {

/// Gap splitting. enabled = false gives the paper's algorithm (one candidate per peak).
struct SplitConfig {
  bool enabled = false;    ///< --ht_split
  int max_gap_layers = 2;  ///< split where more than this many layers in a row have no cluster
};

/// Cuts *track (cluster indices ascending, so by layer) at every run of more than
/// max_gap_layers layers without a track cluster, into *pieces, keeping the pieces with at
/// least min_clusters clusters, in layer order; the other pieces' clusters go back to the
/// pool. Disabled: *pieces holds one piece, *track's clusters (swapped in: *track is left with
/// unspecified contents). The pieces' buffers are reused from call to call.
void SplitAtGaps(const Clusters& clusters, const SplitConfig& config, int min_clusters,
                 std::vector<int>* track, std::vector<std::vector<int>>* pieces);

}  // namespace sdhcal
