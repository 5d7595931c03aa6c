// The vector paths a test runs in turn (core/simd_level.h): the plain one always, and the
// AVX-512 one where the CPU has it, so that each is compared with the reference on this machine.
#pragma once

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/simd_level.h"

namespace sdhcal::testing {

inline std::vector<SimdLevel> SimdLevelsToTest() {
  std::vector<SimdLevel> levels = {SimdLevel::kPlain};
  if (SupportedSimdLevel() == SimdLevel::kAvx512) levels.push_back(SimdLevel::kAvx512);
  return levels;
}

inline std::string SimdLevelName(SimdLevel level) {
  return level == SimdLevel::kAvx512 ? "AVX-512" : "plain";
}

/// Runs body() once per level, that level active, with the level's name in failures.
template <typename Body>
void ForEachSimdLevel(Body body) {
  for (const SimdLevel level : SimdLevelsToTest()) {
    SCOPED_TRACE("vector path: " + SimdLevelName(level));
    const ScopedSimdLevel scoped(level);
    body();
    if (::testing::Test::HasFatalFailure()) return;
  }
}

}  // namespace sdhcal::testing
