// Stage 6 (paper §2.2, SPEC §3.6): topological cleaning of a track candidate.
#pragma once

#include <vector>

#include "reco/clustering.h"

namespace sdhcal {

/// Defaults are the paper's §2.2 values.
struct CleaningConfig {
  int layer_window = 3;      ///< look at the 3 layers before and after a cluster (§2.2)
  int min_neighbours = 2;    ///< keep a cluster with at least 2 other track clusters there
  /// Count other clusters in the cluster's own layer as neighbours. The paper says "the 3
  /// adjacent layers located before and after", i.e. not its own layer (default false);
  /// true gives SPEC §3.6's literal |Δk| ≤ 3.
  bool count_same_layer = false;
  /// Drop the track when fewer remain. SPEC §3.6 and the paper: 7; the default 6 (issue 32,
  /// docs/RECO.md "The finder"): with gap splitting and trimming, a 7-layer segment that
  /// misses one layer still makes its track, at 99 %+ of the paper's purity.
  int min_clusters = 6;
};

/// Removes from *track (cluster indices into `clusters`) every cluster with fewer than
/// min_neighbours other track clusters within ±layer_window layers, repeating until stable
/// (each pass judges all clusters against the same set, so the result does not depend on
/// the order). Returns true when at least min_clusters remain.
bool CleanTrack(const Clusters& clusters, const CleaningConfig& config, std::vector<int>* track);

}  // namespace sdhcal
