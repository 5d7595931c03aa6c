// The AVX-512 kernels by name, for the AVX-512 table (avx512_stages.cc). Each has the contract
// of its entry in kernels.h unless said here. Internal to reco/kernels: stages call the table.
#pragma once

#include <cstddef>
#include <cstdint>

#include "reco/kernels/kernels.h"

namespace sdhcal::kernels::avx512 {

RowBins RhoBins(const RhoAxis& axis, const double* z, const double* u, int n, bool on_axis,
                int16_t* out);
/// For lo ≥ 0; writes up to 16 entries past the count (within out[0, n)).
int CompactBinsInRange(const int16_t* bins, int n, int lo, int hi, const uint8_t* skip, int* out);
int RowPeaks(const uint16_t* up, const uint16_t* row, const uint16_t* down, int lo, int hi,
             int n_rho, int threshold, int* out);
int TakeAtLeastAndClear(uint16_t* row, int lo, int hi, int threshold, int* out);
int HotPointCodes(const int16_t* bins, int n, const int* hot_bins, int n_hot, int* codes);

/// Lanes of one point's masks in the (z, y) index with two words per label: label k, word w
/// at lane k · 2 + w.
inline constexpr int kZyLanes = 8;

/// count_at_least for lanes = kZyLanes and 1 ≤ threshold ≤ 7.
void CountAtLeast8(const uint64_t* masks, const int* index, int m, int threshold, uint64_t* out);

/// hot_points_of_rows for two words per label and m ≤ 64 points.
void HotPointsOfRows(const uint64_t* masks, const int* index, int m, const uint64_t* at_least,
                     int w, uint64_t rows, uint64_t* row_points);

}  // namespace sdhcal::kernels::avx512
