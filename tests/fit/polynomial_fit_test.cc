// fit/polynomial_fit.h: the fit recovers a known polynomial exactly from exact points, and
// within its errors (pulls of unit width over many noisy samples) from noisy ones; the
// profile's means and errors are those of its bins.
#include "fit/polynomial_fit.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace sdhcal::fit {
namespace {

double Truth(double t) { return 700.0 - 6.0 * t - 0.45 * t * t; }

TEST(PolynomialFitTest, ExactPointsGiveTheCoefficients) {
  std::vector<ProfilePoint> points;
  for (int b = 0; b < 20; ++b) {
    const double t = 0.25 + 0.45 * b;
    points.push_back({t, Truth(t), 1.5, 10});
  }
  const PolynomialFit f = FitPolynomial(points, 2);
  ASSERT_TRUE(f.ok);
  ASSERT_EQ(f.coefficients.size(), 3u);
  EXPECT_NEAR(f.coefficients[0], 700.0, 1e-9);
  EXPECT_NEAR(f.coefficients[1], -6.0, 1e-9);
  EXPECT_NEAR(f.coefficients[2], -0.45, 1e-10);
  EXPECT_NEAR(f.chi2, 0.0, 1e-12);
  EXPECT_EQ(f.ndf, 17);
  EXPECT_NEAR(f.Eval(3.0), Truth(3.0), 1e-9);
  // A cubic through the same points has a zero cubic term.
  const PolynomialFit cubic = FitPolynomial(points, 3);
  ASSERT_TRUE(cubic.ok);
  EXPECT_NEAR(cubic.coefficients[3], 0.0, 1e-10);
}

TEST(PolynomialFitTest, NoisyPointsGivePullsOfUnitWidth) {
  // 400 samples of 20 points with Gaussian errors σ: the pulls (fit − truth)/error of each
  // coefficient have mean 0 and RMS 1 within their statistics (±0.15 on the RMS at 5σ).
  std::mt19937_64 rng(7);
  std::normal_distribution<double> gauss;
  double sum[3] = {}, sum2[3] = {}, chi2 = 0;
  const double truth[3] = {700.0, -6.0, -0.45};
  const int samples = 400;
  for (int s = 0; s < samples; ++s) {
    std::vector<ProfilePoint> points;
    for (int b = 0; b < 20; ++b) {
      const double t = 0.225 + 0.45 * b, sigma = 2.0 + 0.1 * b;
      points.push_back({t, Truth(t) + sigma * gauss(rng), sigma, 10});
    }
    const PolynomialFit f = FitPolynomial(points, 2);
    ASSERT_TRUE(f.ok);
    chi2 += f.chi2 / f.ndf;
    for (int k = 0; k < 3; ++k) {
      const double pull = (f.coefficients[k] - truth[k]) / std::sqrt(f.covariance[k * 3 + k]);
      sum[k] += pull;
      sum2[k] += pull * pull;
    }
  }
  for (int k = 0; k < 3; ++k) {
    const double mean = sum[k] / samples, rms = std::sqrt(sum2[k] / samples - mean * mean);
    EXPECT_NEAR(mean, 0.0, 0.25) << "coefficient " << k;
    EXPECT_NEAR(rms, 1.0, 0.15) << "coefficient " << k;
  }
  EXPECT_NEAR(chi2 / samples, 1.0, 0.05);
}

TEST(PolynomialFitTest, TooFewPointsFail) {
  const std::vector<ProfilePoint> points = {{0, 1, 1, 5}, {1, 2, 1, 5}, {2, 3, 0, 1}};
  EXPECT_FALSE(FitPolynomial(points, 2).ok);  // the third point has no error: not fitted
  EXPECT_TRUE(FitPolynomial(points, 1).ok);
  EXPECT_THROW(FitPolynomial(points, 7), std::invalid_argument);
}

TEST(ProfileTest, BinMeansAndErrorsOfTheMean) {
  const std::vector<double> x = {0.1, 0.2, 0.3, 1.5, 1.6, 2.0, 5.0};
  const std::vector<double> y = {1, 2, 3, 10, 20, 7, 99};
  const std::vector<ProfilePoint> p = Profile(x, y, 2, 0.0, 2.0);
  ASSERT_EQ(p.size(), 2u);
  EXPECT_DOUBLE_EQ(p[0].x, 0.5);
  EXPECT_EQ(p[0].entries, 3);
  EXPECT_DOUBLE_EQ(p[0].y, 2.0);
  EXPECT_NEAR(p[0].error, std::sqrt(1.0 / 3.0), 1e-12);  // sample variance 1, n = 3
  EXPECT_EQ(p[1].entries, 3);                              // 2.0 at the upper edge is kept
  EXPECT_NEAR(p[1].y, 37.0 / 3.0, 1e-12);
}

}  // namespace
}  // namespace sdhcal::fit
