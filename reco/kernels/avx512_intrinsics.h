// The AVX-512 intrinsics, for the kernel files that hold AVX-512 versions (kernels.h): include
// this instead of <immintrin.h>, and guard the code with SDHCAL_HAVE_AVX512.
#pragma once

#include "reco/kernels/simd_level.h"

#if SDHCAL_HAVE_AVX512
#include <immintrin.h>

// GCC 12's AVX-512 intrinsics start some conversions from _mm*_undefined_*(), which it then
// reports as maybe uninitialised; the lanes are all written. (For the rest of the file that
// includes this.)
#if !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif

namespace sdhcal::kernels {

/// A mask of lanes [0, count) for 8, 16 or 32 lanes (count ≥ 32: all 32; count ≥ 0): the
/// lanes of a vector loop's last, partial step.
inline unsigned FirstLanes(int count) { return count >= 32 ? 0xFFFFFFFFu : (1u << count) - 1u; }

}  // namespace sdhcal::kernels
#endif
