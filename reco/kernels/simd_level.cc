#include "reco/kernels/simd_level.h"

#include <algorithm>
#include <cstdlib>
#include <stdexcept>

#include "reco/kernels/kernels.h"

namespace sdhcal {

const kernels::Kernels* kernels::internal::active = &kernels::kPlainKernels;

namespace {

SimdLevel CpuLevel() {
#if defined(__SSE2__)
  SimdLevel level = SimdLevel::kSse2;
#else
  SimdLevel level = SimdLevel::kPlain;
#endif
#if SDHCAL_HAVE_AVX512
  __builtin_cpu_init();
  if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw") &&
      __builtin_cpu_supports("avx512vl") && __builtin_cpu_supports("avx512dq") &&
      __builtin_cpu_supports("bmi2") && __builtin_cpu_supports("popcnt")) {
    level = SimdLevel::kAvx512;
  }
#endif
  return level;
}

// The CPU's level, capped by SDHCAL_SIMD=plain or =sse2 (a test harness pretending the CPU
// has no more). Other values (auto, avx512, empty, a typo) leave the CPU's level.
SimdLevel Detect() {
  const char* env = std::getenv("SDHCAL_SIMD");
  const std::string cap = env ? env : "";
  if (cap == "plain") return SimdLevel::kPlain;
  if (cap == "sse2") return std::min(CpuLevel(), SimdLevel::kSse2);
  return CpuLevel();
}

// The active level, and the kernels' table with it from start-up on (before, the plain
// table serves and g_active reads kPlain).
SimdLevel g_active = [] {
  const SimdLevel level = SupportedSimdLevel();
  kernels::internal::active = &kernels::KernelsFor(level);
  return level;
}();

void Activate(SimdLevel level) {
  g_active = level;
  kernels::internal::active = &kernels::KernelsFor(level);
}

}  // namespace

SimdLevel SupportedSimdLevel() {
  static const SimdLevel supported = Detect();
  return supported;
}

SimdLevel ActiveSimdLevel() { return g_active; }

const char* SimdLevelName(SimdLevel level) {
  switch (level) {
    case SimdLevel::kAvx512:
      return "avx512";
    case SimdLevel::kSse2:
      return "sse2";
    case SimdLevel::kPlain:
      break;
  }
  return "plain";
}

SimdLevel ParseSimdLevel(const std::string& name) {
  SimdLevel level;
  if (name == "auto") {
    return SupportedSimdLevel();
  } else if (name == "plain") {
    level = SimdLevel::kPlain;
  } else if (name == "sse2") {
    level = SimdLevel::kSse2;
  } else if (name == "avx512") {
    level = SimdLevel::kAvx512;
  } else {
    throw std::invalid_argument("--simd=" + name + ": expected auto, plain, sse2 or avx512");
  }
  if (level > SupportedSimdLevel()) {
    throw std::invalid_argument(
        "--simd=" + name + ": this CPU (or SDHCAL_SIMD) does not allow it; the best here is " +
        SimdLevelName(SupportedSimdLevel()));
  }
  return level;
}

void SelectSimdLevel(SimdLevel level) {
  if (level > SupportedSimdLevel()) {
    throw std::invalid_argument(std::string("SIMD level ") + SimdLevelName(level) +
                                " is not available on this CPU");
  }
  Activate(level);
}

ScopedSimdLevel::ScopedSimdLevel(SimdLevel level) : previous_(g_active) {
  Activate(std::min(level, SupportedSimdLevel()));
}

ScopedSimdLevel::~ScopedSimdLevel() { Activate(previous_); }

}  // namespace sdhcal
