#include "fit/histogram.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/sample_rng.h"

namespace sdhcal::fit {
namespace {

TEST(HistogramTest, FillsBinsAndOverflow) {
  Histogram h = MakeHistogram(0.0, 10.0, 5);
  for (double x : {-1.0, 0.0, 1.99, 2.0, 9.999, 10.0, 11.0}) h.Fill(x);
  EXPECT_EQ(h.counts, (std::vector<double>{2, 1, 0, 0, 1}));
  EXPECT_EQ(h.underflow, 1);
  EXPECT_EQ(h.overflow, 2);
  EXPECT_DOUBLE_EQ(h.Center(0), 1.0);
  EXPECT_DOUBLE_EQ(h.Integral(), 4);
}

TEST(HistogramTest, SampleRuleFollowsFreedmanDiaconisAndKeepsAll) {
  sdhcal::testing::SampleRng rng(7);
  std::vector<double> v(8000);
  for (double& x : v) x = 50 + 5 * rng.Normal();
  Histogram h = HistogramFromSample(v);
  // Every value of a Gaussian sample lies within ±10 robust σ: nothing lost.
  EXPECT_DOUBLE_EQ(h.Integral(), 8000);
  // Bin width ≈ 2·IQR·n^(-1/3) = 2 · 1.349 · 5 / 20 ≈ 0.674.
  EXPECT_NEAR(h.width(), 2 * 1.349 * 5 / std::cbrt(8000.0), 0.05);
}

TEST(HistogramTest, OutliersAreClippedToTheRobustRange) {
  std::vector<double> v;
  for (int i = 0; i < 1000; ++i) v.push_back(i % 100);  // IQR ≈ 49.5, median 49.5
  v.push_back(1e9);
  Histogram h = HistogramFromSample(v);
  const double limit = Quantile(v, 0.5) + 10 * (Quantile(v, 0.75) - Quantile(v, 0.25)) / 1.349;
  EXPECT_NEAR(h.hi, limit, 1e-6);
  EXPECT_EQ(h.overflow, 1);
}

TEST(HistogramTest, ConstantAndEmptySamples) {
  std::vector<double> v(100, 3.0);
  Histogram h = HistogramFromSample(v);
  EXPECT_EQ(h.bins(), 10);
  EXPECT_DOUBLE_EQ(h.Integral(), 100);
  EXPECT_EQ(HistogramFromSample(std::vector<double>{}).bins(), 10);
}

TEST(HistogramTest, Quantile) {
  std::vector<double> v = {4, 1, 3, 2, 5};
  EXPECT_DOUBLE_EQ(Quantile(v, 0.5), 3);
  EXPECT_DOUBLE_EQ(Quantile(v, 0.25), 2);
  EXPECT_DOUBLE_EQ(Quantile(v, 1.0), 5);
}

}  // namespace
}  // namespace sdhcal::fit
