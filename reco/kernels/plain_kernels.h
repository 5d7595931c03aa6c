// The plain kernels by name (kernels.h gives each one's contract), for the AVX-512 table's
// cases outside its kernels' range and for tests. Internal to reco/kernels.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "reco/kernels/kernels.h"

namespace sdhcal::kernels::plain {

RowBins RhoBins(const RhoAxis& axis, const double* z, const double* u, int n, bool on_axis,
                int16_t* out);
int CompactBinsInRange(const int16_t* bins, int n, int lo, int hi, const uint8_t* skip, int* out);
/// Bin b of `row` is a peak (row_peaks' test for one bin, b in [0, n_rho)).
bool IsPeakAt(const uint16_t* up, const uint16_t* row, const uint16_t* down, int b, int n_rho,
              int threshold);
int RowPeaks(const uint16_t* up, const uint16_t* row, const uint16_t* down, int lo, int hi,
             int n_rho, int threshold, int* out);
int TakeAtLeastAndClear(uint16_t* row, int lo, int hi, int threshold, int* out);
int HotPointCodes(const int16_t* bins, int n, const int* hot_bins, int n_hot, int* codes);
void HotPointsOfRows(const uint64_t* masks, int words, const int* index, int m,
                     const uint64_t* at_least, int w, uint64_t rows, uint64_t* row_points);
void IsolatedInLayer(const double* x, const double* y, const int32_t* hits, int m, int max_hits,
                     double half_window_cm, int max_neighbours, int dense_hits, int base,
                     std::vector<int>* out);
uint32_t NearLine8(const double* x, const double* y, const double* z, const int32_t* hits,
                   const int* owner, int count, double ax, double bx, double ay, double by,
                   int max_hits, double limit_cm);
bool InsideAndLayerStarts(const Hit* hits, int n, int n_i, int n_j, int n_layers, bool* inside,
                          int* start);

}  // namespace sdhcal::kernels::plain
