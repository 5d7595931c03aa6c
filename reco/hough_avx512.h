// AVX-512 versions of the Hough core's inner loops (issue 18), chosen at run time by the
// functions of hough_row.h and hough_peaks.h when UseAvx512() (core/simd_level.h). Each gives
// exactly what its plain version gives: the same double operations in the same order (no
// fused multiply-add), the same bins, the same lists in the same order. 512-bit registers
// take 8 doubles or 32 bins per instruction, and mask registers replace the plain versions'
// lane-permutation tables and scalar tails (masked loads do not fault past an array's end).
// Internal to reco: callers use hough_row.h and hough_peaks.h.
#pragma once

#include <cstdint>

#include "reco/hough_row.h"

namespace sdhcal::avx512 {

/// RhoBinsAtTheta for n points; `on_axis` as PointBox::OnAxis (then no per-point test).
RowBins RhoBins(double c, double s, double rho_min, double inv_rho_bin, int n_rho, const double* z,
                const double* u, int n, bool on_axis, int16_t* out);

/// CompactBinsInRange for lo ≥ 0; writes up to 16 entries past the count (within out[0, n)).
int CompactBinsInRange(const int16_t* bins, int n, int lo, int hi, const uint8_t* skip, int* out);

/// For bins b, b + 1 … b + 31 of `row` (those with bit k of `lanes` set; all lie in
/// [1, n_rho): the caller takes bin 0 alone), the bits of the ones that are peaks as IsPeakAt in
/// hough_peaks.cc defines them: count ≥ threshold, above the neighbours of lower flat index and not
/// below the others; neighbours off the ρ axis count 0. `up` and `down` are the rows above and
/// below (rows of zeros beyond the θ axis).
uint32_t PeakLanes(const uint16_t* up, const uint16_t* row, const uint16_t* down, int b,
                   uint32_t lanes, int n_rho, int threshold);

}  // namespace sdhcal::avx512
