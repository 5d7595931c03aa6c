// AVX-512 kernels of the (z, y) index (zy_index.cc) and of ConfirmInZYIndexed
// (second_transform.cc), issue 18. The confirmation's kernels are for an index of two 64-bit
// words of θ′ samples per label (the paper's 100 samples): a point's 4 labels × 2 words of hot
// masks are one 512-bit register. Each gives exactly what the plain code gives. Internal to
// reco, chosen there when UseAvx512() (core/simd_level.h).
#pragma once

#include <cstdint>

namespace sdhcal::avx512 {

/// The bins b of row[lo, hi] (0 ≤ lo ≤ hi) with row[b] ≥ threshold, in increasing b, to out
/// (room for hi − lo + 17 entries); the row's counts there are zeroed. Returns how many.
int TakeAtLeastAndClear(uint16_t* row, int lo, int hi, int threshold, int* out);

/// The hot points of one θ′ row for MarkHotPoints: for each p < n whose bin bins[p] is
/// hot_bins[h] for some h < n_hot, appends p · kClasses + (h mod kClasses) to codes, in
/// increasing p (codes needs room for n + 16 entries). Returns how many. hot_bins (n_hot ≥ 1)
/// are increasing, ≥ 0 and below kMaxRhoBins; `classes` is a power of 2.
int HotPointCodes(const int16_t* bins, int n, const int* hot_bins, int n_hot, int classes,
                  int* codes);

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
