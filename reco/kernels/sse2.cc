// SSE2 kernels (kernels.h) and the table of the SSE2 level: the baseline of every x86-64 CPU,
// the level of those without AVX-512. It is the plain table with the three kernels where the
// compiler does not vectorise the plain loops and a scalar step per point or bin costs most:
// the compaction of the points in a ρ range (each peak's points), the hot points of a θ′ row
// (when its hot bins lie within 64 bins) and the peak test. Measured at π− 80 GeV: ~90 µs an
// event against ~120 µs for the plain level (docs/PERFORMANCE.md). Each gives exactly what
// its plain version (plain.cc) gives.
#include <algorithm>
#include <bit>
#include <cstdint>

#include "reco/bit_counters.h"
#include "reco/kernels/kernels.h"
#include "reco/kernels/plain_kernels.h"

#if defined(__SSE2__)
#include <emmintrin.h>

namespace sdhcal::kernels::sse2 {
namespace {

// lanes[m]: the lanes set in the 4-bit mask m, in increasing order, then zeros; count[m]: how
// many (the baseline x86-64 has no popcount instruction).
struct LaneTable {
  alignas(16) int32_t lanes[16][4] = {};
  int count[16] = {};
  constexpr LaneTable() {
    for (int m = 0; m < 16; ++m) {
      for (int l = 0; l < 4; ++l) {
        if (m >> l & 1) lanes[m][count[m]++] = l;
      }
    }
  }
};
constexpr LaneTable kLanes;

// Writes base + l for each 16-bit lane l of `keep` (all-ones or zero) that is set to
// out[kept …], in increasing l, without branches; returns the new count. Writes 8 entries
// past `kept` whatever the count.
inline int CompactLanes(__m128i keep, int base, int* out, int kept) {
  // One mask bit per lane (lanes are all-ones or zero, so packing keeps them).
  const unsigned mask =
      static_cast<unsigned>(_mm_movemask_epi8(_mm_packs_epi16(keep, _mm_setzero_si128())));
  const auto lanes = [](unsigned m) {
    return _mm_load_si128(reinterpret_cast<const __m128i*>(kLanes.lanes[m]));
  };
  const unsigned m_lo = mask & 15u, m_hi = mask >> 4;
  _mm_storeu_si128(reinterpret_cast<__m128i*>(out + kept),
                   _mm_add_epi32(_mm_set1_epi32(base), lanes(m_lo)));
  kept += kLanes.count[m_lo];
  _mm_storeu_si128(reinterpret_cast<__m128i*>(out + kept),
                   _mm_add_epi32(_mm_set1_epi32(base + 4), lanes(m_hi)));
  return kept + kLanes.count[m_hi];
}

int CompactBinsInRange(const int16_t* bins, int n, int lo, int hi, const uint8_t* skip, int* out) {
  if (lo < 0) return plain::CompactBinsInRange(bins, n, lo, hi, skip, out);
  int kept = 0, p = 0;
  const __m128i below = _mm_set1_epi16(static_cast<int16_t>(lo - 1));
  const __m128i above = _mm_set1_epi16(static_cast<int16_t>(std::min(hi, kMaxRhoBins) + 1));
  const __m128i zero = _mm_setzero_si128();
  for (; p + 8 <= n; p += 8) {
    // Signed compares: kRhoOutside is below any lo ≥ 0.
    const __m128i b = _mm_loadu_si128(reinterpret_cast<const __m128i*>(bins + p));
    __m128i keep = _mm_and_si128(_mm_cmpgt_epi16(b, below), _mm_cmplt_epi16(b, above));
    if (skip) {
      // skip bytes widened to 16-bit lanes: 0 ⇔ kept.
      const __m128i s8 = _mm_loadl_epi64(reinterpret_cast<const __m128i*>(skip + p));
      keep = _mm_and_si128(keep, _mm_cmpeq_epi16(_mm_unpacklo_epi8(s8, zero), zero));
    }
    // The last group writes at most out[p + 7] < n.
    kept = CompactLanes(keep, p, out, kept);
  }
  for (; p < n; ++p) {
    out[kept] = p;
    kept += (bins[p] >= lo) & (bins[p] <= hi) & !(skip && skip[p]);
  }
  return kept;
}

int HotPointCodes(const int16_t* bins, int n, const int* hot_bins, int n_hot, int* codes) {
  const int front = hot_bins[0], span = hot_bins[n_hot - 1] - front;
  if (span >= 64) return plain::HotPointCodes(bins, n, hot_bins, n_hot, codes);
  // The hot bins lie within 64 bins of the first: a table of their labels (−1: not hot). Eight
  // points a step are tested against the hot bins' range; the points in it (few) look up
  // their label.
  int8_t label[64];
  std::fill_n(label, 64, -1);
  for (int h = 0; h < n_hot; ++h) label[hot_bins[h] - front] = static_cast<int8_t>(h % kHotLabels);
  const __m128i below = _mm_set1_epi16(static_cast<int16_t>(front - 1));
  const __m128i above = _mm_set1_epi16(static_cast<int16_t>(front + span + 1));
  int kept = 0, p = 0;
  const auto one = [&](int q) {
    const unsigned offset = static_cast<unsigned>(bins[q] - front);
    const int l = offset <= static_cast<unsigned>(span) ? label[offset] : -1;
    codes[kept] = q * kHotLabels + (l & (kHotLabels - 1));
    kept += l >= 0;
  };
  for (; p + 8 <= n; p += 8) {
    const __m128i b = _mm_loadu_si128(reinterpret_cast<const __m128i*>(bins + p));
    const __m128i in = _mm_and_si128(_mm_cmpgt_epi16(b, below), _mm_cmplt_epi16(b, above));
    unsigned mask =
        static_cast<unsigned>(_mm_movemask_epi8(_mm_packs_epi16(in, _mm_setzero_si128())));
    for (; mask; mask &= mask - 1) one(p + std::countr_zero(mask));
  }
  for (; p < n; ++p) one(p);
  return kept;
}

int RowPeaks(const uint16_t* up, const uint16_t* row, const uint16_t* down, int lo, int hi,
             int n_rho, int threshold, int* out) {
  int found = 0, b = lo;
  if (b == 0 && b <= hi) {
    if (plain::IsPeakAt(up, row, down, 0, n_rho, threshold)) out[found++] = 0;
    ++b;
  }
  // Eight bins at a time, away from the ends of the axis. Unsigned 16-bit compares by
  // saturating subtraction: c > x ⇔ c ⊖ x ≠ 0, and c ≥ x ⇔ x ⊖ c = 0.
  const __m128i zero = _mm_setzero_si128();
  const __m128i below = _mm_set1_epi16(static_cast<int16_t>(threshold - 1));
  const auto load = [](const uint16_t* r, int k) {
    return _mm_loadu_si128(reinterpret_cast<const __m128i*>(r + k));
  };
  for (; b + 8 <= hi + 1 && b + 9 <= n_rho; b += 8) {
    const __m128i c = load(row, b);
    // Lanes that fail: below the threshold, or not above a lower-index neighbour ...
    __m128i fail = _mm_cmpeq_epi16(_mm_subs_epu16(c, below), zero);
    if (_mm_movemask_epi8(fail) == 0xFFFF) continue;  // most of a row's range is below it
    fail = _mm_or_si128(fail, _mm_cmpeq_epi16(_mm_subs_epu16(c, load(up, b - 1)), zero));
    fail = _mm_or_si128(fail, _mm_cmpeq_epi16(_mm_subs_epu16(c, load(up, b)), zero));
    fail = _mm_or_si128(fail, _mm_cmpeq_epi16(_mm_subs_epu16(c, load(up, b + 1)), zero));
    fail = _mm_or_si128(fail, _mm_cmpeq_epi16(_mm_subs_epu16(c, load(row, b - 1)), zero));
    // ... or below a higher-index one.
    __m128i above = _mm_subs_epu16(load(row, b + 1), c);
    above = _mm_or_si128(above, _mm_subs_epu16(load(down, b - 1), c));
    above = _mm_or_si128(above, _mm_subs_epu16(load(down, b), c));
    above = _mm_or_si128(above, _mm_subs_epu16(load(down, b + 1), c));
    fail = _mm_or_si128(fail, _mm_xor_si128(_mm_cmpeq_epi16(above, zero), _mm_set1_epi16(-1)));
    for (unsigned mask = ~static_cast<unsigned>(_mm_movemask_epi8(fail)) & 0x5555u; mask;
         mask &= mask - 1) {
      out[found++] = b + std::countr_zero(mask) / 2;
    }
  }
  return found + plain::RowPeaks(up, row, down, b, hi, n_rho, threshold, out + found);
}

}  // namespace
}  // namespace sdhcal::kernels::sse2

namespace sdhcal::kernels {

const Kernels kSse2Kernels = {
    .level = SimdLevel::kSse2,
    .rho_bins = plain::RhoBins,
    .compact_bins_in_range = sse2::CompactBinsInRange,
    .row_peaks = sse2::RowPeaks,
    .take_at_least_and_clear = plain::TakeAtLeastAndClear,
    .hot_point_codes = sse2::HotPointCodes,
    .count_at_least = CountAtLeast,
    .hot_points_of_rows = plain::HotPointsOfRows,
    .isolated_in_layer = plain::IsolatedInLayer,
    .near_line8 = plain::NearLine8,
    .inside_and_layer_starts = plain::InsideAndLayerStarts,
};

}  // namespace sdhcal::kernels

#else  // no SSE2 in this build: the SSE2 level is the plain one

namespace sdhcal::kernels {
const Kernels kSse2Kernels = kPlainKernels;
}  // namespace sdhcal::kernels

#endif
