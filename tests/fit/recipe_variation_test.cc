// The knobs the report's systematics turn (fit/histogram.h BinningConfig, fit/two_step_gaussian.h
// first_fit_tail) do what they say, and on a pure Gaussian none of them moves the answer by
// more than its statistical error.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "fit/histogram.h"
#include "fit/two_step_gaussian.h"
#include "core/sample_rng.h"

namespace sdhcal::fit {
namespace {

std::vector<double> Normal(int n, double mean, double sigma, uint64_t seed) {
  sdhcal::testing::SampleRng rng(seed);
  std::vector<double> v(n);
  for (double& x : v) x = mean + sigma * rng.Normal();
  return v;
}

TEST(RecipeVariationTest, WidthFactorScalesTheFreedmanDiaconisWidth) {
  const std::vector<double> v = Normal(8000, 50, 5, 11);
  const Histogram nominal = HistogramFromSample(v);
  BinningConfig half;
  half.width_factor = 0.5;
  const Histogram fine = HistogramFromSample(v, half);
  // Same range, twice the bins (± 1 from the rounding up of the bin count).
  EXPECT_DOUBLE_EQ(fine.lo, nominal.lo);
  EXPECT_NEAR(fine.bins(), 2 * nominal.bins(), 1);
  EXPECT_DOUBLE_EQ(fine.Integral(), 8000);
}

TEST(RecipeVariationTest, FixedBinsOverrideTheRule) {
  const std::vector<double> v = Normal(3000, 20, 2, 12);
  BinningConfig fixed;
  fixed.fixed_bins = 40;
  const Histogram h = HistogramFromSample(v, fixed);
  EXPECT_EQ(h.bins(), 40);
  EXPECT_DOUBLE_EQ(h.lo, HistogramFromSample(v).lo);
  EXPECT_DOUBLE_EQ(h.Integral(), 3000);
}

TEST(RecipeVariationTest, FirstFitTailNarrowsTheFirstFitRange) {
  const std::vector<double> v = Normal(5000, 30, 3, 13);
  TwoStepConfig tail;
  tail.first_fit_tail = 0.05;
  const TwoStepResult all = FitTwoStepGaussian(v);
  const TwoStepResult cut = FitTwoStepGaussian(v, tail);
  ASSERT_TRUE(all.ok);
  ASSERT_TRUE(cut.ok);
  // The 5 % and 95 % quantiles of N(30, 3) are 30 ∓ 1.645 · 3; the range is made of bin
  // centres inside them, so it lies within one bin width.
  const double w = cut.histogram.width();
  EXPECT_NEAR(cut.first.range_lo, 30 - 1.645 * 3, w);
  EXPECT_NEAR(cut.first.range_hi, 30 + 1.645 * 3, w);
  EXPECT_LT(cut.first.range_hi - cut.first.range_lo, all.first.range_hi - all.first.range_lo);
}

TEST(RecipeVariationTest, VariationsOfAGaussianStayWithinTheirErrors) {
  const std::vector<double> v = Normal(4000, 40, 4, 14);
  const TwoStepResult nominal = FitTwoStepGaussian(v);
  ASSERT_TRUE(nominal.ok);
  std::vector<TwoStepConfig> variations(5);
  variations[0].binning.width_factor = 0.5;
  variations[1].binning.width_factor = 2;
  variations[2].binning.fixed_bins = 40;
  variations[3].window_sigmas = 1.25;
  variations[4].first_fit_tail = 0.05;
  for (const TwoStepConfig& c : variations) {
    const TwoStepResult r = FitTwoStepGaussian(v, c);
    ASSERT_TRUE(r.ok);
    // On the same events the variations are strongly correlated with the nominal fit: a
    // shift of 3 statistical errors would mean the knob changed the estimator, not the noise.
    EXPECT_NEAR(r.mean, nominal.mean, 3 * nominal.mean_error);
    EXPECT_NEAR(r.sigma, nominal.sigma, 3 * nominal.sigma_error);
  }
}

}  // namespace
}  // namespace sdhcal::fit
