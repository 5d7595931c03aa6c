// The AVX-512 intrinsics, for the files that hold AVX-512 paths (core/simd_level.h): include
// this instead of <immintrin.h>, and guard the paths with SDHCAL_HAVE_AVX512.
#pragma once

#include "core/simd_level.h"

#if SDHCAL_HAVE_AVX512
#include <immintrin.h>

// GCC 12's AVX-512 intrinsics start some conversions from _mm*_undefined_*(), which it then
// reports as maybe uninitialised; the lanes are all written. (For the rest of the file that
// includes this.)
#if !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#endif
