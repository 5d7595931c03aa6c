#include "calib/energy_model.h"

#include <gtest/gtest.h>

namespace sdhcal::calib {
namespace {

EventFeatures Example() {
  EventFeatures f;
  f.n1 = 600;
  f.n2 = 300;
  f.n3 = 100;
  f.nhit = 1000;
  f.nht1 = 50;
  f.nht2 = 20;
  f.nht3 = 10;
  f.nht = 80;
  return f;
}

TEST(EnergyModelTest, StandardBasisIsCountsTimesPowersOfScaledN) {
  double b[10];
  ModelBasis(EnergyModel::kStandard, Example(), 1e-3, b);  // x = 1
  const double want[9] = {600, 600, 600, 300, 300, 300, 100, 100, 100};
  for (int k = 0; k < 9; ++k) EXPECT_DOUBLE_EQ(b[k], want[k]) << k;
  ModelBasis(EnergyModel::kStandard, Example(), 2e-3, b);  // x = 2
  EXPECT_DOUBLE_EQ(b[1], 1200);
  EXPECT_DOUBLE_EQ(b[2], 2400);
  EXPECT_DOUBLE_EQ(b[8], 400);
}

TEST(EnergyModelTest, HtBasisUsesPrimedCountsAndTrackHits) {
  double b[10];
  ModelBasis(EnergyModel::kHtWeighted, Example(), 1e-3, b);
  // N = 550 + 280 + 90 + 80 = 1000, x = 1.
  const double want[10] = {550, 550, 550, 280, 280, 280, 90, 90, 90, 80};
  for (int k = 0; k < 10; ++k) EXPECT_DOUBLE_EQ(b[k], want[k]) << k;
  EXPECT_DOUBLE_EQ(ModelN(EnergyModel::kHtWeighted, Example()), 1000);
}

TEST(EnergyModelTest, EvaluateEnergyIsThePaperFormula) {
  // α = 0.04 + 0.01 x, β = 0.1, γ = 0.2 − 0.05 x², c = 0.03 at x = 0.5 (N = 1000, scale 5e-4).
  const std::vector<double> p = {0.04, 0.01, 0, 0.1, 0, 0, 0.2, 0, -0.05, 0.03};
  const double x = 0.5;
  const double alpha = 0.04 + 0.01 * x, gamma = 0.2 - 0.05 * x * x;
  EXPECT_NEAR(EvaluateEnergy(EnergyModel::kStandard, p, 5e-4, Example()),
              alpha * 600 + 0.1 * 300 + gamma * 100, 1e-12);
  EXPECT_NEAR(EvaluateEnergy(EnergyModel::kHtWeighted, p, 5e-4, Example()),
              alpha * 550 + 0.1 * 280 + gamma * 90 + 0.03 * 80, 1e-12);
  const ThresholdWeights w = WeightsAt(EnergyModel::kHtWeighted, p, 5e-4, 1000);
  EXPECT_DOUBLE_EQ(w.alpha, alpha);
  EXPECT_DOUBLE_EQ(w.gamma, gamma);
  EXPECT_DOUBLE_EQ(w.c, 0.03);
}

TEST(EnergyModelTest, NamesAndParsing) {
  EXPECT_EQ(NumParameters(EnergyModel::kStandard), 9);
  EXPECT_EQ(NumParameters(EnergyModel::kHtWeighted), 10);
  EXPECT_EQ(ParameterNames(EnergyModel::kHtWeighted).back(), "c");
  EXPECT_EQ(ParameterNames(EnergyModel::kStandard)[4], "beta1");
  EXPECT_EQ(ParseModelName("ht"), EnergyModel::kHtWeighted);
  EXPECT_THROW(ParseModelName("HT"), std::invalid_argument);
}

}  // namespace
}  // namespace sdhcal::calib
