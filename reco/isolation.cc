#include "reco/isolation.h"

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

#include "core/avx512_intrinsics.h"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace sdhcal {
namespace {

// The reference loop over a layer's clusters [begin, end): a small cluster is isolated when
// at most max_neighbours other clusters, none dense, lie in its square.
void SelectIsolatedPlain(const Clusters& clusters, const IsolationConfig& config, int begin,
                         int end, std::vector<int>* candidates) {
  for (int c = begin; c < end; ++c) {
    const Cluster& a = clusters[c];
    if (a.n_hits > config.max_hits) continue;
    // Branch-free over the layer (the window test is data-dependent and would
    // mispredict): count the other clusters in the square, note any dense one.
    int neighbours = 0;
    bool dense = false;
    for (int d = begin; d < end; ++d) {
      const Cluster& b = clusters[d];
      const bool in = (d != c) & (std::abs(b.x_cm - a.x_cm) < config.half_window_cm) &
                      (std::abs(b.y_cm - a.y_cm) < config.half_window_cm);
      neighbours += in;
      dense |= in & (b.n_hits > config.dense_neighbour_hits);
    }
    const bool isolated = neighbours <= config.max_neighbours && !dense;
    if (isolated) candidates->push_back(c);
  }
}

#if defined(__SSE2__)
// Layers with more clusters take the plain loop (none of the simulated showers has 30).
constexpr int kMaxLayerClusters = 256;
// Layers with fewer clusters take the plain loop too: it has less to set up.
constexpr int kMaxPlainClusters = 2;

// A neighbour counts 1, a dense one 2^32 more: the weighted count is ≤ max_neighbours (an
// int) exactly when there are at most max_neighbours neighbours and no dense one.
constexpr int64_t kDenseWeight = int64_t{1} << 32;

// The plain loop's window test of columns d, d + 1 against (ax, ay), as two lane masks.
__m128i InWindow(const double* x, const double* y, int d, __m128d ax, __m128d ay, __m128d hw) {
  const __m128d abs_mask = _mm_castsi128_pd(_mm_set1_epi64x(0x7FFFFFFFFFFFFFFF));
  const __m128d dx = _mm_and_pd(_mm_sub_pd(_mm_load_pd(x + d), ax), abs_mask);
  const __m128d dy = _mm_and_pd(_mm_sub_pd(_mm_load_pd(y + d), ay), abs_mask);
  return _mm_castpd_si128(_mm_and_pd(_mm_cmplt_pd(dx, hw), _mm_cmplt_pd(dy, hw)));
}

// For the lanes `in` of columns d, d + 1 (d even): their weights to *sum, a's weight `wa`
// to their counts.
void AddPair(__m128i in, __m128i wa, int d, const int64_t* weight, int64_t* count, __m128i* sum) {
  const __m128i w = _mm_load_si128(reinterpret_cast<const __m128i*>(weight + d));
  *sum = _mm_add_epi64(*sum, _mm_and_si128(in, w));
  auto* c = reinterpret_cast<__m128i*>(count + d);
  _mm_store_si128(c, _mm_add_epi64(_mm_load_si128(c), _mm_and_si128(in, wa)));
}

// The same comparisons as the plain loop on the layer's barycentres copied side by side, each
// pair once (|x_b − x_a| and |x_a − x_b| are the same double): the pair (a, b), two b at a
// time, adds b's weight to a's count and a's to b's.
void SelectIsolatedSse2(const Clusters& clusters, const IsolationConfig& config, int begin, int end,
                        std::vector<int>* candidates) {
  alignas(16) double x[kMaxLayerClusters + 1], y[kMaxLayerClusters + 1];
  alignas(16) int64_t weight[kMaxLayerClusters + 1], count[kMaxLayerClusters + 1];
  const int m = end - begin;
  for (int d = 0; d < m; ++d) {
    const Cluster& b = clusters[begin + d];
    x[d] = b.x_cm;
    y[d] = b.y_cm;
    weight[d] = 1 + (b.n_hits > config.dense_neighbour_hits ? kDenseWeight : 0);
    count[d] = 0;
  }
  // A NaN pad is never in a window.
  x[m] = y[m] = std::numeric_limits<double>::quiet_NaN();
  weight[m] = count[m] = 0;
  const __m128d hw = _mm_set1_pd(config.half_window_cm);
  for (int a = 0; a + 1 < m; ++a) {
    const __m128d ax = _mm_set1_pd(x[a]), ay = _mm_set1_pd(y[a]);
    const __m128i wa = _mm_set1_epi64x(weight[a]);
    __m128i sum = _mm_setzero_si128();
    int d = a + 1;
    if (d % 2 == 1) {  // the columns a, a + 1, a itself masked
      const __m128i in = _mm_and_si128(InWindow(x, y, a, ax, ay, hw), _mm_set_epi64x(-1, 0));
      AddPair(in, wa, a, weight, count, &sum);
      ++d;
    }
    for (; d < m; d += 2) AddPair(InWindow(x, y, d, ax, ay, hw), wa, d, weight, count, &sum);
    alignas(16) int64_t lanes[2];
    _mm_store_si128(reinterpret_cast<__m128i*>(lanes), sum);
    count[a] += lanes[0] + lanes[1];
  }
  for (int c = 0; c < m; ++c) {
    if (clusters[begin + c].n_hits <= config.max_hits && count[c] <= config.max_neighbours) {
      candidates->push_back(begin + c);
    }
  }
}
#endif

#if SDHCAL_HAVE_AVX512
// Layers of up to this many clusters take the AVX-512 loop (a bit per cluster in one word).
constexpr int kMaxVectorClusters = 64;

// The plain loop for a layer's clusters [begin, end) (at most kMaxVectorClusters) from the
// column copies: each small cluster's window test against 8 clusters a compare, the same
// double operations (|x_d − x_c| < half window, false for NaN), its neighbours and the dense
// ones as bits.
SDHCAL_AVX512 void SelectIsolatedAvx512(const Clusters& clusters, const IsolationConfig& config,
                                        int begin, int end, std::vector<int>* candidates) {
  const int m = end - begin;
  const double* x = clusters.x_cm.data() + begin;
  const double* y = clusters.y_cm.data() + begin;
  const int32_t* hits = clusters.n_hits.data() + begin;
  uint64_t small = 0, dense = 0;
  for (int d = 0; d < m; d += 16) {
    const __mmask16 valid = static_cast<__mmask16>(FirstLanes(m - d));
    const __m512i n = _mm512_maskz_loadu_epi32(valid, hits + d);
    small |= uint64_t{_mm512_mask_cmple_epi32_mask(valid, n, _mm512_set1_epi32(config.max_hits))}
             << d;
    dense |= uint64_t{_mm512_mask_cmpgt_epi32_mask(valid, n,
                                                   _mm512_set1_epi32(config.dense_neighbour_hits))}
             << d;
  }
  const __m512d hw = _mm512_set1_pd(config.half_window_cm);
  for (uint64_t left = small; left; left &= left - 1) {
    const int c = std::countr_zero(left);
    const __m512d ax = _mm512_set1_pd(x[c]), ay = _mm512_set1_pd(y[c]);
    uint64_t in = 0;
    for (int d = 0; d < m; d += 8) {
      const __mmask8 valid = static_cast<__mmask8>(FirstLanes(m - d));
      const __m512d dx = _mm512_abs_pd(_mm512_sub_pd(_mm512_maskz_loadu_pd(valid, x + d), ax));
      const __m512d dy = _mm512_abs_pd(_mm512_sub_pd(_mm512_maskz_loadu_pd(valid, y + d), ay));
      const __mmask8 k = _mm512_mask_cmp_pd_mask(_mm512_mask_cmp_pd_mask(valid, dx, hw, _CMP_LT_OQ),
                                                 dy, hw, _CMP_LT_OQ);
      in |= uint64_t{k} << d;
    }
    in &= ~(uint64_t{1} << c);
    if (std::popcount(in) <= config.max_neighbours && (in & dense) == 0) {
      candidates->push_back(begin + c);
    }
  }
}
#endif

}  // namespace

void SelectIsolated(const Clusters& clusters, const IsolationConfig& config,
                    std::vector<int>* candidates) {
  candidates->clear();
  const int n_layers = static_cast<int>(clusters.layer_begin.size()) - 1;
#if SDHCAL_HAVE_AVX512
  const size_t n = clusters.clusters.size();
  const bool vector = UseAvx512() && clusters.x_cm.size() == n && clusters.y_cm.size() == n &&
                      clusters.n_hits.size() == n;
#endif
  for (int k = 0; k < n_layers; ++k) {
    const int begin = clusters.layer_begin[k], end = clusters.layer_begin[k + 1];
    if (begin == end) continue;
#if SDHCAL_HAVE_AVX512
    if (vector && end - begin <= kMaxVectorClusters) {
      SelectIsolatedAvx512(clusters, config, begin, end, candidates);
      continue;
    }
#endif
#if defined(__SSE2__)
    if (end - begin > kMaxPlainClusters && end - begin <= kMaxLayerClusters) {
      SelectIsolatedSse2(clusters, config, begin, end, candidates);
      continue;
    }
#endif
    SelectIsolatedPlain(clusters, config, begin, end, candidates);
  }
}

}  // namespace sdhcal
