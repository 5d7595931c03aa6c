// Which hand-written vector paths this CPU runs (issue 18). Fast paths written with AVX-512
// intrinsics (512-bit registers and mask registers) are chosen at run time, so one build runs
// on any x86-64 CPU; every path gives the same bits as the plain code (tests compare them,
// forcing each level in turn with ScopedSimdLevel).
#pragma once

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
  kPlain = 0,   ///< the baseline code (SSE2 on x86-64, and compiler-cloned AVX2 loops)
  kAvx512 = 1,  ///< the AVX-512 paths
};

/// The best level this build and CPU support.
SimdLevel SupportedSimdLevel();

/// The level in use: SupportedSimdLevel() unless a ScopedSimdLevel lowers it.
SimdLevel ActiveSimdLevel();

/// A mask of lanes [0, count) for 8, 16 or 32 lanes (count ≥ 32: all 32; count ≥ 0): the
/// lanes of a vector loop's last, partial step.
inline unsigned FirstLanes(int count) { return count >= 32 ? 0xFFFFFFFFu : (1u << count) - 1u; }

/// True when the AVX-512 paths are in use.
inline bool UseAvx512() { return ActiveSimdLevel() == SimdLevel::kAvx512; }

/// Runs the code in its scope at `level` (capped at the supported one), for tests that
/// compare the paths. Not thread-safe: tests set it before they start threads.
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
