#include "calib/calibrator.h"

#include <gtest/gtest.h>

#include <cmath>

#include "calib/synthetic_features.h"

namespace sdhcal::calib {
namespace {

using testing::MakeSyntheticTable;
using testing::SyntheticConfig;

double MaxRelativeDifference(const std::vector<double>& a, const std::vector<double>& b) {
  double worst = 0;
  for (size_t k = 0; k < a.size(); ++k) {
    worst = std::max(worst, std::abs(a[k] - b[k]) / std::max(std::abs(b[k]), 1e-12));
  }
  return worst;
}

class CalibratorModelTest : public ::testing::TestWithParam<EnergyModel> {};

TEST_P(CalibratorModelTest, RecoversKnownCoefficientsAndMatchesClosedForm) {
  SyntheticConfig sc;
  sc.model = GetParam();
  sc.params = sc.model == EnergyModel::kStandard ? testing::TrueStandard() : testing::TrueHt();
  sc.events = 40000;
  // Small noise: the synthetic beam energy carries the noise, and the weight 1/E_beam then
  // correlates with it (a bias ∝ σ²/E that real, fixed beam energies do not have).
  sc.stochastic = 0.15;
  const FeatureTable table = MakeSyntheticTable(sc);
  CalibConfig config = CalibConfig::Paper();
  config.model = sc.model;
  std::vector<double> errors_compressed;
  for (bool compress : {true, false}) {
    config.compress_blocks = compress;
    const CalibrationResult r = Calibrate(table, config);
    // Both block layouts give the same covariance (RᵀR = JᵀJ).
    if (compress) {
      errors_compressed = r.constants.errors;
    } else {
      EXPECT_LT(MaxRelativeDifference(r.constants.errors, errors_compressed), 1e-6);
    }
    const CalibrationConstants& c = r.constants;
    EXPECT_EQ(c.events_training, 20000);  // the even half
    const std::vector<double> closed = SolveClosedForm(SelectTraining(table, config),
                                                       config.model, config.n_scale);
    EXPECT_LT(MaxRelativeDifference(c.values, closed), 1e-6) << r.brief_report;
    for (size_t k = 0; k < c.values.size(); ++k) {
      EXPECT_LT(std::abs(c.values[k] - sc.params[k]), 4.5 * c.errors[k])
          << c.names[k] << " = " << c.values[k] << " ± " << c.errors[k] << ", true "
          << sc.params[k];
    }
    // The fit's χ² is below the true coefficients' χ² by about (parameters · 0.36), the
    // noise variance per unit weight (0.15² = 0.0225): a χ² with 9 or 10 degrees of freedom.
    double chi2_true = 0;
    for (const auto* f : SelectTraining(table, config)) {
      const double d = f->energy_gev - EvaluateEnergy(sc.model, sc.params, kDefaultNScale, *f);
      chi2_true += d * d / f->energy_gev;
    }
    EXPECT_GE(chi2_true, c.chi2);
    EXPECT_LT(chi2_true - c.chi2, 0.0225 * 40);
    EXPECT_NEAR(c.chi2 / c.ndf, 0.0225, 0.002);
  }
}

INSTANTIATE_TEST_SUITE_P(Models, CalibratorModelTest,
                         ::testing::Values(EnergyModel::kStandard, EnergyModel::kHtWeighted));

// The covariance errors are honest: over seeds, pulls of each parameter have RMS ≈ 1.
TEST(CalibratorTest, ParameterPullsHaveUnitWidth) {
  const int kSeeds = 30;
  const std::vector<double> truth = testing::TrueStandard();
  std::vector<double> sum2(truth.size(), 0.0);
  for (int seed = 0; seed < kSeeds; ++seed) {
    SyntheticConfig sc;
    sc.events = 8000;
    sc.stochastic = 0.15;
    sc.seed = 100 + seed;
    const CalibrationConstants c = Calibrate(MakeSyntheticTable(sc), CalibConfig::Paper()).constants;
    for (size_t k = 0; k < truth.size(); ++k) {
      const double pull = (c.values[k] - truth[k]) / c.errors[k];
      sum2[k] += pull * pull;
    }
  }
  for (size_t k = 0; k < truth.size(); ++k) {
    const double rms = std::sqrt(sum2[k] / kSeeds);
    EXPECT_GT(rms, 0.6) << k;
    EXPECT_LT(rms, 1.5) << k;
  }
}

TEST(CalibratorTest, RobustLossResistsOutliers) {
  SyntheticConfig sc;
  sc.events = 20000;
  FeatureTable table = MakeSyntheticTable(sc);
  // 3 % of events lose half their hits' worth of energy (leakage-like tail).
  sdhcal::testing::SampleRng rng(9);
  for (auto& f : table.rows) {
    if (rng.Uniform() < 0.03) f.energy_gev *= 2.0;
  }
  CalibConfig plain = CalibConfig::Paper();
  CalibConfig huber = CalibConfig::Paper();
  huber.loss = LossKind::kHuber;
  CalibConfig cauchy = CalibConfig::Paper();
  cauchy.loss = LossKind::kCauchy;
  const auto truth = testing::TrueStandard();
  // Compare the predicted energy of a typical 40 GeV event.
  EventFeatures probe;
  probe.n1 = 520;
  probe.n2 = 110;
  probe.n3 = 30;
  probe.nhit = 660;
  const double e_true = EvaluateEnergy(EnergyModel::kStandard, truth, kDefaultNScale, probe);
  const double e_plain = Calibrate(table, plain).constants.Evaluate(probe);
  const double e_huber = Calibrate(table, huber).constants.Evaluate(probe);
  const double e_cauchy = Calibrate(table, cauchy).constants.Evaluate(probe);
  EXPECT_GT(std::abs(e_plain - e_true), 0.01 * e_true);  // the tail drags the χ² fit
  EXPECT_LT(std::abs(e_huber - e_true), 0.5 * std::abs(e_plain - e_true));
  EXPECT_LT(std::abs(e_cauchy - e_true), 0.2 * std::abs(e_plain - e_true));
}

TEST(CalibratorTest, SelectionAndSplitAreAppliedAndRecorded) {
  SyntheticConfig sc;
  sc.events = 4000;
  sc.discrete_energy = true;
  FeatureTable table = MakeSyntheticTable(sc);
  // Make every 10th event muon-like (no shower start) and every 7th trackless.
  int expected = 0, expected_train = 0;
  for (auto& f : table.rows) {
    if (f.event % 10 == 3) f.shower_start = -1;
    if (f.event % 7 == 2) f.ntracks = 0;
    const bool pass = f.event % 10 != 3 && f.event % 7 != 2;
    expected += pass;
    expected_train += pass && f.event % 2 == 1;
  }
  CalibConfig config = CalibConfig::Paper();
  config.train = TrainingSplit::kOdd;
  const CalibrationConstants c = Calibrate(table, config).constants;
  EXPECT_EQ(c.events_read, 4000);
  EXPECT_EQ(c.events_selected, expected);
  EXPECT_EQ(c.events_training, expected_train);
  EXPECT_EQ(c.train, TrainingSplit::kOdd);
  EXPECT_FALSE(c.fiducial_applied);  // no centre columns, fiducial = auto
  EXPECT_EQ(c.energies_gev, (std::vector<double>{20, 40, 60, 80}));  // odd events of the cycle
  // Fiducial on without the columns is an error naming them.
  config.selection.fiducial = FiducialMode::kOn;
  try {
    Calibrate(table, config);
    ADD_FAILURE();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("cog_x_cm"), std::string::npos);
  }
}

TEST(CalibratorTest, FiducialCutUsesCentreColumns) {
  SyntheticConfig sc;
  sc.events = 2000;
  FeatureTable table = MakeSyntheticTable(sc);
  table.extra_columns = {"cog_x_cm", "cog_y_cm"};
  for (auto& f : table.rows) f.extra = {f.event % 4 == 0 ? 95.0 : 50.0, 50.0};
  CalibConfig config = CalibConfig::Paper();
  config.train = TrainingSplit::kAll;
  const CalibrationConstants c = Calibrate(table, config).constants;
  EXPECT_TRUE(c.fiducial_applied);
  EXPECT_EQ(c.events_selected, 1500);
}

TEST(CalibratorTest, BadInputsAreErrors) {
  SyntheticConfig sc;
  sc.events = 16;
  FeatureTable table = MakeSyntheticTable(sc);
  EXPECT_THROW(Calibrate(table, CalibConfig::Paper()), std::invalid_argument);  // 8 ≤ 9 parameters
  sc.events = 1000;
  table = MakeSyntheticTable(sc);
  CalibConfig config = CalibConfig::Paper();
  config.start = {1, 2, 3};
  EXPECT_THROW(Calibrate(table, config), std::invalid_argument);
}

TEST(CalibratorTest, StartingValuesDoNotChangeTheLinearSolution) {
  SyntheticConfig sc;
  sc.events = 6000;
  const FeatureTable table = MakeSyntheticTable(sc);
  CalibConfig a = CalibConfig::Paper(), b = CalibConfig::Paper();
  b.start = {1, -1, 1, -1, 1, -1, 1, -1, 1};
  EXPECT_LT(MaxRelativeDifference(Calibrate(table, a).constants.values,
                                  Calibrate(table, b).constants.values),
            1e-8);
}

}  // namespace
}  // namespace sdhcal::calib
