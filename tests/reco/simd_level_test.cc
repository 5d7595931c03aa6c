// The SIMD levels and the kernel tables (reco/kernels/): the level is capped at what the CPU
// has and restored after a scope, the table follows it, --simd names parse with a clear error,
// and each AVX-512 kernel gives exactly what its plain version gives on random inputs (the
// kernels new in the plain table since issue 30 in particular). Whole events are compared in
// reference_diff_test.cc.
#include <gtest/gtest.h>

#include <random>
#include <stdexcept>
#include <vector>

#include "reco/kernels/kernels.h"
#include "reco/kernels/simd_level.h"
#include "tests/simd_levels.h"

namespace sdhcal {
namespace {

TEST(SimdLevel, ScopedLevelIsCappedAndRestored) {
  const SimdLevel supported = SupportedSimdLevel();
  EXPECT_EQ(ActiveSimdLevel(), supported);
  EXPECT_EQ(&kernels::Active(), &kernels::KernelsFor(supported));
  {
    const ScopedSimdLevel plain(SimdLevel::kPlain);
    EXPECT_EQ(ActiveSimdLevel(), SimdLevel::kPlain);
    EXPECT_EQ(&kernels::Active(), &kernels::kPlainKernels);
    {
      const ScopedSimdLevel best(SimdLevel::kAvx512);
      EXPECT_EQ(ActiveSimdLevel(), supported);  // capped at what the CPU has
      EXPECT_EQ(kernels::Active().level, supported);
    }
    EXPECT_EQ(ActiveSimdLevel(), SimdLevel::kPlain);
  }
  EXPECT_EQ(ActiveSimdLevel(), supported);
  EXPECT_EQ(testing::SimdLevelsToTest().size(), static_cast<size_t>(supported) + 1);
  EXPECT_EQ(kernels::kSse2Kernels.level, SimdLevel::kSse2);
  EXPECT_EQ(kernels::kAvx512Kernels.level, SimdLevel::kAvx512);
}

TEST(SimdLevel, ParsesNamesAndRefusesWhatTheCpuLacks) {
  EXPECT_EQ(ParseSimdLevel("auto"), SupportedSimdLevel());
  EXPECT_EQ(ParseSimdLevel("plain"), SimdLevel::kPlain);
  EXPECT_THROW(ParseSimdLevel("sse9"), std::invalid_argument);
  if (SupportedSimdLevel() >= SimdLevel::kSse2) {
    EXPECT_EQ(ParseSimdLevel("sse2"), SimdLevel::kSse2);
  }
  if (SupportedSimdLevel() == SimdLevel::kAvx512) {
    EXPECT_EQ(ParseSimdLevel("avx512"), SimdLevel::kAvx512);
  } else {
    try {
      ParseSimdLevel("avx512");
      ADD_FAILURE() << "avx512 accepted without AVX-512";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("--simd=avx512"), std::string::npos) << e.what();
    }
  }
}

// The plain table against the SSE2 and the AVX-512 one (a test each), or a skip when the CPU
// lacks the level.
class KernelPair : public ::testing::TestWithParam<SimdLevel> {
 protected:
  void SetUp() override {
    if (GetParam() > SupportedSimdLevel()) {
      GTEST_SKIP() << SimdLevelName(GetParam()) << " not available";
    }
  }
  const kernels::Kernels& plain_ = kernels::kPlainKernels;
  const kernels::Kernels& vector_ = kernels::KernelsFor(GetParam());
  std::mt19937_64 rng_{30};
};

TEST_P(KernelPair, HotBinsGiveTheSameCodesAndLists) {
  for (int trial = 0; trial < 400; ++trial) {
    const int n = std::uniform_int_distribution<int>(1, 300)(rng_);
    const int n_rho = 320;
    const int spread = trial % 3 == 0 ? 40 : 300;  // hot bins within 64 bins, or spread out
    std::vector<int16_t> bins(n);
    for (int16_t& b : bins) {
      b = trial % 7 == 0 && rng_() % 10 == 0
              ? kernels::kRhoOutside
              : static_cast<int16_t>(std::uniform_int_distribution<int>(0, spread - 1)(rng_));
    }
    // The bins with ≥ 3 points, as the index lists them (both ways).
    std::vector<uint16_t> row_a(n_rho + 32, 0), row_b(n_rho + 32, 0);
    for (const int16_t b : bins) {
      if (b >= 0) ++row_a[b], ++row_b[b];
    }
    std::vector<int> hot_a(n_rho + 16), hot_b(n_rho + 16);
    const int n_hot = plain_.take_at_least_and_clear(row_a.data(), 0, n_rho - 1, 3, hot_a.data());
    ASSERT_EQ(vector_.take_at_least_and_clear(row_b.data(), 0, n_rho - 1, 3, hot_b.data()), n_hot);
    hot_a.resize(n_hot);
    hot_b.resize(n_hot);
    ASSERT_EQ(hot_a, hot_b);
    ASSERT_EQ(row_a, row_b);  // both zeroed
    if (n_hot == 0) continue;
    std::vector<int> codes_a(n + 16), codes_b(n + 16);
    const int m = plain_.hot_point_codes(bins.data(), n, hot_a.data(), n_hot, codes_a.data());
    ASSERT_EQ(vector_.hot_point_codes(bins.data(), n, hot_a.data(), n_hot, codes_b.data()), m);
    codes_a.resize(m);
    codes_b.resize(m);
    ASSERT_EQ(codes_a, codes_b);
  }
}

TEST_P(KernelPair, PeaksCountsAndHotPointsAgree) {
  for (int trial = 0; trial < 300; ++trial) {
    // Three rows of small counts with plateaus (ties) and the axis ends.
    const int n_rho = std::uniform_int_distribution<int>(1, 200)(rng_);
    std::vector<uint16_t> rows(3 * (n_rho + 16), 0);
    for (int r = 0; r < 3; ++r) {
      for (int b = 0; b < n_rho; ++b) rows[r * (n_rho + 16) + b] = rng_() % 9;
    }
    const uint16_t* up = rows.data();
    const uint16_t* row = up + n_rho + 16;
    const uint16_t* down = row + n_rho + 16;
    const int lo = std::uniform_int_distribution<int>(0, n_rho - 1)(rng_);
    const int hi = std::uniform_int_distribution<int>(lo, n_rho - 1)(rng_);
    std::vector<int> a(hi - lo + 1), b(hi - lo + 1);
    const int found = plain_.row_peaks(up, row, down, lo, hi, n_rho, 6, a.data());
    ASSERT_EQ(vector_.row_peaks(up, row, down, lo, hi, n_rho, 6, b.data()), found);
    a.resize(found);
    b.resize(found);
    ASSERT_EQ(a, b) << "trial " << trial;
  }
  // The confirmation's counts and transpose: 4 labels × 2 words per point.
  for (int trial = 0; trial < 200; ++trial) {
    const int points = 100, m = std::uniform_int_distribution<int>(1, 64)(rng_);
    std::vector<uint64_t> masks(points * 8);
    for (uint64_t& w : masks) w = rng_() & rng_() & rng_();
    std::vector<int> index(m);
    for (int& q : index) q = static_cast<int>(rng_() % points);
    for (int threshold = 1; threshold <= 7; ++threshold) {
      std::vector<uint64_t> scratch, at_a(8), at_b(8);
      plain_.count_at_least(masks.data(), 8, index.data(), m, threshold, &scratch, at_a.data());
      vector_.count_at_least(masks.data(), 8, index.data(), m, threshold, &scratch, at_b.data());
      ASSERT_EQ(at_a, at_b) << "threshold " << threshold;
      for (int w = 0; w < 2; ++w) {
        uint64_t rows = 0;
        for (int k = 0; k < 4; ++k) rows |= at_a[k * 2 + w];
        std::vector<uint64_t> pa(64, 7), pb(64, 7);
        plain_.hot_points_of_rows(masks.data(), 2, index.data(), m, at_a.data(), w, rows,
                                  pa.data());
        vector_.hot_points_of_rows(masks.data(), 2, index.data(), m, at_a.data(), w, rows,
                                   pb.data());
        ASSERT_EQ(pa, pb);
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Levels, KernelPair,
                         ::testing::Values(SimdLevel::kSse2, SimdLevel::kAvx512),
                         [](const ::testing::TestParamInfo<SimdLevel>& info) {
                           return std::string(SimdLevelName(info.param));
                         });

}  // namespace
}  // namespace sdhcal
