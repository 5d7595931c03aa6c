#include "reco/track_fit.h"

#include <gtest/gtest.h>

#include <cmath>

namespace sdhcal {
namespace {

Cluster Make(int layer, double z, double x, double y, int size_i, int size_j) {
  Cluster c;
  c.layer = layer;
  c.z_cm = z;
  c.x_cm = x;
  c.y_cm = y;
  c.size_i = size_i;
  c.size_j = size_j;
  c.n_hits = 1;
  return c;
}

TEST(TrackFit, HandComputedChi2EqualWeights) {
  // x = 0, 1, 1, 0 at z = 0, p, 2p, 3p, sizes 1: by symmetry slope 0, intercept 0.5,
  // residuals ±0.5, σ² = pitch²/12, so χ² = 4 · 0.25 · 12 / pitch² and ndf = 2.
  const double p = 2.6131, pitch = 1.0408;
  Clusters c;
  c.clusters = {Make(0, 0, 0, 5, 1, 1), Make(1, p, 1, 5, 1, 1), Make(2, 2 * p, 1, 5, 1, 1),
                Make(3, 3 * p, 0, 5, 1, 1)};
  const std::vector<int> ids = {0, 1, 2, 3};
  const TrackFit fit = FitTrack(c, ids, pitch);
  ASSERT_TRUE(fit.ok());
  EXPECT_EQ(fit.n_layers, 4);
  EXPECT_EQ(fit.x.ndf, 2);
  EXPECT_NEAR(fit.x.slope, 0.0, 1e-12);
  EXPECT_NEAR(fit.x.intercept_cm, 0.5, 1e-12);
  EXPECT_NEAR(fit.x.chi2, 12.0 / (pitch * pitch), 1e-9);
  EXPECT_NEAR(fit.x.Chi2PerNdf(), 6.0 / (pitch * pitch), 1e-9);
  // y is constant: a perfect fit.
  EXPECT_NEAR(fit.y.chi2, 0.0, 1e-18);
  EXPECT_NEAR(fit.y.intercept_cm, 5.0, 1e-12);
}

TEST(TrackFit, HandComputedChi2WithClusterSizeWeights) {
  // x = 0, 1, 0 at z = 0, p, 2p with size_i = 1, 2, 1: weights 1, 1/4, 1 (× 12/pitch²).
  // Symmetric: slope 0, intercept = 0.25 / 2.25 = 1/9.
  // χ² = [2 · (1/9)² + (1/4) · (8/9)²] · 12/pitch² = (2/9) · 12/pitch², ndf = 1.
  const double p = 2.6131, pitch = 1.0408;
  Clusters c;
  c.clusters = {Make(0, 0, 0, 0, 1, 1), Make(1, p, 1, 0, 2, 1), Make(2, 2 * p, 0, 0, 1, 1)};
  const std::vector<int> ids = {0, 1, 2};
  const TrackFit fit = FitTrack(c, ids, pitch);
  ASSERT_TRUE(fit.ok());
  EXPECT_NEAR(fit.x.intercept_cm, 1.0 / 9.0, 1e-12);
  EXPECT_NEAR(fit.x.slope, 0.0, 1e-12);
  EXPECT_NEAR(fit.x.chi2, 2.0 / 9.0 * 12.0 / (pitch * pitch), 1e-9);
  EXPECT_EQ(fit.x.ndf, 1);
}

TEST(TrackFit, ExactLineIsRecovered) {
  Clusters c;
  for (int k = 0; k < 10; ++k) {
    const double z = 2.6131 * k;
    c.clusters.push_back(Make(k, z, 3.0 + 0.25 * z, 40.0 - 0.5 * z, 1 + k % 2, 2));
  }
  const std::vector<int> ids = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9};
  const TrackFit fit = FitTrack(c, ids, 1.0408);
  EXPECT_NEAR(fit.x.slope, 0.25, 1e-12);
  EXPECT_NEAR(fit.x.intercept_cm, 3.0, 1e-10);
  EXPECT_NEAR(fit.y.slope, -0.5, 1e-12);
  EXPECT_NEAR(fit.x.chi2, 0.0, 1e-15);
  EXPECT_EQ(fit.x.ndf, 8);
}

TEST(TrackFit, OneLayerIsDegenerateAndTwoClustersPerLayerCountOnce) {
  Clusters c;
  c.clusters = {Make(4, 10.4, 1, 1, 1, 1), Make(4, 10.4, 5, 1, 1, 1)};
  const std::vector<int> ids = {0, 1};
  const TrackFit fit = FitTrack(c, ids, 1.0408);
  EXPECT_FALSE(fit.ok());
  EXPECT_EQ(fit.n_layers, 1);
  EXPECT_TRUE(std::isinf(fit.x.Chi2PerNdf()));
}

}  // namespace
}  // namespace sdhcal
