// AVX-512 kernels of isolation, growth and the hits' layer order (kernels.h), and the table of
// the AVX-512 level. Each gives exactly what its plain version (plain.cc) gives; outside a
// kernel's range (a layer of more than 64 clusters, a count threshold above 7, …) the table's
// entry calls the plain version.
#include <algorithm>
#include <bit>
#include <cstddef>

#include "reco/bit_counters.h"
#include "reco/kernels/avx512.h"
#include "reco/kernels/avx512_intrinsics.h"
#include "reco/kernels/plain_kernels.h"

#if SDHCAL_HAVE_AVX512

namespace sdhcal::kernels::avx512 {
namespace {

// Layers of up to this many clusters take the vector loop (a bit per cluster in one word).
constexpr int kMaxVectorClusters = 64;

// Each small cluster's window test against 8 clusters a compare, the same double operations
// as the plain loop (|x_d − x_c| < half window, false for NaN), its neighbours and the dense
// ones as bits.
SDHCAL_AVX512 void IsolatedInLayer(const double* x, const double* y, const int32_t* hits, int m,
                                   int max_hits, double half_window_cm, int max_neighbours,
                                   int dense_hits, int base, std::vector<int>* out) {
  if (m > kMaxVectorClusters) {
    plain::IsolatedInLayer(x, y, hits, m, max_hits, half_window_cm, max_neighbours, dense_hits,
                           base, out);
    return;
  }
  uint64_t small = 0, dense = 0;
  for (int d = 0; d < m; d += 16) {
    const __mmask16 valid = static_cast<__mmask16>(FirstLanes(m - d));
    const __m512i n = _mm512_maskz_loadu_epi32(valid, hits + d);
    small |= uint64_t{_mm512_mask_cmple_epi32_mask(valid, n, _mm512_set1_epi32(max_hits))} << d;
    dense |= uint64_t{_mm512_mask_cmpgt_epi32_mask(valid, n, _mm512_set1_epi32(dense_hits))} << d;
  }
  const __m512d hw = _mm512_set1_pd(half_window_cm);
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
    if (std::popcount(in) <= max_neighbours && (in & dense) == 0) out->push_back(base + c);
  }
}

// The in-plane offsets as LineFit::At (intercept + slope · z, no FMA), so the bits are the
// plain kernel's.
SDHCAL_AVX512 uint32_t NearLine8(const double* x, const double* y, const double* z,
                                 const int32_t* hits, const int* owner, int count, double ax,
                                 double bx, double ay, double by, int max_hits, double limit_cm) {
  const __mmask8 valid = static_cast<__mmask8>(FirstLanes(count));
  const __m256i own = _mm256_maskz_loadu_epi32(valid, owner);
  const __m256i n = _mm256_maskz_loadu_epi32(valid, hits);
  __mmask8 m = _mm256_mask_cmplt_epi32_mask(valid, own, _mm256_setzero_si256());
  m = _mm256_mask_cmple_epi32_mask(m, n, _mm256_set1_epi32(max_hits));
  const __m512d vz = _mm512_maskz_loadu_pd(valid, z);
  const __m512d ex = _mm512_sub_pd(_mm512_maskz_loadu_pd(valid, x),
                                   _mm512_add_pd(_mm512_set1_pd(ax),
                                                 _mm512_mul_pd(_mm512_set1_pd(bx), vz)));
  const __m512d ey = _mm512_sub_pd(_mm512_maskz_loadu_pd(valid, y),
                                   _mm512_add_pd(_mm512_set1_pd(ay),
                                                 _mm512_mul_pd(_mm512_set1_pd(by), vz)));
  const __m512d lim = _mm512_set1_pd(limit_cm);
  m = _mm512_mask_cmp_pd_mask(m, _mm512_abs_pd(ex), lim, _CMP_LE_OQ);
  m = _mm512_mask_cmp_pd_mask(m, _mm512_abs_pd(ey), lim, _CMP_LE_OQ);
  return m;
}

// The inside test and the layer starts in one pass, 8 hits (64 bytes) a step: the bytes i, j, k
// against their last valid values by saturating subtraction (the other bytes against 255),
// hit h + 1's layer against hit h's (a load 8 bytes further), and the layer changes walked as
// bits. start is written within its n_layers + 2 entries whatever the hits.
SDHCAL_AVX512 bool InsideAndLayerStarts(const Hit* hits, int n, int n_i, int n_j, int n_layers,
                                        bool* inside, int* start) {
  static_assert(sizeof(Hit) == 8 && offsetof(Hit, i) == 0 && offsetof(Hit, j) == 1 &&
                offsetof(Hit, k) == 2);
  const auto* bytes = reinterpret_cast<const uint8_t*>(hits);
  auto last = [](int limit) { return static_cast<uint64_t>(std::clamp(limit, 1, 256) - 1); };
  const __m512i limits = _mm512_set1_epi64(static_cast<long long>(
      last(n_i) | last(n_j) << 8 | last(n_layers) << 16 | ~uint64_t{0} << 24));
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
  return *inside && unsorted == 0;
}

// Entries outside a kernel's range go to the plain version.
int CompactOrPlain(const int16_t* bins, int n, int lo, int hi, const uint8_t* skip, int* out) {
  return lo >= 0 ? CompactBinsInRange(bins, n, lo, hi, skip, out)
                 : plain::CompactBinsInRange(bins, n, lo, hi, skip, out);
}

void CountAtLeastOrPlain(const uint64_t* masks, int lanes, const int* index, int m, int threshold,
                         std::vector<uint64_t>* scratch, uint64_t* out) {
  if (lanes == kZyLanes && threshold >= 1 && threshold <= 7) {
    CountAtLeast8(masks, index, m, threshold, out);
  } else {
    CountAtLeast(masks, lanes, index, m, threshold, scratch, out);
  }
}

void HotPointsOfRowsOrPlain(const uint64_t* masks, int words, const int* index, int m,
                            const uint64_t* at_least, int w, uint64_t rows, uint64_t* row_points) {
  if (words * kHotLabels == kZyLanes && m <= 64) {
    HotPointsOfRows(masks, index, m, at_least, w, rows, row_points);
  } else {
    plain::HotPointsOfRows(masks, words, index, m, at_least, w, rows, row_points);
  }
}

}  // namespace
}  // namespace sdhcal::kernels::avx512

namespace sdhcal::kernels {

const Kernels kAvx512Kernels = {
    .level = SimdLevel::kAvx512,
    .rho_bins = avx512::RhoBins,
    .compact_bins_in_range = avx512::CompactOrPlain,
    .row_peaks = avx512::RowPeaks,
    .take_at_least_and_clear = avx512::TakeAtLeastAndClear,
    .hot_point_codes = avx512::HotPointCodes,
    .count_at_least = avx512::CountAtLeastOrPlain,
    .hot_points_of_rows = avx512::HotPointsOfRowsOrPlain,
    .isolated_in_layer = avx512::IsolatedInLayer,
    .near_line8 = avx512::NearLine8,
    .inside_and_layer_starts = avx512::InsideAndLayerStarts,
};

}  // namespace sdhcal::kernels

#else  // no AVX-512 in this build: the AVX-512 level is the plain one

namespace sdhcal::kernels {
const Kernels kAvx512Kernels = kPlainKernels;
}  // namespace sdhcal::kernels

#endif
