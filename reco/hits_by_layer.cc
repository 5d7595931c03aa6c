#include "reco/hits_by_layer.h"

#include <algorithm>
#include <cstddef>
#include <stdexcept>
#include <string>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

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

// True when every hit lies inside `geometry`.
bool AllInside(const Event& event, const Geometry& g) {
  const Hit* hits = event.hits.data();
  const int n = static_cast<int>(event.hits.size());
  int h = 0;
  bool inside = true;
#if defined(__SSE2__)
  static_assert(sizeof(Hit) == 8 && offsetof(Hit, i) == 0 && offsetof(Hit, j) == 1 &&
                offsetof(Hit, k) == 2);
  if (std::min({g.n_pads_x, g.n_pads_y, g.n_layers}) >= 1) {
    // Two hits per 16 bytes. Saturating subtraction: v ⊖ (limit − 1) ≠ 0 ⇔ v ≥ limit; the
    // other bytes of a hit are compared with 255, never flagged.
    auto last = [](int limit) { return static_cast<char>(std::min(limit, 256) - 1); };
    const char lx = last(g.n_pads_x), ly = last(g.n_pads_y), lk = last(g.n_layers), any = -1;
    const __m128i limits =
        _mm_setr_epi8(lx, ly, lk, any, any, any, any, any, lx, ly, lk, any, any, any, any, any);
    __m128i over = _mm_setzero_si128();
    for (; h + 2 <= n; h += 2) {
      const __m128i v = _mm_loadu_si128(reinterpret_cast<const __m128i*>(hits + h));
      over = _mm_or_si128(over, _mm_subs_epu8(v, limits));
    }
    inside = _mm_movemask_epi8(_mm_cmpeq_epi8(over, _mm_setzero_si128())) == 0xFFFF;
  }
#endif
  for (; h < n; ++h) inside &= g.Contains(hits[h].i, hits[h].j, hits[h].k);
  return inside;
}

// When the hits are in layer order (as the simulation and the readers write them), sets
// start[k] to where layer k starts for k = 0 … n_layers and returns true; else false.
// Every k must be < n_layers.
bool LayerStartsIfSorted(const Event& event, int n_layers, int* start) {
  const Hit* hits = event.hits.data();
  const int n = static_cast<int>(event.hits.size());
  int prev = 0;
  start[0] = 0;
  for (int h = 0; h < n; ++h) {
    // Layers change rarely: skip four hits of the current layer with one test.
    while (h + 4 <= n && ((hits[h].k ^ prev) | (hits[h + 1].k ^ prev) | (hits[h + 2].k ^ prev) |
                          (hits[h + 3].k ^ prev)) == 0) {
      h += 4;
    }
    if (h == n) break;
    const int k = hits[h].k;
    if (k == prev) continue;
    if (k < prev) return false;
    for (int l = prev + 1; l <= k; ++l) start[l] = h;
    prev = k;
  }
  for (int l = prev + 1; l <= n_layers; ++l) start[l] = n;
  return true;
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

}  // namespace

const int* OrderHitsByLayer(const Event& event, const Geometry& geometry, HitsByLayer* s) {
  if (!AllInside(event, geometry)) ThrowFirstOutside(event, geometry);
  const int n = static_cast<int>(event.hits.size());
  s->start.resize(geometry.n_layers + 2);
  if (LayerStartsIfSorted(event, geometry.n_layers, s->start.data())) {
    // Grown, never refilled: the identity is the same for every event.
    for (int h = static_cast<int>(s->identity.size()); h < n; ++h) s->identity.push_back(h);
    return s->identity.data();
  }
  CountingSort(event, geometry.n_layers, s);
  return s->order.data();
}

}  // namespace sdhcal
