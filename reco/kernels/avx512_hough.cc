// AVX-512 kernels of the Hough transforms (kernels.h): the ρ bins of a row, the compaction
// of the points in a ρ range and the peak test. 512-bit registers take 8 doubles or 32 bins per
// instruction, and mask registers replace loop tails (masked loads do not fault past an
// array's end). Each gives exactly what its plain version (plain.cc) gives.
#include <algorithm>
#include <bit>

#include "reco/kernels/avx512.h"
#include "reco/kernels/avx512_intrinsics.h"
#include "reco/kernels/plain_kernels.h"

#if SDHCAL_HAVE_AVX512

namespace sdhcal::kernels::avx512 {
namespace {

// FloorToBin((z·c + u·s − ρ_min)·inv) + 16384 for the points of lanes m, in the
// same order of operations. (Helpers, not lambdas: a lambda does not take the target.)
// With kUnitBin (1 cm bins, the paper's: inv = 1) the multiply by inv is left out, which
// changes no bit (t · 1 = t for every double, NaN included).
template <bool kUnitBin>
SDHCAL_AVX512 inline __m256i Eight(__m512d vc, __m512d vs, __m512d vmin, __m512d vinv,
                                   const double* zp, const double* up, __mmask8 m) {
  const __m512d vz = _mm512_maskz_loadu_pd(m, zp), vu = _mm512_maskz_loadu_pd(m, up);
  __m512d t = _mm512_sub_pd(_mm512_add_pd(_mm512_mul_pd(vz, vc), _mm512_mul_pd(vu, vs)), vmin);
  if (!kUnitBin) t = _mm512_mul_pd(t, vinv);
  return _mm512_cvttpd_epi32(_mm512_add_pd(t, _mm512_set1_pd(16384.0)));
}

SDHCAL_AVX512 inline __m512i Load32(__mmask32 m, const uint16_t* r) {
  return _mm512_maskz_loadu_epi16(m, r);
}

}  // namespace

namespace {

// 16 bins from points p … p + 15 (lanes of `valid`): as int16, with kRhoOutside for the ones
// off the axis (counted in *outside) unless kOnAxis.
template <bool kOnAxis, bool kUnitBin>
SDHCAL_AVX512 inline __m256i Sixteen(__m512d vc, __m512d vs, __m512d vmin, __m512d vinv,
                                     __m512i n_rho_v, const double* z, const double* u,
                                     __mmask16 valid, int* outside) {
  const __m256i a = Eight<kUnitBin>(vc, vs, vmin, vinv, z, u, static_cast<__mmask8>(valid));
  const __m256i b =
      Eight<kUnitBin>(vc, vs, vmin, vinv, z + 8, u + 8, static_cast<__mmask8>(valid >> 8));
  if (kOnAxis) {
    // Every bin + 16384 lies in [16384, 16384 + n_rho) ⊂ int16 (n_rho ≤ 16000): narrowed
    // first (packs interleaves 128-bit lanes, the permute puts them back in order).
    const __m256i packed = _mm256_permute4x64_epi64(_mm256_packs_epi32(a, b), 0xD8);
    return _mm256_sub_epi16(packed, _mm256_set1_epi16(16384));
  }
  __m512i bins = _mm512_sub_epi32(_mm512_inserti64x4(_mm512_castsi256_si512(a), b, 1),
                                  _mm512_set1_epi32(16384));
  // Unsigned compare: a negative bin is above n_rho.
  const __mmask16 in = _mm512_cmplt_epu32_mask(bins, n_rho_v);
  *outside += __builtin_popcount(valid & ~in & 0xFFFFu);
  bins = _mm512_mask_blend_epi32(in, _mm512_set1_epi32(kRhoOutside), bins);
  return _mm512_cvtepi32_epi16(bins);
}

// RhoBins: whole groups of 16 points without masks, then the rest with one.
template <bool kOnAxis, bool kUnitBin>
SDHCAL_AVX512 RowBins RhoBinsImpl(double c, double s, double rho_min, double inv_rho_bin, int n_rho,
                                  const double* z, const double* u, int n, int16_t* out) {
  const __m512d vc = _mm512_set1_pd(c), vs = _mm512_set1_pd(s);
  const __m512d vmin = _mm512_set1_pd(rho_min), vinv = _mm512_set1_pd(inv_rho_bin);
  const __m512i n_rho_v = _mm512_set1_epi32(n_rho);
  // Bin range as unsigned (kRhoOutside above every bin) and signed (below every bin) extremes.
  __m256i lo = _mm256_set1_epi16(-1), hi = _mm256_set1_epi16(kRhoOutside);
  int outside = 0;
  int p = 0;
  for (; p + 16 <= n; p += 16) {
    const __m256i b16 =
        Sixteen<kOnAxis, kUnitBin>(vc, vs, vmin, vinv, n_rho_v, z + p, u + p, 0xFFFF, &outside);
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(out + p), b16);
    lo = _mm256_min_epu16(lo, b16);
    hi = _mm256_max_epi16(hi, b16);
  }
  if (p < n) {
    const __mmask16 valid = static_cast<__mmask16>(FirstLanes(n - p));
    const __m256i b16 =
        Sixteen<kOnAxis, kUnitBin>(vc, vs, vmin, vinv, n_rho_v, z + p, u + p, valid, &outside);
    _mm256_mask_storeu_epi16(out + p, valid, b16);
    lo = _mm256_mask_min_epu16(lo, valid, lo, b16);
    hi = _mm256_mask_max_epi16(hi, valid, hi, b16);
  }
  if (outside == n) return {outside, 0, -1};
  // Horizontal extremes with phminposuw: the signed maximum as the unsigned minimum of
  // x ^ 0x7FFF (which reverses the signed order).
  const __m128i lo8 = _mm_min_epu16(_mm256_castsi256_si128(lo), _mm256_extracti128_si256(lo, 1));
  const __m128i hi8 = _mm_max_epi16(_mm256_castsi256_si128(hi), _mm256_extracti128_si256(hi, 1));
  const __m128i flip = _mm_set1_epi16(0x7FFF);
  const int l = _mm_cvtsi128_si32(_mm_minpos_epu16(lo8)) & 0xFFFF;
  const int h = static_cast<int16_t>(
      (_mm_cvtsi128_si32(_mm_minpos_epu16(_mm_xor_si128(hi8, flip))) & 0xFFFF) ^ 0x7FFF);
  return {outside, l, h};
}

}  // namespace

