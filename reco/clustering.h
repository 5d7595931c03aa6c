// Stage 1 of the reconstruction (paper §2.2, SPEC §3.1): 8-connected clusters of hits per layer.
#pragma once

#include <cstdint>
#include <vector>

#include "core/event.h"
#include "core/geometry.h"
#include "reco/hits_by_layer.h"

namespace sdhcal {

/// Hits of one layer that touch by an edge or a corner. Positions in cm.
struct Cluster {
  int layer = 0;                   ///< layer k, 0-based
  double x_cm = 0;                 ///< unweighted barycentre of the pad centres along x
  double y_cm = 0;                 ///< unweighted barycentre along y
  double z_cm = 0;                 ///< layer position z = k · layer pitch
  int n_hits = 0;                  ///< number of hits (pads)
  int size_i = 0;                  ///< transverse extent along x in pads: max i − min i + 1
  int size_j = 0;                  ///< transverse extent along y in pads: max j − min j + 1
  int n_threshold[3] = {0, 0, 0};  ///< hits whose highest threshold is exactly 1, 2, 3
  int hit_begin = 0;  ///< this cluster's hits are Clusters::hit_index[hit_begin, hit_end)
  int hit_end = 0;
};

/// The clusters of one event, ordered by layer; within a layer by their first hit in input
/// order. Reused across events (Clear keeps the capacity).
struct Clusters {
  std::vector<Cluster> clusters;
  std::vector<int> hit_index;    ///< indices into Event::hits, grouped by cluster
  std::vector<int> layer_begin;  ///< clusters of layer k: [layer_begin[k], layer_begin[k + 1])
  /// The same barycentres (cm) and hit counts as columns, x_cm[c] = clusters[c].x_cm …, for
  /// loops over many clusters (the growth tests 8 at a time). Filled by BuildClusters; empty
  /// (size() ≠ clusters' size) when the clusters were made otherwise.
  std::vector<double> x_cm, y_cm, z_cm;
  std::vector<int32_t> n_hits;

  int size() const { return static_cast<int>(clusters.size()); }
  const Cluster& operator[](int c) const { return clusters[c]; }
  /// First cluster of layer k (k may be n_layers, giving the end). k is clamped to the range.
  int LayerBegin(int k) const;
  void Clear();
};

/// The columns of a Clusters (cm, hits), indexed by cluster.
struct ClusterColumns {
  const double* x_cm;
  const double* y_cm;
  const double* z_cm;
  const int32_t* n_hits;
};

/// The columns of `clusters`: its own when BuildClusters filled them, else copies made in
/// *copy (clusters made by hand, in tests). Valid while both live.
ClusterColumns Columns(const Clusters& clusters, Clusters* copy);

/// Caller-owned buffers for BuildClusters, one per thread. Between calls every `occupied`
/// byte is 0: each layer's clustering clears the pads it marked.
struct ClusterScratch {
  std::vector<uint8_t> occupied;  ///< per pad of one layer (one-pad border): 1 = not yet clustered
  std::vector<int32_t> grid_hit;  ///< hit index of each marked pad's first copy
  HitsByLayer by_layer;           ///< the hits' order, layer by layer
  std::vector<uint32_t> cells;    ///< grid cell of each hit of the order
  std::vector<uint32_t> stack;    ///< cells waiting to be visited by the growth
};

/// Groups the hits of `event` into 8-connected clusters per layer and fills *out.
/// A repeated pad (the same i, j, k twice; the readers reject these) joins the cluster of its
/// first copy and counts in n_hits, but the barycentre and sizes use distinct pads.
/// Throws std::invalid_argument if a hit lies outside `geometry`. An empty event gives no
/// clusters.
void BuildClusters(const Event& event, const Geometry& geometry, ClusterScratch* scratch,
                   Clusters* out);

}  // namespace sdhcal
