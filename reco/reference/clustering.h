// The reference clustering and isolation (paper §2.2, SPEC §3.1–3.2), part of the reference
// reconstruction (reconstruct_reference.h) that the fast ones (reco/clustering,
// reco/isolation) must match exactly: a per-pad 32-bit stamp grid, a depth-first growth that
// tests the 8 neighbours one by one, and the O(n²) window count per layer. These are the
// project's implementations before issue 18 sped them up. Written for reading, not speed.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/event.h"
#include "core/geometry.h"
#include "reco/clustering.h"
#include "reco/isolation.h"

namespace sdhcal::reference {

/// The old ClusterScratch: a stamp grid of one layer.
struct ClusterScratch {
  std::vector<uint32_t> grid;      ///< per-pad stamp of one layer (padded by one pad each side)
  std::vector<uint32_t> grid_hit;  ///< hit index stored at each grid cell
  std::vector<int> order;          ///< hit indices sorted by layer (counting sort)
  std::vector<int> layer_count;
  std::vector<int> stack;
  uint32_t stamp = 0;  ///< grid cells equal to `stamp` are occupied in this layer
};

namespace detail {

// The hits in (k, j, i) order (ties, a pad listed twice, in input order): s->order lists hit
// indices layer by layer, s->layer_count[k] is where layer k starts. The reconstruction
// depends on the set of hits only, not on the order a file lists them in.
inline void SortByLayer(const Event& event, const Geometry& geometry, ClusterScratch* s) {
  const int n_layers = geometry.n_layers;
  const int n_hits = static_cast<int>(event.hits.size());
  s->layer_count.assign(n_layers + 1, 0);
  for (const Hit& h : event.hits) {
    if (!geometry.Contains(h.i, h.j, h.k)) {
      throw std::invalid_argument("event " + std::to_string(event.event) + ": hit (" +
                                  std::to_string(h.i) + "," + std::to_string(h.j) + "," +
                                  std::to_string(h.k) + ") is outside the geometry");
    }
    ++s->layer_count[h.k + 1];
  }
  for (int k = 0; k < n_layers; ++k) s->layer_count[k + 1] += s->layer_count[k];
  s->order.resize(n_hits);
  // layer_count[k] is now the start of layer k; use a moving cursor copy.
  s->stack.assign(s->layer_count.begin(), s->layer_count.end());
  for (int h = 0; h < n_hits; ++h) s->order[s->stack[event.hits[h].k]++] = h;
  const auto pad = [&](int h) { return event.hits[h].j << 8 | event.hits[h].i; };
  for (int k = 0; k < n_layers; ++k) {
    std::stable_sort(s->order.begin() + s->layer_count[k], s->order.begin() + s->layer_count[k + 1],
                     [&](int a, int b) { return pad(a) < pad(b); });
  }
}

// The 8-connected cluster of layer k grown from hit `seed` over the pads stamped `occupied`
// (each visited pad is set to 0); its hits are appended to out->hit_index.
inline Cluster GrowCluster(const Event& event, const Geometry& geometry, int k, int seed,
                           int stride, uint32_t occupied, ClusterScratch* s, Clusters* out) {
  const Hit& hs = event.hits[seed];
  const int seed_cell = (hs.j + 1) * stride + (hs.i + 1);
  Cluster c;
  c.layer = k;
  c.z_cm = geometry.Z(k);
  c.hit_begin = static_cast<int>(out->hit_index.size());
  int min_i = hs.i, max_i = hs.i, min_j = hs.j, max_j = hs.j;
  long sum_i = 0, sum_j = 0;
  s->grid[seed_cell] = 0;
  s->stack.clear();
  s->stack.push_back(seed_cell);
  while (!s->stack.empty()) {
    const int cell = s->stack.back();
    s->stack.pop_back();
    const int hit = static_cast<int>(s->grid_hit[cell]);
    const Hit& h = event.hits[hit];
    out->hit_index.push_back(hit);
    sum_i += h.i;
    sum_j += h.j;
    min_i = std::min<int>(min_i, h.i);
    max_i = std::max<int>(max_i, h.i);
    min_j = std::min<int>(min_j, h.j);
    max_j = std::max<int>(max_j, h.j);
    ++c.n_threshold[std::clamp<int>(h.threshold, 1, 3) - 1];
    for (int dj = -1; dj <= 1; ++dj) {
      for (int di = -1; di <= 1; ++di) {
        const int nb = cell + dj * stride + di;
        if (s->grid[nb] == occupied) {
          s->grid[nb] = 0;
          s->stack.push_back(nb);
        }
      }
    }
  }
  c.hit_end = static_cast<int>(out->hit_index.size());
  c.n_hits = c.hit_end - c.hit_begin;
  c.x_cm = geometry.X(static_cast<double>(sum_i) / c.n_hits);
  c.y_cm = geometry.Y(static_cast<double>(sum_j) / c.n_hits);
  c.size_i = max_i - min_i + 1;
  c.size_j = max_j - min_j + 1;
  return c;
}

// Repeated pads of the layer's hits order[begin, end): attach each to the cluster holding its
// pad's first copy. Rare, so a linear search over the layer's clusters is fine.
inline void AttachRepeatedPads(const Event& event, int begin, int end, int stride,
                               int layer_first_cluster, const ClusterScratch& s, Clusters* out) {
  for (int o = begin; o < end; ++o) {
    const int hit = s.order[o];
    const Hit& h = event.hits[hit];
    const int cell = (h.j + 1) * stride + (h.i + 1);
    const int first = static_cast<int>(s.grid_hit[cell]);
    if (first == hit) continue;
    for (int ci = layer_first_cluster; ci < static_cast<int>(out->clusters.size()); ++ci) {
      Cluster& c = out->clusters[ci];
      bool holds = false;
      for (int x = c.hit_begin; x < c.hit_end && !holds; ++x) holds = out->hit_index[x] == first;
      if (!holds) continue;
      // Insert at the cluster's end; shift later clusters' ranges.
      out->hit_index.insert(out->hit_index.begin() + c.hit_end, hit);
      ++c.hit_end;
      ++c.n_hits;
      ++c.n_threshold[std::clamp<int>(h.threshold, 1, 3) - 1];
      for (int cj = ci + 1; cj < static_cast<int>(out->clusters.size()); ++cj) {
        ++out->clusters[cj].hit_begin;
        ++out->clusters[cj].hit_end;
      }
      break;
    }
  }
}

}  // namespace detail

/// The reference BuildClusters (same contract as sdhcal::BuildClusters).
inline void BuildClusters(const Event& event, const Geometry& geometry, ClusterScratch* s,
                          Clusters* out) {
  out->Clear();
  const int n_layers = geometry.n_layers;
  // Grid of one layer with a one-pad border, so the 8 neighbours need no bounds check.
  const int stride = geometry.n_pads_x + 2;
  const size_t grid_size = static_cast<size_t>(stride) * (geometry.n_pads_y + 2);
  if (s->grid.size() != grid_size) {
    s->grid.assign(grid_size, 0);
    s->grid_hit.assign(grid_size, 0);
    s->stamp = 0;
  }
  detail::SortByLayer(event, geometry, s);
  out->layer_begin.assign(n_layers + 1, 0);
  out->hit_index.reserve(event.hits.size());

  for (int k = 0; k < n_layers; ++k) {
    out->layer_begin[k] = static_cast<int>(out->clusters.size());
    const int begin = s->layer_count[k], end = s->layer_count[k + 1];
    if (begin == end) continue;
    // A fresh stamp marks this layer's pads; a wrap-around clears the grid once.
    if (++s->stamp == 0) {
      std::fill(s->grid.begin(), s->grid.end(), 0);
      s->stamp = 1;
    }
    const uint32_t occupied = s->stamp;
    // Stamps: `occupied` = pad fired, not yet clustered. Visited pads are set to 0.
    for (int o = begin; o < end; ++o) {
      const Hit& h = event.hits[s->order[o]];
      const int cell = (h.j + 1) * stride + (h.i + 1);
      if (s->grid[cell] != occupied) {
        s->grid[cell] = occupied;
        s->grid_hit[cell] = static_cast<uint32_t>(s->order[o]);
      }
    }
    const int layer_first_cluster = static_cast<int>(out->clusters.size());
    for (int o = begin; o < end; ++o) {
      const int seed = s->order[o];
      const Hit& hs = event.hits[seed];
      const int seed_cell = (hs.j + 1) * stride + (hs.i + 1);
      if (s->grid[seed_cell] != occupied || s->grid_hit[seed_cell] != static_cast<uint32_t>(seed)) {
        continue;  // already clustered, or a repeated pad (handled below)
      }
      out->clusters.push_back(
          detail::GrowCluster(event, geometry, k, seed, stride, occupied, s, out));
    }
    const int clustered = static_cast<int>(out->hit_index.size());
    const int first_hit_of_layer = out->clusters[layer_first_cluster].hit_begin;
    if (clustered - first_hit_of_layer != end - begin) {
      detail::AttachRepeatedPads(event, begin, end, stride, layer_first_cluster, *s, out);
    }
  }
  out->layer_begin[n_layers] = static_cast<int>(out->clusters.size());
}

/// The reference SelectIsolated (same contract as sdhcal::SelectIsolated).
inline void SelectIsolated(const Clusters& clusters, const IsolationConfig& config,
                           std::vector<int>* candidates) {
  candidates->clear();
  const int n_layers = static_cast<int>(clusters.layer_begin.size()) - 1;
  for (int k = 0; k < n_layers; ++k) {
    const int begin = clusters.layer_begin[k], end = clusters.layer_begin[k + 1];
    for (int c = begin; c < end; ++c) {
      const Cluster& a = clusters[c];
      if (a.n_hits > config.max_hits) continue;
      // Count the other clusters in the square, note any dense one.
      int neighbours = 0;
      bool dense = false;
      for (int d = begin; d < end; ++d) {
        const Cluster& b = clusters[d];
        const bool in = d != c && std::abs(b.x_cm - a.x_cm) < config.half_window_cm &&
                        std::abs(b.y_cm - a.y_cm) < config.half_window_cm;
        neighbours += in;
        dense = dense || (in && b.n_hits > config.dense_neighbour_hits);
      }
      const bool isolated = neighbours <= config.max_neighbours && !dense;
      if (isolated) candidates->push_back(c);
    }
  }
}

}  // namespace sdhcal::reference
