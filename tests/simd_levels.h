// The SIMD levels a test runs in turn (reco/kernels/simd_level.h): the plain one always, and
// SSE2 and AVX-512 where the CPU has them (and SDHCAL_SIMD does not cap them), so that each is
// compared with the reference on this machine. A level the CPU lacks is reported: the test
// ends SKIPPED (GTEST_SKIP, which CTest's gtest discovery counts as skipped), never passed.
#pragma once

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "reco/kernels/simd_level.h"

namespace sdhcal::testing {

inline std::vector<SimdLevel> SimdLevelsToTest() {
  std::vector<SimdLevel> levels;
  for (const SimdLevel level : {SimdLevel::kPlain, SimdLevel::kSse2, SimdLevel::kAvx512}) {
    if (level <= SupportedSimdLevel()) levels.push_back(level);
  }
  return levels;
}

/// Runs body() once per level, that level active, with the level's name in failures. When the
/// CPU lacks a level the others still run, and the test is then marked skipped.
template <typename Body>
void ForEachSimdLevel(Body body) {
  for (const SimdLevel level : SimdLevelsToTest()) {
    SCOPED_TRACE(std::string("SIMD level: ") + SimdLevelName(level));
    const ScopedSimdLevel scoped(level);
    body();
    if (::testing::Test::HasFatalFailure()) return;
  }
  if (SupportedSimdLevel() != SimdLevel::kAvx512 && !::testing::Test::HasFailure()) {
    GTEST_SKIP() << "not every SIMD level is available (CPU or SDHCAL_SIMD): the best that ran is "
                 << SimdLevelName(SupportedSimdLevel());
  }
}

}  // namespace sdhcal::testing