RowBins RhoBins(const RhoAxis& axis, const double* z, const double* u, int n, bool on_axis,
                int16_t* out) {
  const double c = axis.cos_theta, s = axis.sin_theta, rho_min = axis.rho_min;
  const double inv_rho_bin = axis.inv_bin;
  const int n_rho = axis.n_rho;
  if (inv_rho_bin == 1.0) {
    return on_axis ? RhoBinsImpl<true, true>(c, s, rho_min, inv_rho_bin, n_rho, z, u, n, out)
                   : RhoBinsImpl<false, true>(c, s, rho_min, inv_rho_bin, n_rho, z, u, n, out);
  }
  return on_axis ? RhoBinsImpl<true, false>(c, s, rho_min, inv_rho_bin, n_rho, z, u, n, out)
                 : RhoBinsImpl<false, false>(c, s, rho_min, inv_rho_bin, n_rho, z, u, n, out);
}

namespace {

// CompactBinsInRange for bins p … p + 31 (lanes of `lanes`; all 32 when kFull): bins in
// [lo, hi] as one unsigned compare, (b − lo) mod 2^16 ≤ hi − lo (bins lie in
// [−kMaxRhoBins, kMaxRhoBins) and 0 ≤ lo ≤ hi ≤ kMaxRhoBins, so a bin below lo wraps above
// the span). Each half is compacted in a register and stored whole (16 entries from kept ≤ p
// lie below p + 16 ≤ n when the half is full); a partial half is stored with a mask.
template <bool kFull, bool kSkip>
SDHCAL_AVX512 inline int CompactStep(const int16_t* bins, int p, __mmask32 lanes, __m512i vlo,
                                     __m512i span, __m512i iota, const uint8_t* skip, int* out,
                                     int kept) {
  const __m512i b =
      kFull ? _mm512_loadu_si512(bins + p) : _mm512_maskz_loadu_epi16(lanes, bins + p);
  __mmask32 keep = _mm512_mask_cmple_epu16_mask(lanes, _mm512_sub_epi16(b, vlo), span);
  if (kSkip) {
    const __m256i sk = kFull ? _mm256_loadu_si256(reinterpret_cast<const __m256i*>(skip + p))
                             : _mm256_maskz_loadu_epi8(lanes, skip + p);
    keep = _mm256_mask_testn_epi8_mask(keep, sk, sk);
  }
  const __m512i first = _mm512_add_epi32(iota, _mm512_set1_epi32(p));
  const __mmask16 k0 = static_cast<__mmask16>(keep), k1 = static_cast<__mmask16>(keep >> 16);
  const int c0 = __builtin_popcount(k0), c1 = __builtin_popcount(k1);
  const __m512i i0 = _mm512_maskz_compress_epi32(k0, first);
  const __m512i i1 =
      _mm512_maskz_compress_epi32(k1, _mm512_add_epi32(first, _mm512_set1_epi32(16)));
  if (kFull) {
    _mm512_storeu_si512(out + kept, i0);
    _mm512_storeu_si512(out + kept + c0, i1);
  } else {
    _mm512_mask_storeu_epi32(out + kept, static_cast<__mmask16>(FirstLanes(c0)), i0);
    _mm512_mask_storeu_epi32(out + kept + c0, static_cast<__mmask16>(FirstLanes(c1)), i1);
  }
  return kept + c0 + c1;
}

template <bool kSkip>
SDHCAL_AVX512 int CompactImpl(const int16_t* bins, int n, int lo, int hi, const uint8_t* skip,
                              int* out) {
  const __m512i vlo = _mm512_set1_epi16(static_cast<int16_t>(lo));
  const __m512i span = _mm512_set1_epi16(static_cast<int16_t>(hi - lo));
  const __m512i iota = _mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
  int kept = 0, p = 0;
  for (; p + 32 <= n; p += 32) {
    kept = CompactStep<true, kSkip>(bins, p, ~__mmask32{0}, vlo, span, iota, skip, out, kept);
  }
  if (p < n) {
    kept = CompactStep<false, kSkip>(bins, p, FirstLanes(n - p), vlo, span, iota, skip, out, kept);
  }
  return kept;
}

}  // namespace

