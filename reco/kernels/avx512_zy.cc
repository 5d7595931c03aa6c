// AVX-512 kernels of the (z, y) index and of its confirmation (kernels.h). The confirmation's
// kernels are for an index of two 64-bit words of θ′ samples per label (the paper's 100
// samples): a point's 4 labels × 2 words of hot masks are one 512-bit register. Each gives
// exactly what its plain version (plain.cc) gives.
#include <algorithm>
#include <bit>
#include <cstring>

#include "reco/kernels/avx512.h"
#include "reco/kernels/avx512_intrinsics.h"

#if SDHCAL_HAVE_AVX512

namespace sdhcal::kernels::avx512 {

SDHCAL_AVX512 int TakeAtLeastAndClear(uint16_t* row, int lo, int hi, int threshold, int* out) {
  const __m512i at = _mm512_set1_epi16(static_cast<int16_t>(threshold));
  const __m512i iota = _mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
  int kept = 0;
  for (int b = lo; b <= hi; b += 32) {
    const __mmask32 lanes = FirstLanes(hi + 1 - b);
    const __mmask32 keep =
        _mm512_mask_cmpge_epu16_mask(lanes, _mm512_maskz_loadu_epi16(lanes, row + b), at);
    _mm512_mask_storeu_epi16(row + b, lanes, _mm512_setzero_si512());
    // Each half compacted and stored whole (out has 16 entries of room past the bins).
    for (int half = 0; half < 2; ++half) {
      const __mmask16 k = static_cast<__mmask16>(keep >> (16 * half));
      const __m512i bins = _mm512_add_epi32(iota, _mm512_set1_epi32(b + 16 * half));
      _mm512_storeu_si512(out + kept, _mm512_maskz_compress_epi32(k, bins));
      kept += __builtin_popcount(k);
    }
  }
  return kept;
}

namespace {

// Calls sink(hot, label, p) for the points p … p + 31 (p = 0, 32, …, < n): `hot` has lane q
// set when bins[p + q] is hot_bins[h] for some h < n_hot, and bits 0 and 1 of the 16-bit
// lanes of `label` hold h mod kHotLabels there.
template <typename Sink>
SDHCAL_AVX512 inline void ForEachHotChunk(const int16_t* bins, int n, const int* hot_bins,
                                          int n_hot, Sink& sink) {
  const int label_mask = kHotLabels - 1;
  const int front = hot_bins[0], span = hot_bins[n_hot - 1] - front;
  if (span < 64) {
    // The hot bins lie in 64 bins from the first: a table of their labels (bit 8: hot) looked
    // up 32 lanes at a time (bins outside the 64 are not hot).
    alignas(64) int16_t table[64] = {};
    for (int h = 0; h < n_hot; ++h) {
      table[hot_bins[h] - front] = static_cast<int16_t>(0x100 | (h & label_mask));
    }
    const __m512i low = _mm512_load_si512(table), high = _mm512_load_si512(table + 32);
    const __m512i first = _mm512_set1_epi16(static_cast<int16_t>(front));
    const __m512i last = _mm512_set1_epi16(static_cast<int16_t>(span));
    for (int p = 0; p < n; p += 32) {
      const __mmask32 valid = FirstLanes(n - p);
      // (bin − front) mod 2^16 ≤ span: bins lie in [−kMaxRhoBins, kMaxRhoBins), front ≥ 0.
      const __m512i offset = _mm512_sub_epi16(_mm512_maskz_loadu_epi16(valid, bins + p), first);
      const __mmask32 near = _mm512_mask_cmple_epu16_mask(valid, offset, last);
      const __m512i tag = _mm512_permutex2var_epi16(low, offset, high);
      const __mmask32 hot = _mm512_mask_test_epi16_mask(near, tag, _mm512_set1_epi16(0x100));
      const __m512i label =
          _mm512_and_si512(tag, _mm512_set1_epi16(static_cast<int16_t>(label_mask)));
      sink(hot, label, p);
    }
    return;
  }
  for (int p = 0; p < n; p += 32) {
    const __mmask32 valid = FirstLanes(n - p);
    const __m512i b = _mm512_maskz_loadu_epi16(valid, bins + p);
    // Per lane, whether its bin is hot and the label of that bin.
    __mmask32 hot = 0;
    __m512i label = _mm512_setzero_si512();
    for (int h = 0; h < n_hot; ++h) {
      const __mmask32 in = _mm512_mask_cmpeq_epi16_mask(
          valid, b, _mm512_set1_epi16(static_cast<int16_t>(hot_bins[h])));
      hot |= in;
      label =
          _mm512_mask_mov_epi16(label, in, _mm512_set1_epi16(static_cast<int16_t>(h & label_mask)));
    }
    sink(hot, label, p);
  }
}

// ForEachHotChunk's sink for HotPointCodes: the codes p · kHotLabels + label of the hot lanes,
// each half compacted and stored whole at codes + kept (room for 16 more).
struct CodeSink {
  int* codes;
  int kept = 0;
  SDHCAL_AVX512 void operator()(__mmask32 hot, __m512i label, int p) {
    const __m512i iota = _mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
    for (int half = 0; half < 2; ++half) {
      const __mmask16 k = static_cast<__mmask16>(hot >> (16 * half));
      const __m512i index = _mm512_add_epi32(iota, _mm512_set1_epi32(p + 16 * half));
      const __m512i lab = _mm512_cvtepi16_epi32(half ? _mm512_extracti64x4_epi64(label, 1)
                                                     : _mm512_castsi512_si256(label));
      const __m512i code = _mm512_add_epi32(_mm512_slli_epi32(index, 2), lab);
      _mm512_storeu_si512(codes + kept, _mm512_maskz_compress_epi32(k, code));
      kept += __builtin_popcount(k);
    }
  }
};
static_assert(kHotLabels == 4, "CodeSink shifts by 2");

}  // namespace

SDHCAL_AVX512 int HotPointCodes(const int16_t* bins, int n, const int* hot_bins, int n_hot,
                                int* codes) {
  CodeSink sink{codes};
  ForEachHotChunk(bins, n, hot_bins, n_hot, sink);
  return sink.kept;
}

SDHCAL_AVX512 void CountAtLeast8(const uint64_t* masks, const int* index, int m, int threshold,
                                 uint64_t* out) {
  // Bit-sliced counters of 0 … 7 (planes p0, p1, p2) and a plane of counts that passed 7, as
  // in CountAtLeastThreePlanes: adding a mask is a ripple-carry add of one bit per lane.
  __m512i p0 = _mm512_setzero_si512(), p1 = p0, p2 = p0, overflow = p0;
  for (int q = 0; q < m; ++q) {
    const __m512i c = _mm512_loadu_si512(masks + static_cast<size_t>(index[q]) * kZyLanes);
    const __m512i carry0 = _mm512_and_si512(p0, c);
    const __m512i carry1 = _mm512_and_si512(p1, carry0);
    overflow = _mm512_ternarylogic_epi64(overflow, p2, carry1, 0xF8);  // A | (B & C)
    p2 = _mm512_xor_si512(p2, carry1);
    p1 = _mm512_xor_si512(p1, carry0);
    p0 = _mm512_xor_si512(p0, c);
  }
  // count ≥ threshold, compared bitwise from the most significant plane down.
  const __m512i planes[3] = {p0, p1, p2};
  __m512i greater = _mm512_setzero_si512(), equal = _mm512_set1_epi64(-1);
  for (int j = 2; j >= 0; --j) {
    if ((threshold >> j) & 1) {
      equal = _mm512_and_si512(equal, planes[j]);
    } else {
      greater = _mm512_or_si512(greater, _mm512_and_si512(equal, planes[j]));
    }
  }
  _mm512_storeu_si512(out, _mm512_or_si512(overflow, _mm512_or_si512(greater, equal)));
}

SDHCAL_AVX512 void HotPointsOfRows(const uint64_t* masks, const int* index, int m,
                                   const uint64_t* at_least, int w, uint64_t rows,
                                   uint64_t* row_points) {
  // The labels' masks of word w that reached the threshold; the other word's lanes are 0.
  const __mmask8 word_lanes = w == 0 ? 0x55 : 0xAA;
  const __m512i keep = _mm512_maskz_loadu_epi64(word_lanes, at_least);
  // Per point, its hot samples of word w over the labels that reached the threshold.
  alignas(64) uint64_t hot[64];
  for (int q = 0; q < m; ++q) {
    const __m512i h = _mm512_loadu_si512(masks + static_cast<size_t>(index[q]) * kZyLanes);
    hot[q] = static_cast<uint64_t>(_mm512_reduce_or_epi64(_mm512_and_si512(h, keep)));
  }
  // Per surviving sample r, the points with bit r: 8 points a test.
  for (uint64_t left = rows; left; left &= left - 1) {
    const int r = std::countr_zero(left);
    const __m512i bit = _mm512_set1_epi64(static_cast<long long>(uint64_t{1} << r));
    uint64_t members = 0;
    for (int q = 0; q < m; q += 8) {
      const __mmask8 valid = static_cast<__mmask8>(FirstLanes(m - q));
      const __m512i v = _mm512_maskz_loadu_epi64(valid, hot + q);
      members |= static_cast<uint64_t>(_mm512_test_epi64_mask(v, bit)) << q;
    }
    row_points[r] = members;
  }
}

}  // namespace sdhcal::kernels::avx512

#endif  // SDHCAL_HAVE_AVX512
