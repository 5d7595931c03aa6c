#include "core/simd_level.h"

#include <algorithm>

namespace sdhcal {
namespace {

SimdLevel Detect() {
#if SDHCAL_HAVE_AVX512
  __builtin_cpu_init();
  if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw") &&
      __builtin_cpu_supports("avx512vl") && __builtin_cpu_supports("avx512dq") &&
      __builtin_cpu_supports("bmi2") && __builtin_cpu_supports("popcnt")) {
    return SimdLevel::kAvx512;
  }
#endif
  return SimdLevel::kPlain;
}

// Read on every call of a fast path: one load of a global, decided once at start-up.
SimdLevel g_active = Detect();

}  // namespace

SimdLevel SupportedSimdLevel() {
  static const SimdLevel supported = Detect();
  return supported;
}

SimdLevel ActiveSimdLevel() { return g_active; }

ScopedSimdLevel::ScopedSimdLevel(SimdLevel level) : previous_(g_active) {
  g_active = std::min(level, SupportedSimdLevel());
}

ScopedSimdLevel::~ScopedSimdLevel() { g_active = previous_; }

}  // namespace sdhcal