SDHCAL_AVX512
int CompactBinsInRange(const int16_t* bins, int n, int lo, int hi, const uint8_t* skip, int* out) {
  // Every bin is below kMaxRhoBins: a higher hi changes nothing, and keeps the span < 2^15.
  hi = std::min(hi, kMaxRhoBins);
  if (lo > hi) return 0;
  return skip ? CompactImpl<true>(bins, n, lo, hi, skip, out)
              : CompactImpl<false>(bins, n, lo, hi, skip, out);
}

namespace {

// For bins b … b + 31 of `row` (those of `lanes`; all in [1, n_rho)), the bits of the peaks.
SDHCAL_AVX512
uint32_t PeakLanes(const uint16_t* up, const uint16_t* row, const uint16_t* down, int b,
                   uint32_t lanes, int n_rho, int threshold) {
  // Neighbour lanes off the ρ axis read as 0: bins from n_rho on (b ≥ 1, so b − 1 is on it).
  const __mmask32 right = FirstLanes(n_rho - 1 - b);  // lanes k with b + k + 1 < n_rho
  const __m512i c = Load32(lanes, row + b);
  __mmask32 peak =
      _mm512_mask_cmpge_epu16_mask(lanes, c, _mm512_set1_epi16(static_cast<int16_t>(threshold)));
  if (peak == 0) return 0;  // most of a row's range is below the threshold
  peak = _mm512_mask_cmpgt_epu16_mask(peak, c, Load32(lanes, up + b - 1));
  peak = _mm512_mask_cmpgt_epu16_mask(peak, c, Load32(lanes, up + b));
  peak = _mm512_mask_cmpgt_epu16_mask(peak, c, Load32(lanes & right, up + b + 1));
  peak = _mm512_mask_cmpgt_epu16_mask(peak, c, Load32(lanes, row + b - 1));
  peak = _mm512_mask_cmpge_epu16_mask(peak, c, Load32(lanes & right, row + b + 1));
  peak = _mm512_mask_cmpge_epu16_mask(peak, c, Load32(lanes, down + b - 1));
  peak = _mm512_mask_cmpge_epu16_mask(peak, c, Load32(lanes, down + b));
  peak = _mm512_mask_cmpge_epu16_mask(peak, c, Load32(lanes & right, down + b + 1));
  return peak;
}

}  // namespace

SDHCAL_AVX512
int RowPeaks(const uint16_t* up, const uint16_t* row, const uint16_t* down, int lo, int hi,
             int n_rho, int threshold, int* out) {
  int found = 0, b = lo;
  // Bin 0 alone (its left neighbours are off the axis); then 32 bins at a time, masked loads
  // keeping the neighbours off the axis at 0.
  if (b == 0 && b <= hi) {
    if (plain::IsPeakAt(up, row, down, 0, n_rho, threshold)) out[found++] = 0;
    ++b;
  }
  for (; b <= hi; b += 32) {
    for (uint32_t m = PeakLanes(up, row, down, b, FirstLanes(hi + 1 - b), n_rho, threshold); m;
         m &= m - 1) {
      out[found++] = b + std::countr_zero(m);
    }
  }
  return found;
}

}  // namespace sdhcal::kernels::avx512

#endif  // SDHCAL_HAVE_AVX512
