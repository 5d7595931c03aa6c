#include "fit/resolution_curve.h"

#include <gtest/gtest.h>

#include <vector>

#include "core/sample_rng.h"

namespace sdhcal::fit {
namespace {

TEST(ResolutionCurveTest, RecoversExactParameters) {
  std::vector<ResolutionPoint> pts;
  for (double e : {5.0, 10.0, 20.0, 30.0, 40.0, 50.0, 60.0, 70.0, 80.0}) {
    pts.push_back({e, ResolutionCurve(0.55, 0.06, 0.9, e), 0.002});
  }
  ResolutionCurveFit f = FitResolutionCurve(pts);
  ASSERT_TRUE(f.ok) << f.message;
  EXPECT_NEAR(f.a, 0.55, 1e-6);
  EXPECT_NEAR(f.b, 0.06, 1e-6);
  EXPECT_NEAR(f.c, 0.9, 1e-5);
  EXPECT_NEAR(f.chi2, 0, 1e-10);
  EXPECT_EQ(f.ndf, 6);
}

TEST(ResolutionCurveTest, NoisyPointsRecoverParametersWithinErrors) {
  int within = 0;
  const int kSeeds = 100;
  double sum_chi2 = 0;
  for (int seed = 0; seed < kSeeds; ++seed) {
    sdhcal::testing::SampleRng rng(seed + 5);
    std::vector<ResolutionPoint> pts;
    for (double e = 10; e <= 80; e += 10) {
      const double err = 0.003;
      pts.push_back({e, ResolutionCurve(0.6, 0.05, 1.0, e) + err * rng.Normal(), err});
    }
    ResolutionCurveFit f = FitResolutionCurve(pts);
    ASSERT_TRUE(f.ok) << f.message;
    within += std::abs(f.a - 0.6) < 3 * f.a_error && std::abs(f.b - 0.05) < 3 * f.b_error &&
              std::abs(f.c - 1.0) < 3 * f.c_error;
    sum_chi2 += f.chi2;
  }
  EXPECT_GE(within, 90);
  EXPECT_NEAR(sum_chi2 / kSeeds, 5.0, 1.0);  // ndf = 8 − 3
}

TEST(ResolutionCurveTest, TooFewPoints) {
  EXPECT_FALSE(FitResolutionCurve({{10, 0.2, 0.01}, {20, 0.15, 0.01}}).ok);
}

}  // namespace
}  // namespace sdhcal::fit
