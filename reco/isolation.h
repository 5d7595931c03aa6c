// Stage 2 (paper §2.2, SPEC §3.2): isolated small clusters, the MIP candidates fed to the
// Hough transform. The dense shower core is removed here.
#pragma once

#include <vector>

#include "reco/clustering.h"

namespace sdhcal {

/// Isolation cuts. Defaults are the paper's §2.2 values.
struct IsolationConfig {
  int max_hits = 4;               ///< keep clusters with fewer than 5 hits (§2.2: "< 5 hits")
  double half_window_cm = 5.0;    ///< the 10 cm × 10 cm square: |Δx|, |Δy| < 5 cm (§2.2)
  int max_neighbours = 2;         ///< reject if more than 2 other clusters lie in the square
  int dense_neighbour_hits = 5;   ///< reject if a cluster in the square has more than 5 hits
};

/// Appends to *candidates (cleared first) the indices of the clusters that pass isolation,
/// in increasing order. Neighbours are all other clusters of the same layer, whatever their
/// size. No clusters give no candidates.
void SelectIsolated(const Clusters& clusters, const IsolationConfig& config,
                    std::vector<int>* candidates);

}  // namespace sdhcal
