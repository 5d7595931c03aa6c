#include "reco/hits_by_layer.h"

#include <algorithm>
#include <bit>
#include <cstddef>
#include <stdexcept>
#include <string>

#include "reco/kernels/kernels.h"

namespace sdhcal {
namespace {

// Throws for the first hit of `event` outside `geometry` (the caller knows there is one).
void ThrowFirstOutside(const Event& event, const Geometry& geometry) {
  for (const Hit& h : event.hits) {
    if (!geometry.Contains(h.i, h.j, h.k)) {
      throw std::invalid_argument("event " + std::to_string(event.event) + ": hit (" +
                                  std::to_string(h.i) + "," + std::to_string(h.j) + "," +
                                  std::to_string(h.k) + ") is outside the geometry");
    }
  }
}

// Counting sort of the hits by layer (stable: input order within a layer) into s->order;
// s->start[k] is where layer k starts.
void CountingSort(const Event& event, int n_layers, HitsByLayer* s) {
  const Hit* hits = event.hits.data();
  const int n = static_cast<int>(event.hits.size());
  int* count = s->start.data();
  std::fill(count, count + n_layers + 2, 0);
  for (int h = 0; h < n; ++h) ++count[hits[h].k + 2];
  // count[k + 1] becomes the start of layer k; the scatter moves it on to the start of k + 1,
  // leaving count[k] = start of layer k.
  for (int m = 2; m <= n_layers; ++m) count[m] += count[m - 1];
  if (static_cast<int>(s->order.size()) < n) s->order.resize(n);
  int* order = s->order.data();
  for (int h = 0; h < n; ++h) order[count[hits[h].k + 1]++] = h;
}

// A hit's pad within its layer, in (j, i) order.
int PadKey(const Hit& h) { return h.j << 8 | h.i; }

// Within each layer, hits in (j, i) order, ties in input order: what the reconstruction
// computes then depends on the set of hits only, not on the order a file lists them in (the
// clusters' members and numbering, hence the fits' sums, follow this order).
void SortWithinLayers(const Event& event, int n_layers, HitsByLayer* s) {
  const Hit* hits = event.hits.data();
  int* order = s->order.data();
  for (int k = 0; k < n_layers; ++k) {
    std::stable_sort(order + s->start[k], order + s->start[k + 1],
                     [hits](int a, int b) { return PadKey(hits[a]) < PadKey(hits[b]); });
  }
}

// True if the hits, already in layer order, are also in (j, i) order within each layer.
bool SortedWithinLayers(const Event& event) {
  const Hit* hits = event.hits.data();
  for (size_t h = 1; h < event.hits.size(); ++h) {
    if (hits[h].k == hits[h - 1].k && PadKey(hits[h]) < PadKey(hits[h - 1])) return false;
  }
  return true;
}

}  // namespace

const int* OrderHitsByLayer(const Event& event, const Geometry& geometry, HitsByLayer* s) {
  const int n = static_cast<int>(event.hits.size());
  s->start.resize(geometry.n_layers + 2);
  bool inside = true, sorted = false;
  if (std::min({geometry.n_pads_x, geometry.n_pads_y, geometry.n_layers}) >= 1) {
    sorted = kernels::Active().inside_and_layer_starts(event.hits.data(), n, geometry.n_pads_x,
                                                        geometry.n_pads_y, geometry.n_layers,
                                                        &inside, s->start.data());
  } else {
    inside = n == 0;  // an empty grid holds no hit
  }
  if (!inside) ThrowFirstOutside(event, geometry);
  if (sorted && SortedWithinLayers(event)) {
    // Grown, never refilled: the identity is the same for every event.
    for (int h = static_cast<int>(s->identity.size()); h < n; ++h) s->identity.push_back(h);
    return s->ordered = s->identity.data();
  }
  CountingSort(event, geometry.n_layers, s);
  SortWithinLayers(event, geometry.n_layers, s);
  return s->ordered = s->order.data();
}

}  // namespace sdhcal
