// Which implementation of the reconstruction's kernels runs (reco/kernels/kernels.h): the plain
// C++ one, the x86-64 baseline (SSE2), or AVX-512. One build runs on any x86-64 CPU; the
// level is chosen once, at start-up, from the CPU and the environment variable SDHCAL_SIMD,
// and every level gives the same bits (tests/reco/reference_diff_test.cc compares each with
// the reference reconstruction, reco/reference/reconstruct_reference.h).
#pragma once

#include <string>

#if defined(__GNUC__) && defined(__x86_64__)
#define SDHCAL_HAVE_AVX512 1
// AVX-512 F (32-bit and 64-bit lanes), BW (8-bit and 16-bit lanes), VL and DQ: every x86-64
// CPU with AVX-512 since Skylake-SP (2017) and Zen 4 (2022) has all four.
#define SDHCAL_AVX512 __attribute__((target("avx512f,avx512bw,avx512vl,avx512dq,bmi,bmi2,popcnt")))
#else
#define SDHCAL_HAVE_AVX512 0
#endif

namespace sdhcal {

enum class SimdLevel {
  kPlain = 0,   ///< the plain C++ kernels (what the compiler makes of them), written for reading
  kSse2 = 1,    ///< the plain table with SSE2 kernels where they pay (every x86-64 CPU)
  kAvx512 = 2,  ///< the AVX-512 kernels
};

/// The best level this build, this CPU and SDHCAL_SIMD allow. SDHCAL_SIMD=plain or =sse2 caps
/// it there (as if the CPU had no more: tests then report the levels above as skipped); unset,
/// empty, "auto" or "avx512" leave the CPU's best. Read once.
SimdLevel SupportedSimdLevel();

/// The level whose kernels are in use: SupportedSimdLevel() unless SelectSimdLevel or a
/// ScopedSimdLevel chose another.
SimdLevel ActiveSimdLevel();

/// "plain", "sse2" or "avx512".
const char* SimdLevelName(SimdLevel level);

/// The level named "auto" (SupportedSimdLevel()), "plain", "sse2" or "avx512". Throws
/// std::invalid_argument, with a one-line reason, for another name or for a level above
/// SupportedSimdLevel().
SimdLevel ParseSimdLevel(const std::string& name);

/// Makes `level` (≤ SupportedSimdLevel(), else std::invalid_argument) the active one for the
/// whole process. Call before threads start (the command-line tools do, from --simd).
void SelectSimdLevel(SimdLevel level);

/// Runs the code in its scope at `level` (capped at the supported one), for tests that
/// compare the levels. Not thread-safe: tests set it before they start threads.
class ScopedSimdLevel {
 public:
  explicit ScopedSimdLevel(SimdLevel level);
  ~ScopedSimdLevel();
  ScopedSimdLevel(const ScopedSimdLevel&) = delete;
  ScopedSimdLevel& operator=(const ScopedSimdLevel&) = delete;

 private:
  SimdLevel previous_;
};

}  // namespace sdhcal
