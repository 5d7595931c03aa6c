// AVX-512 kernels of the (z, y) index (zy_index.cc) and of ConfirmInZYIndexed
// (second_transform.cc), issue 18. The confirmation's kernels are for an index of two 64-bit
// words of θ′ samples per label (the paper's 100 samples): a point's 4 labels × 2 words of hot
// masks are one 512-bit register. Each gives exactly what the plain code gives. Internal to
// reco, chosen there when UseAvx512() (core/simd_level.h).
#pragma once

#include <cstddef>
#include <cstdint>

namespace sdhcal::avx512 {

/// The bins b of row[lo, hi] (0 ≤ lo ≤ hi) with row[b] ≥ threshold, in increasing b, to out
/// (room for hi − lo + 17 entries); the row's counts there are zeroed. Returns how many.
int TakeAtLeastAndClear(uint16_t* row, int lo, int hi, int threshold, int* out);

/// Labels of the hot bins of a θ′ row (ZyIndex::kClasses).
inline constexpr int kHotLabels = 4;

/// The hot points of one θ′ row as masks, for BuildZyIndex: for each label k < kHotLabels,
/// bit p % 64 of rows[k · label_stride + (p / 64) · word_stride] is set when bins[p] is
/// hot_bins[h] for some h < n_hot with h mod kHotLabels = k (p < n). The masks of labels
/// k < min(n_hot, kHotLabels) are stored whole, with the bits from n to the next multiple of 32
/// cleared; the others are left alone (they have no hot point). hot_bins (n_hot ≥ 1) are
/// increasing, ≥ 0 and below kMaxRhoBins.
void HotLabelMasks(const int16_t* bins, int n, const int* hot_bins, int n_hot, size_t label_stride,
                   size_t word_stride, uint64_t* rows);

/// The hot points of one θ′ row for MarkHotPoints' point-by-point path: for each p < n whose
/// bin bins[p] is hot_bins[h] for some h < n_hot, appends p · kHotLabels + (h mod kHotLabels)
/// to codes, in increasing p (codes needs room for n + 16 entries). Returns how many. hot_bins
/// as for HotLabelMasks.
int HotPointCodes(const int16_t* bins, int n, const int* hot_bins, int n_hot, int* codes);

/// Transposes bit matrices: bit b of out[p · n_q + q] = bit p % 64 of
/// blocks[((p / 64) · n_q + q) · 64 + b], for p < n, q < n_q, b < 64 (blocks of 64 rows of
/// 64 points; the bits of points ≥ n are ignored).
void TransposeMasks(const uint64_t* blocks, int n_q, int n, uint64_t* out);

/// Lanes of one point's masks in the index: label k, word w at lane k · 2 + w.
inline constexpr int kZyLanes = 8;

/// CountAtLeast (bit_counters.h) for lanes = kZyLanes and 1 ≤ threshold ≤ 7: out[l] gets bit b
/// set when at least `threshold` of masks[index[q] · 8 + l], q < m, have bit b set.
void CountAtLeast8(const uint64_t* masks, const int* index, int m, int threshold, uint64_t* out);

/// The transpose of word w (0 or 1) for m ≤ 64 points: for each bit r of `rows`,
/// row_points[r] gets bit q set when, for some label k, bit r is set both in
/// masks[index[q] · 8 + 2k + w] and in at_least[2k + w]. Other entries are left alone.
void HotPointsOfRows(const uint64_t* masks, const int* index, int m, const uint64_t* at_least,
                     int w, uint64_t rows, uint64_t* row_points);

}  // namespace sdhcal::avx512
