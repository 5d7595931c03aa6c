#include "reco/hits_by_layer.h"

#include <algorithm>
#include <bit>
#include <cstddef>
#include <stdexcept>
#include <string>

#include "core/avx512_intrinsics.h"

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

#if SDHCAL_HAVE_AVX512
// AllInside and LayerStartsIfSorted in one pass, 8 hits (64 bytes) a step: the bytes beyond the
// limits as in AllInside, hit h + 1's layer against hit h's (a load 8 bytes further), and the
// layer changes walked as bits. Sets *inside; returns whether the hits are in layer order,
// with start[0 … n_layers] then set (start has n_layers + 2 entries; it is written within them
// whatever the hits).
SDHCAL_AVX512 bool InsideAndLayerStarts(const Event& event, const Geometry& g, bool* inside,
                                        int* start) {
  static_assert(sizeof(Hit) == 8 && offsetof(Hit, k) == 2);
  const Hit* hits = event.hits.data();
  const int n = static_cast<int>(event.hits.size());
  const auto* bytes = reinterpret_cast<const uint8_t*>(hits);
  const int n_layers = g.n_layers;
  // Per hit, bytes i, j, k against their last valid values, the other bytes against 255.
  auto last = [](int limit) { return static_cast<uint64_t>(std::clamp(limit, 1, 256) - 1); };
  const __m512i limits = _mm512_set1_epi64(static_cast<long long>(
      last(g.n_pads_x) | last(g.n_pads_y) << 8 | last(g.n_layers) << 16 | ~uint64_t{0} << 24));
  constexpr uint64_t kLayerBytes = 0x0404040404040404ull;  // byte 2 of each hit
  __mmask64 over = 0, unsorted = 0;
  int prev = n > 0 ? hits[0].k : 0;  // the layer of the hits before the current step's changes
  for (int l = 0; l <= std::min(prev, n_layers + 1); ++l) start[l] = 0;
  for (int h = 0; h < n; h += 8) {
    const int left = std::min(8, n - h);
    const __mmask64 valid = left == 8 ? ~__mmask64{0} : (__mmask64{1} << (8 * left)) - 1;
    // Pairs (h + q, h + q + 1) with both hits present.
    const __mmask64 pairs = (valid >> 8) | (h + 8 < n ? ~(~__mmask64{0} >> 8) : 0);
    const __m512i v = _mm512_maskz_loadu_epi8(valid, bytes + 8 * static_cast<size_t>(h));
    const __m512i w = _mm512_maskz_loadu_epi8(pairs, bytes + 8 * static_cast<size_t>(h) + 8);
    const __m512i excess = _mm512_subs_epu8(v, limits);
    over |= _mm512_test_epi8_mask(excess, excess);
    unsorted |= _mm512_mask_cmplt_epu8_mask(pairs & kLayerBytes, w, v);
    for (uint64_t c = _mm512_mask_cmpneq_epi8_mask(pairs & kLayerBytes, w, v); c; c &= c - 1) {
      const int next = h + std::countr_zero(c) / 8 + 1;  // its layer differs from the one before
      const int k = std::min(static_cast<int>(hits[next].k), n_layers + 1);
      for (int l = prev + 1; l <= k; ++l) start[l] = next;
      prev = std::max(prev, k);
    }
  }
  for (int l = std::min(prev, n_layers) + 1; l <= n_layers; ++l) start[l] = n;
  *inside = over == 0;
  return unsorted == 0;
}
#endif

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
  const int n = static_cast<int>(event.hits.size());
  s->start.resize(geometry.n_layers + 2);
  bool sorted;
#if SDHCAL_HAVE_AVX512
  if (UseAvx512() && std::min({geometry.n_pads_x, geometry.n_pads_y, geometry.n_layers}) >= 1) {
    bool inside;
    sorted = InsideAndLayerStarts(event, geometry, &inside, s->start.data());
    if (!inside) ThrowFirstOutside(event, geometry);
  } else  // NOLINT(readability/braces): one of the two paths
#endif
  {
    if (!AllInside(event, geometry)) ThrowFirstOutside(event, geometry);
    sorted = LayerStartsIfSorted(event, geometry.n_layers, s->start.data());
  }
  if (sorted) {
    // Grown, never refilled: the identity is the same for every event.
    for (int h = static_cast<int>(s->identity.size()); h < n; ++h) s->identity.push_back(h);
    return s->identity.data();
  }
  CountingSort(event, geometry.n_layers, s);
  return s->order.data();
}

}  // namespace sdhcal
