#include "fit/gaussian_fit.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "core/sample_rng.h"
#include "fit/two_step_gaussian.h"

namespace sdhcal::fit {
namespace {

TEST(GaussianFitTest, ExactGaussianBinsGiveExactParameters) {
  Histogram h = MakeHistogram(0, 20, 80);
  for (int b = 0; b < h.bins(); ++b) h.counts[b] = Gaussian(h.Center(b), 500, 9.3, 2.1);
  GaussianFit g = FitGaussian(h);
  ASSERT_TRUE(g.ok) << g.message;
  EXPECT_NEAR(g.mean, 9.3, 1e-7);
  EXPECT_NEAR(g.sigma, 2.1, 1e-7);
  EXPECT_NEAR(g.amplitude, 500, 1e-5);
  EXPECT_NEAR(g.chi2, 0, 1e-8);
  EXPECT_GT(g.mean_error, 0);
}

// Across many seeds, the fitted μ and σ of a sampled normal scatter around the truth as
// their errors say: pulls have mean ≈ 0 and RMS ≈ 1.
TEST(GaussianFitTest, PullsOfSampledNormalsAreStandard) {
  const int kSeeds = 300, kEvents = 5000;
  const double mu = 40.0, sigma = 4.0;
  double sum_pm = 0, sum_pm2 = 0, sum_ps = 0, sum_ps2 = 0;
  int within_mean = 0, within_sigma = 0;
  for (int seed = 0; seed < kSeeds; ++seed) {
    sdhcal::testing::SampleRng rng(1000 + seed);
    std::vector<double> v(kEvents);
    for (double& x : v) x = mu + sigma * rng.Normal();
    GaussianFit g = FitGaussian(HistogramFromSample(v));
    ASSERT_TRUE(g.ok) << g.message;
    const double pm = (g.mean - mu) / g.mean_error, ps = (g.sigma - sigma) / g.sigma_error;
    sum_pm += pm;
    sum_pm2 += pm * pm;
    sum_ps += ps;
    sum_ps2 += ps * ps;
    within_mean += std::abs(pm) < 1;
    within_sigma += std::abs(ps) < 1;
  }
  const double mean_pm = sum_pm / kSeeds, mean_ps = sum_ps / kSeeds;
  const double rms_pm = std::sqrt(sum_pm2 / kSeeds - mean_pm * mean_pm);
  const double rms_ps = std::sqrt(sum_ps2 / kSeeds - mean_ps * mean_ps);
  EXPECT_NEAR(mean_pm, 0, 0.2);
  EXPECT_NEAR(rms_pm, 1, 0.15);
  // Neyman's χ² (errors √n, ROOT's default) is known to bias σ low: the sparse tail bins
  // that fluctuate down weigh more. Here the bias is below one standard error (≈ 0.9 %).
  EXPECT_LT(mean_ps, 0.0);
  EXPECT_GT(mean_ps, -1.0);
  EXPECT_NEAR(rms_ps, 1, 0.25);
  EXPECT_NEAR(within_mean / double(kSeeds), 0.683, 0.08);
  printf("pulls: mu %.3f +- %.3f, sigma %.3f +- %.3f\n", mean_pm, rms_pm, mean_ps, rms_ps);
}

TEST(GaussianFitTest, EmptyBinsAreSkippedAndRangeIsRespected) {
  Histogram h = MakeHistogram(0, 10, 10);
  h.counts = {0, 0, 5, 20, 40, 20, 5, 0, 0, 1000};
  GaussianFit g = FitGaussian(h, 0, 8.9);  // last bin (centre 9.5) excluded
  ASSERT_TRUE(g.ok) << g.message;
  EXPECT_EQ(g.bins_used, 5);
  EXPECT_EQ(g.ndf, 2);
  EXPECT_NEAR(g.mean, 4.5, 1e-6);
}

TEST(GaussianFitTest, TooFewBinsIsNotOk) {
  Histogram h = MakeHistogram(0, 10, 10);
  h.counts[4] = 10;
  h.counts[5] = 12;
  GaussianFit g = FitGaussian(h);
  EXPECT_FALSE(g.ok);
  EXPECT_FALSE(g.message.empty());
}

// The second fit of the recipe, in ±1.5 σ where every bin is well filled, is unbiased.
TEST(TwoStepGaussianTest, PureGaussianSecondFitPullsAreStandard) {
  const int kSeeds = 200;
  double sum_ps = 0, sum_ps2 = 0, sum_pm = 0;
  for (int seed = 0; seed < kSeeds; ++seed) {
    sdhcal::testing::SampleRng rng(5000 + seed);
    std::vector<double> v(4000);
    for (double& x : v) x = 20 + 3 * rng.Normal();
    TwoStepResult r = FitTwoStepGaussian(v);
    ASSERT_TRUE(r.ok);
    const double ps = (r.sigma - 3) / r.sigma_error;
    sum_ps += ps;
    sum_ps2 += ps * ps;
    sum_pm += (r.mean - 20) / r.mean_error;
  }
  const double mean_ps = sum_ps / kSeeds;
  printf("two-step pulls: sigma %.3f rms %.3f, mu %.3f\n", mean_ps,
         std::sqrt(sum_ps2 / kSeeds - mean_ps * mean_ps), sum_pm / kSeeds);
  EXPECT_NEAR(mean_ps, 0, 0.3);
  EXPECT_NEAR(std::sqrt(sum_ps2 / kSeeds - mean_ps * mean_ps), 1, 0.2);
  EXPECT_NEAR(sum_pm / kSeeds, 0, 0.25);
}

// A Gaussian core plus a one-sided exponential tail (15 % of events, to high values):
// the full-range fit is pulled by the tail (and the sample RMS much more), the two-step
// second fit returns the core.
TEST(TwoStepGaussianTest, OneSidedTailReturnsCoreSigma) {
  const double mu = 50, sigma = 5;
  double sum_pull_sigma = 0, sum_pull_mean = 0;
  const int kSeeds = 40;
  for (int seed = 0; seed < kSeeds; ++seed) {
    sdhcal::testing::SampleRng rng(77 + seed);
    std::vector<double> v;
    for (int i = 0; i < 20000; ++i) {
      if (rng.Uniform() < 0.15) {
        v.push_back(mu + 2 * sigma + rng.Exponential(2 * sigma));
      } else {
        v.push_back(mu + sigma * rng.Normal());
      }
    }
    TwoStepResult r = FitTwoStepGaussian(v);
    ASSERT_TRUE(r.ok) << r.second.message;
    EXPECT_GT(r.first.sigma, 1.05 * sigma);  // the tail pulls the full-range fit
    EXPECT_LT(std::abs(r.sigma - sigma), std::abs(r.first.sigma - sigma));
    EXPECT_NEAR(r.sigma, sigma, 0.05 * sigma);
    EXPECT_NEAR(r.mean, mu, 0.05 * sigma);
    sum_pull_sigma += (r.sigma - sigma) / r.sigma_error;
    sum_pull_mean += (r.mean - mu) / r.mean_error;
    EXPECT_NEAR(r.relative, r.sigma / r.mean, 1e-12);
    EXPECT_GT(r.relative_error, 0);
  }
  // No bias beyond the statistical error, on average over seeds.
  printf("tail pulls: sigma %.3f mu %.3f\n", sum_pull_sigma / kSeeds, sum_pull_mean / kSeeds);
  EXPECT_NEAR(sum_pull_sigma / kSeeds, 0, 0.6);
  EXPECT_NEAR(sum_pull_mean / kSeeds, 0, 0.6);
}

}  // namespace
}  // namespace sdhcal::fit
