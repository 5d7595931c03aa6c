// The SIMD levels a test runs in turn (reco/kernels/simd_level.h): the plain one always, and
// the AVX-512 one where the CPU has it (and SDHCAL_SIMD does not cap it at plain), so that each
// is compared with the reference on this machine. A level the CPU lacks is reported: the test
// ends SKIPPED (GTEST_SKIP, which CTest's gtest discovery counts as skipped), never passed.
#pragma once

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "reco/kernels/simd_level.h"

namespace sdhcal::testing {

inline std::vector<SimdLevel> SimdLevelsToTest() {
  std::vector<SimdLevel> levels = {SimdLevel::kPlain};
  if (SupportedSimdLevel() == SimdLevel::kAvx512) levels.push_back(SimdLevel::kAvx512);
  return levels;
}

/// Runs body() once per level, that level active, with the level's name in failures. When the
/// CPU lacks AVX-512 the plain level still runs, and the test is then marked skipped.
template <typename Body>
void ForEachSimdLevel(Body body) {
  for (const SimdLevel level : SimdLevelsToTest()) {
    SCOPED_TRACE(std::string("SIMD level: ") + SimdLevelName(level));
    const ScopedSimdLevel scoped(level);
    body();
    if (::testing::Test::HasFatalFailure()) return;
  }
  if (SupportedSimdLevel() != SimdLevel::kAvx512 && !::testing::Test::HasFailure()) {
    GTEST_SKIP() << "AVX-512 not available (CPU or SDHCAL_SIMD=plain): only the plain level ran";
  }
}

}  // namespace sdhcal::testing
