#include "reco/clustering.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cstddef>
#include <cstring>

#include "reco/kernels/inline_sse2.h"

namespace sdhcal {

int Clusters::LayerBegin(int k) const {
  if (layer_begin.empty()) return 0;
  k = std::clamp(k, 0, static_cast<int>(layer_begin.size()) - 1);
  return layer_begin[k];
}

void Clusters::Clear() {
  clusters.clear();
  hit_index.clear();
  layer_begin.clear();
  x_cm.clear();
  y_cm.clear();
  z_cm.clear();
  n_hits.clear();
}

ClusterColumns Columns(const Clusters& clusters, Clusters* copy) {
  const size_t n = clusters.clusters.size();
  const Clusters* from = &clusters;
  if (clusters.x_cm.size() != n || clusters.y_cm.size() != n || clusters.z_cm.size() != n ||
      clusters.n_hits.size() != n) {
    copy->x_cm.clear();
    copy->y_cm.clear();
    copy->z_cm.clear();
    copy->n_hits.clear();
    for (const Cluster& c : clusters.clusters) {
      copy->x_cm.push_back(c.x_cm);
      copy->y_cm.push_back(c.y_cm);
      copy->z_cm.push_back(c.z_cm);
      copy->n_hits.push_back(c.n_hits);
    }
    from = copy;
  }
  return {from->x_cm.data(), from->y_cm.data(), from->z_cm.data(), from->n_hits.data()};
}

namespace {

// The 4-byte row loads of the grid's last row read this many bytes past it.
constexpr size_t kGridSlack = 4;

// Threshold t counts as clamp(t, 1, 3): slot clamp(t, 1, 3) − 1.
constexpr std::array<uint8_t, 256> kThresholdSlot = [] {
  std::array<uint8_t, 256> a{};
  for (int t = 0; t < 256; ++t) a[t] = static_cast<uint8_t>(std::clamp(t, 1, 3) - 1);
  return a;
}();

// The three threshold counts of a growing cluster packed in one word, kThresholdBits each
// (a cluster has at most 255 × 255 < 2^21 distinct pads): one add per hit.
constexpr int kThresholdBits = 21;
constexpr std::array<uint64_t, 256> kThresholdCount = [] {
  std::array<uint64_t, 256> a{};
  for (int t = 0; t < 256; ++t) a[t] = uint64_t{1} << (kThresholdBits * kThresholdSlot[t]);
  return a;
}();

void UnpackThresholds(uint64_t packed, int* n_threshold) {
  constexpr uint64_t kMask = (uint64_t{1} << kThresholdBits) - 1;
  for (int t = 0; t < 3; ++t) {
    n_threshold[t] = static_cast<int>((packed >> (kThresholdBits * t)) & kMask);
  }
}

// Marks the pads of hit_of(o) for o in [begin, end) as occupied, notes their cells in
// s->cells[begin, end) and their hits in s->grid_hit, the first copy of a repeated pad
// winning (hence the reverse order).
template <typename HitOf>
void MarkPads(const Hit* hits, HitOf hit_of, int begin, int end, size_t stride, ClusterScratch* s) {
  uint32_t* cells = s->cells.data();
  uint8_t* occupied = s->occupied.data();
  int32_t* grid_hit = s->grid_hit.data();
  for (int o = end - 1; o >= begin; --o) {
    const int hit = hit_of(o);
    const size_t cell = (hits[hit].j + size_t{1}) * stride + hits[hit].i + 1;
    cells[o] = static_cast<uint32_t>(cell);
    occupied[cell] = 1;
    grid_hit[cell] = hit;
  }
}

// MarkPads for the hits order[begin, end); hits already in layer order need no look-up.
void MarkLayer(const Hit* hits, const int* order, bool identity, int begin, int end, size_t stride,
               ClusterScratch* s) {
  if (identity) {
    MarkPads(
        hits, [](int o) { return o; }, begin, end, stride, s);
  } else {
    MarkPads(
        hits, [order](int o) { return order[o]; }, begin, end, stride, s);
  }
}

// The first three of the four bytes at p (one load), nonzero if one of them is.
uint32_t Load3(const uint8_t* p) {
  constexpr uint32_t kMask = std::endian::native == std::endian::little ? 0x00FFFFFFu : 0xFFFFFF00u;
  uint32_t v;
  std::memcpy(&v, p, sizeof v);
  return v & kMask;
}

// True when one of the 8 neighbours of `cell` (itself cleared) is occupied.
bool AnyNeighbour(const uint8_t* occupied, size_t cell, size_t stride) {
  return (Load3(occupied + cell - stride - 1) | Load3(occupied + cell - 1) |
          Load3(occupied + cell + stride - 1)) != 0;
}

// True when one of the 8 neighbours of `cell` is occupied, whatever `cell` holds.
bool AnyOtherNeighbour(const uint8_t* occupied, size_t cell, size_t stride) {
  constexpr uint32_t kSides =
      std::endian::native == std::endian::little ? 0x00FF00FFu : 0xFF00FF00u;
  return (Load3(occupied + cell - stride - 1) | (Load3(occupied + cell - 1) & kSides) |
          Load3(occupied + cell + stride - 1)) != 0;
}

// Adds `cell` to the stack if it is occupied, and clears it (branch-free).
void PushIfOccupied(size_t cell, uint8_t* occupied, uint32_t* stack, size_t* top) {
  stack[*top] = static_cast<uint32_t>(cell);
  *top += occupied[cell];
  occupied[cell] = 0;
}

// Pushes the occupied neighbours of `cell` in the reference order (rows dj = −1, 0, 1, and
// di = −1, 0, 1 within a row), skipping empty rows, and clears them.
void PushNeighbours(size_t cell, size_t stride, uint8_t* occupied, uint32_t* stack, size_t* top) {
  const size_t up = cell - stride - 1, down = cell + stride - 1;
  if (Load3(occupied + up) != 0) {
    for (size_t d = 0; d < 3; ++d) PushIfOccupied(up + d, occupied, stack, top);
  }
  if ((occupied[cell - 1] | occupied[cell + 1]) != 0) {
    PushIfOccupied(cell - 1, occupied, stack, top);
    PushIfOccupied(cell + 1, occupied, stack, top);
  }
  if (Load3(occupied + down) != 0) {
    for (size_t d = 0; d < 3; ++d) PushIfOccupied(down + d, occupied, stack, top);
  }
}

// A grown cluster's sums over its distinct pads.
struct Extent : kernels::PadExtent {
  int n = 0;
  uint64_t thresholds = 0;  ///< packed, see kThresholdCount
};

// The 8-connected pads from seed_cell (cleared, with an occupied neighbour), visited in the
// order of a stack that pushes the neighbours in the reference order and pops the last:
// the reference's hit order. Their hits go to hit_out[0, e.n).
Extent Grow(const Hit* hits, size_t seed_cell, size_t stride, ClusterScratch* s, int* hit_out) {
  const int32_t* grid_hit = s->grid_hit.data();
  uint8_t* occupied = s->occupied.data();
  uint32_t* stack = s->stack.data();
  const int seed = grid_hit[seed_cell];
  kernels::PadSums sums(hits[seed]);
  uint64_t thresholds = kThresholdCount[hits[seed].threshold];
  int n = 0;
  hit_out[n++] = seed;
  size_t top = 0;
  // One call site, so that PushNeighbours is inlined: push around `cell`, then pop and visit
  // pads until one has an occupied neighbour (or none is left).
  size_t cell = seed_cell;
  bool more = true;
  while (more) {
    PushNeighbours(cell, stride, occupied, stack, &top);
    more = false;
    while (top > 0) {
      cell = stack[--top];
      const int hit = grid_hit[cell];
      hit_out[n++] = hit;
      sums.Add(hits[hit]);
      thresholds += kThresholdCount[hits[hit].threshold];
      if (AnyNeighbour(occupied, cell, stride)) {
        more = true;
        break;
      }
    }
  }
  Extent e;
  static_cast<kernels::PadExtent&>(e) = sums.Result();
  e.n = n;
  e.thresholds = thresholds;
  return e;
}

// The clusters of layer k, whose hits order[begin, end) are marked: seeds in input order,
// a lone pad (the commonest cluster) without the growth. Hits go to hit_index[*written, …).
void ClusterLayer(const Event& event, const Geometry& geometry, int k, const int* order, int begin,
                  int end, size_t stride, ClusterScratch* s, int* hit_index, int* written,
                  std::vector<Cluster>* clusters) {
  const Hit* hits = event.hits.data();
  const uint32_t* cells = s->cells.data();
  uint8_t* occupied = s->occupied.data();
  const double z_cm = geometry.Z(k);
  int w = *written;
  for (int o = begin; o < end; ++o) {
    const size_t cell = cells[o];
    if (occupied[cell] == 0) continue;  // already clustered, or a repeated pad's copy
    // Tested before the pad is cleared, its own byte masked: a 4-byte load over a byte just
    // stored waits for the store to complete (no forwarding), 5 % of the clustering's time.
    const bool lone = !AnyOtherNeighbour(occupied, cell, stride);
    occupied[cell] = 0;
    // Built in place (capacity reserved): no copy of a local.
    Cluster& c = clusters->emplace_back();
    c.layer = k;
    c.z_cm = z_cm;
    c.hit_begin = w;
    if (lone) {
      // x / 1 is x: the same barycentre as the general case.
      const Hit& h = hits[order[o]];
      hit_index[w++] = order[o];
      c.n_hits = c.size_i = c.size_j = 1;
      c.x_cm = geometry.X(static_cast<double>(h.i));
      c.y_cm = geometry.Y(static_cast<double>(h.j));
      c.n_threshold[kThresholdSlot[h.threshold]] = 1;
    } else {
      const Extent e = Grow(hits, cell, stride, s, hit_index + w);
      w += e.n;
      c.n_hits = e.n;
      c.x_cm = geometry.X(static_cast<double>(e.sum_i) / e.n);
      c.y_cm = geometry.Y(static_cast<double>(e.sum_j) / e.n);
      c.size_i = e.max_i - e.min_i + 1;
      c.size_j = e.max_j - e.min_j + 1;
      UnpackThresholds(e.thresholds, c.n_threshold);
    }
    c.hit_end = w;
  }
  *written = w;
}

// Repeated pads of the layer's hits order[begin, end): attach each to the cluster holding its
// pad's first copy, at that cluster's end (hit_index[0, *written) shifts up by one). Rare, so
// a linear search over the layer's clusters is fine.
void AttachRepeatedPads(const Event& event, const int* order, int begin, int end,
                        int layer_first_cluster, const ClusterScratch& s, int* hit_index,
                        int* written, Clusters* out) {
  for (int o = begin; o < end; ++o) {
    const int hit = order[o];
    const int first = s.grid_hit[s.cells[o]];
    if (first == hit) continue;
    for (int ci = layer_first_cluster; ci < out->size(); ++ci) {
      Cluster& c = out->clusters[ci];
      if (std::find(hit_index + c.hit_begin, hit_index + c.hit_end, first) ==
          hit_index + c.hit_end) {
        continue;
      }
      std::copy_backward(hit_index + c.hit_end, hit_index + *written, hit_index + *written + 1);
      hit_index[c.hit_end] = hit;
      ++*written;
      ++c.hit_end;
      ++c.n_hits;
      ++c.n_threshold[kThresholdSlot[event.hits[hit].threshold]];
      for (int cj = ci + 1; cj < out->size(); ++cj) {
        ++out->clusters[cj].hit_begin;
        ++out->clusters[cj].hit_end;
      }
      break;
    }
  }
}

// Sizes the buffers for `n` hits (they only grow) and the grid for `geometry`.
void Prepare(const Geometry& geometry, int n, ClusterScratch* s) {
  const size_t grid_size =
      static_cast<size_t>(geometry.n_pads_x + 2) * static_cast<size_t>(geometry.n_pads_y + 2);
  if (s->grid_hit.size() != grid_size) {
    s->occupied.assign(grid_size + kGridSlack, 0);
    s->grid_hit.assign(grid_size, 0);
  }
  if (static_cast<int>(s->cells.size()) < n) s->cells.resize(n);
  if (static_cast<int>(s->stack.size()) < n) s->stack.resize(n);
}

}  // namespace

void BuildClusters(const Event& event, const Geometry& geometry, ClusterScratch* s, Clusters* out) {
  out->Clear();
  const int n_layers = geometry.n_layers;
  const int n_hits = static_cast<int>(event.hits.size());
  // Grid of one layer with a one-pad border, so the 8 neighbours need no bounds check.
  const size_t stride = static_cast<size_t>(geometry.n_pads_x + 2);
  Prepare(geometry, n_hits, s);
  const int* order = OrderHitsByLayer(event, geometry, &s->by_layer);
  const bool identity = order == s->by_layer.identity.data();
  // Nothing below throws (every buffer is sized here), so the grid is left clear.
  out->layer_begin.resize(n_layers + 1);
  out->hit_index.resize(n_hits);
  out->clusters.reserve(n_hits);
  int* hit_index = out->hit_index.data();
  int written = 0;
  for (int k = 0; k < n_layers; ++k) {
    out->layer_begin[k] = out->size();
    const int begin = s->by_layer.start[k], end = s->by_layer.start[k + 1];
    if (begin == end) continue;
    MarkLayer(event.hits.data(), order, identity, begin, end, stride, s);
    const int layer_first_cluster = out->size(), layer_first_hit = written;
    ClusterLayer(event, geometry, k, order, begin, end, stride, s, hit_index, &written,
                 &out->clusters);
    // The growth skips the copies of a repeated pad.
    if (written - layer_first_hit != end - begin) {
      AttachRepeatedPads(event, order, begin, end, layer_first_cluster, *s, hit_index, &written,
                         out);
    }
  }
  out->layer_begin[n_layers] = out->size();
  const size_t n = out->clusters.size();
  out->x_cm.resize(n);
  out->y_cm.resize(n);
  out->z_cm.resize(n);
  out->n_hits.resize(n);
  for (size_t c = 0; c < n; ++c) {
    const Cluster& cl = out->clusters[c];
    out->x_cm[c] = cl.x_cm;
    out->y_cm[c] = cl.y_cm;
    out->z_cm[c] = cl.z_cm;
    out->n_hits[c] = cl.n_hits;
  }
}

}  // namespace sdhcal
