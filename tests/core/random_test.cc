#include "core/random.h"

#include <gtest/gtest.h>

#include <cmath>

namespace sdhcal::sim {
namespace {

struct Moments {
  double mean = 0, var = 0;
};

template <typename F>
Moments Sample(int n, F f) {
  double s = 0, s2 = 0;
  for (int i = 0; i < n; ++i) {
    const double x = f();
    s += x;
    s2 += x * x;
  }
  Moments m;
  m.mean = s / n;
  m.var = s2 / n - m.mean * m.mean;
  return m;
}

TEST(RandomTest, StreamsAreReproducibleAndIndependent) {
  Rng a(42, 7), b(42, 7), c(42, 8), d(43, 7);
  const uint64_t a0 = a.Next();
  EXPECT_EQ(a0, b.Next());
  EXPECT_NE(a0, c.Next());
  EXPECT_NE(a0, d.Next());
}

TEST(RandomTest, UniformAndNormalMoments) {
  Rng rng(1);
  const Moments u = Sample(200000, [&] { return rng.Uniform(); });
  EXPECT_NEAR(u.mean, 0.5, 0.003);
  EXPECT_NEAR(u.var, 1.0 / 12.0, 0.001);
  const Moments n = Sample(200000, [&] { return rng.Normal(); });
  EXPECT_NEAR(n.mean, 0.0, 0.01);
  EXPECT_NEAR(n.var, 1.0, 0.01);
}

TEST(RandomTest, GammaHasMeanAndVarianceK) {
  Rng rng(2);
  for (double k : {0.5, 1.0, 2.0, 3.5, 8.0}) {
    const Moments m = Sample(200000, [&] { return rng.Gamma(k); });
    EXPECT_NEAR(m.mean, k, 0.02 * k) << "k=" << k;
    EXPECT_NEAR(m.var, k, 0.04 * k) << "k=" << k;
  }
}

TEST(RandomTest, PoissonHasMeanAndVarianceMu) {
  Rng rng(3);
  for (double mu : {0.3, 4.0, 29.0, 45.0, 400.0}) {
    const Moments m = Sample(100000, [&] { return static_cast<double>(rng.Poisson(mu)); });
    EXPECT_NEAR(m.mean, mu, 0.01 * mu + 0.01) << "mu=" << mu;
    EXPECT_NEAR(m.var, mu, 0.03 * mu + 0.01) << "mu=" << mu;
  }
  EXPECT_EQ(rng.Poisson(0.0), 0);
}

TEST(RandomTest, SpecialFunctionsMatchClosedForms) {
  EXPECT_NEAR(LogGamma(0.5), 0.5 * std::log(M_PI), 1e-10);
  EXPECT_NEAR(LogGamma(5.0), std::log(24.0), 1e-10);
  EXPECT_NEAR(LogGamma(20.5), std::lgamma(20.5), 1e-9);
  for (double x : {0.1, 1.0, 3.0, 12.0}) {
    EXPECT_NEAR(GammaQ(1.0, x), std::exp(-x), 1e-11);
    EXPECT_NEAR(GammaQ(2.0, x), std::exp(-x) * (1 + x), 1e-11);
  }
  EXPECT_NEAR(GammaQ(0.5, 2.0), std::erfc(std::sqrt(2.0)), 1e-11);
}

}  // namespace
}  // namespace sdhcal::sim
