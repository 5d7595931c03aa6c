#include "calib/inverse_response.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "calib/calibrator.h"
#include "calib/constants.h"
#include "fit/two_step_gaussian.h"
#include "io/input_error.h"
#include "calib/synthetic_features.h"
#include "core/sample_rng.h"

namespace sdhcal::calib {
namespace {

// Beam runs whose response is known and invertible: at each beam energy E the true model
// energy E_true(counts) is Gaussian around E with σ = stochastic · √E. The counts are made by
// drawing the threshold and track fractions, then solving E_true(counts(N)) = target for N.
// So the true parameters are an inverse response (every peak of E_true is on E_beam), and a
// regression of E_beam on the counts shrinks towards the middle energies.
struct BeamConfig {
  EnergyModel model = EnergyModel::kStandard;
  int per_energy = 2500;
  double stochastic = 0.3;  ///< GeV^½: 9.5 % at 10 GeV, 3.4 % at 80 GeV
  uint64_t seed = 1;
};

std::vector<double> Truth(EnergyModel model) {
  return model == EnergyModel::kStandard ? testing::TrueStandard() : testing::TrueHt();
}

EventFeatures Counts(double n, double f2, double f3, double ft) {
  EventFeatures f;
  f.n3 = static_cast<int>(std::lround(n * f3));
  f.n2 = static_cast<int>(std::lround(n * f2));
  f.n1 = static_cast<int>(std::lround(n)) - f.n2 - f.n3;
  f.nhit = f.n1 + f.n2 + f.n3;
  f.nht1 = static_cast<int>(std::lround(f.n1 * ft));
  f.nht2 = static_cast<int>(std::lround(f.n2 * ft * 0.5));
  f.nht3 = static_cast<int>(std::lround(f.n3 * ft * 0.3));
  f.nht = f.nht1 + f.nht2 + f.nht3;
  return f;
}

FeatureTable MakeBeamRuns(const BeamConfig& cfg) {
  sdhcal::testing::SampleRng rng(cfg.seed);
  const std::vector<double> truth = Truth(cfg.model);
  FeatureTable table;
  for (int i = 0; i < 8 * cfg.per_energy; ++i) {
    const double e = 10.0 * (1 + (i / 2) % 8);  // both halves hold every energy
    const double target = e + cfg.stochastic * std::sqrt(e) * rng.Normal();
    const double f3 = std::clamp(0.04 + 0.0005 * e + 0.01 * rng.Normal(), 0.005, 0.2);
    const double f2 = std::clamp(0.15 + 0.001 * e + 0.02 * rng.Normal(), 0.02, 0.4);
    const double ft = std::clamp(0.1 + 0.03 * rng.Normal(), 0.01, 0.3);
    double lo = 5, hi = 5000;  // E_true grows with N over this range
    for (int step = 0; step < 60; ++step) {
      const double mid = 0.5 * (lo + hi);
      const double e_mid =
          EvaluateEnergy(cfg.model, truth, kDefaultNScale, Counts(mid, f2, f3, ft));
      (e_mid < target ? lo : hi) = mid;
    }
    EventFeatures f = Counts(0.5 * (lo + hi), f2, f3, ft);
    f.run = 1;
    f.event = static_cast<uint64_t>(i);
    f.particle = "pi-";
    f.energy_gev = e;
    f.ntracks = 1 + static_cast<int>(rng.Below(6));
    f.shower_start = static_cast<int>(rng.Below(20));
    table.rows.push_back(f);
  }
  return table;
}

// The two-step peak of E_reco (model and correction) per beam energy, over the training half
// (`training`) or the other one, as the report fits it.
std::map<double, fit::TwoStepResult> Peaks(const FeatureTable& table,
                                           const CalibrationConstants& c, bool training) {
  std::map<double, std::vector<double>> values;
  for (const EventFeatures& f : table.rows) {
    if (InTraining(c.train, f.event) == training) values[f.energy_gev].push_back(c.Evaluate(f));
  }
  std::map<double, fit::TwoStepResult> peaks;
  for (const auto& [e, v] : values) peaks[e] = fit::FitTwoStepGaussian(v);
  return peaks;
}

double MaxDeviation(const std::map<double, fit::TwoStepResult>& peaks) {
  double dev = 0;
  for (const auto& [e, p] : peaks) dev = std::max(dev, std::abs(p.mean / e - 1));
  return dev;
}

CalibConfig Inverse(EnergyModel model) {
  CalibConfig config = CalibConfig::Paper();
  config.model = model;
  config.objective = FitObjective::kInverseResponse;
  return config;
}

TEST(InverseResponseTest, PutsEveryTrainingPeakOnTheBeamEnergy) {
  for (EnergyModel model : {EnergyModel::kStandard, EnergyModel::kHtWeighted}) {
    SCOPED_TRACE(ModelName(model));
    BeamConfig bc;
    bc.model = model;
    const FeatureTable table = MakeBeamRuns(bc);
    CalibConfig regression = CalibConfig::Paper();
    regression.model = model;
    const CalibrationConstants reg = Calibrate(table, regression).constants;
    const CalibrationConstants inv = Calibrate(table, Inverse(model)).constants;
    const auto reg_peaks = Peaks(table, reg, true);
    const auto inv_peaks = Peaks(table, inv, true);
    ASSERT_EQ(inv_peaks.size(), 8u);
    for (const auto& [e, p] : inv_peaks) {
      ASSERT_TRUE(p.ok) << e;
      EXPECT_NEAR(p.mean / e, 1.0, 1e-3) << e << " GeV";
    }
    // The regression of the same data misses (+1.6 % at 10 GeV, −1.0 % at 80 GeV): the
    // shrinkage this objective exists to remove.
    EXPECT_GT(MaxDeviation(reg_peaks), 8e-3);
    EXPECT_EQ(inv.objective, FitObjective::kInverseResponse);
    EXPECT_EQ(reg.objective, FitObjective::kRegression);
    // The record is the same two-step fit on the same events.
    EXPECT_NEAR(inv.inverse_response.max_peak_deviation, MaxDeviation(inv_peaks), 1e-12);
    EXPECT_GE(inv.inverse_response.iterations, 1);
    EXPECT_EQ(inv.inverse_response.regulariser_weight, InverseResponseConfig{}.regulariser_weight);
    // On the independent half the peaks are on E_beam within their errors.
    for (const auto& [e, p] : Peaks(table, inv, false)) {
      EXPECT_LT(std::abs(p.mean - e), 4 * p.mean_error) << e << " GeV, evaluation half";
    }
    for (double err : inv.errors) EXPECT_GT(err, 0);
  }
}

TEST(InverseResponseTest, RobustLossAndBothBlockLayoutsWork) {
  const FeatureTable table = MakeBeamRuns(BeamConfig{});
  CalibConfig per_event = Inverse(EnergyModel::kStandard);
  per_event.compress_blocks = false;
  CalibConfig huber = Inverse(EnergyModel::kStandard);
  huber.loss = LossKind::kHuber;
  for (const CalibConfig& config : {per_event, huber}) {
    const CalibrationConstants c = Calibrate(table, config).constants;
    EXPECT_LT(MaxDeviation(Peaks(table, c, true)), 2e-3) << LossName(config.loss);
    EXPECT_EQ(c.loss, config.loss);
  }
}

TEST(InverseResponseTest, LinearityCorrectionAfterItIsNearIdentity) {
  const FeatureTable table = MakeBeamRuns(BeamConfig{});
  CalibConfig config = Inverse(EnergyModel::kStandard);
  config.linearity_degree = 3;
  const CalibrationConstants c = Calibrate(table, config).constants;
  ASSERT_TRUE(c.linearity.enabled());
  for (double e = 10; e <= 80; e += 5) {
    EXPECT_NEAR(c.linearity.Apply(e) / e, 1.0, 1e-3) << e << " GeV";
  }
}

TEST(InverseResponseTest, NeedsEnergiesWithEnoughEvents) {
  testing::SyntheticConfig sc;  // continuous beam energies: no energy has 50 events
  sc.events = 2000;
  try {
    Calibrate(testing::MakeSyntheticTable(sc), Inverse(EnergyModel::kStandard));
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("--objective=inverse_response"), std::string::npos)
        << e.what();
  }
}

TEST(InverseResponseTest, JsonRoundTripKeepsTheObjective) {
  const FeatureTable table = MakeBeamRuns(BeamConfig{});
  const CalibrationConstants c = Calibrate(table, Inverse(EnergyModel::kHtWeighted)).constants;
  const std::string text = ConstantsToJsonText(c);
  EXPECT_NE(text.find("\"objective\": \"inverse_response\""), std::string::npos);
  const CalibrationConstants r = ConstantsFromJsonText(text, "c.json");
  EXPECT_EQ(r.objective, FitObjective::kInverseResponse);
  EXPECT_EQ(r.inverse_response.regulariser_weight, c.inverse_response.regulariser_weight);
  EXPECT_EQ(r.inverse_response.iterations, c.inverse_response.iterations);
  EXPECT_EQ(r.inverse_response.converged, c.inverse_response.converged);
  EXPECT_EQ(r.inverse_response.max_peak_deviation, c.inverse_response.max_peak_deviation);
  EXPECT_EQ(r.values, c.values);
  EXPECT_EQ(ConstantsToJsonText(r), text);  // byte-identical

  // A file written before the objective existed reads as a regression.
  const CalibrationConstants reg = Calibrate(table, CalibConfig::Paper()).constants;
  std::string old = ConstantsToJsonText(reg);
  const std::string key = "\"objective\": \"regression\",";
  const size_t at = old.find(key);
  ASSERT_NE(at, std::string::npos);
  old.erase(at, old.find('"', at + key.size()) - at);
  EXPECT_EQ(old.find("objective"), std::string::npos);
  EXPECT_EQ(ConstantsFromJsonText(old, "old.json").objective, FitObjective::kRegression);
  EXPECT_EQ(ConstantsToJsonText(ConstantsFromJsonText(old, "old.json")), ConstantsToJsonText(reg));
}

void ExpectInputError(const std::string& text, const std::string& want) {
  try {
    ConstantsFromJsonText(text, "c.json");
    ADD_FAILURE() << "no error, wanted " << want;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(want), std::string::npos) << e.what();
  }
}

TEST(InverseResponseTest, BadNamesAreRejectedWithTheFlagAndTheValidValues) {
  EXPECT_EQ(ParseObjective("regression"), FitObjective::kRegression);
  EXPECT_EQ(ParseObjective("inverse_response"), FitObjective::kInverseResponse);
  for (FitObjective o : {FitObjective::kRegression, FitObjective::kInverseResponse}) {
    EXPECT_EQ(ParseObjective(ObjectiveName(o)), o);
  }
  const auto expect_names = [](const std::string& what) {
    for (const char* want : {"--objective", "regression", "inverse_response"}) {
      EXPECT_NE(what.find(want), std::string::npos) << what;
    }
  };
  try {
    ParseObjective("inverse");
    ADD_FAILURE();
  } catch (const std::invalid_argument& e) {
    expect_names(e.what());
    EXPECT_NE(std::string(e.what()).find("'inverse'"), std::string::npos) << e.what();
  }
  CalibConfig config = CalibConfig::Paper();
  config.objective = static_cast<FitObjective>(7);
  try {
    config.Validate();
    ADD_FAILURE();
  } catch (const std::invalid_argument& e) {
    expect_names(e.what());
  }
  config = CalibConfig::Paper();
  config.inverse_response.regulariser_weight = 0;
  EXPECT_THROW(config.Validate(), std::invalid_argument);
  config = CalibConfig::Paper();
  config.inverse_response.max_iterations = 0;
  EXPECT_THROW(config.Validate(), std::invalid_argument);

  // In a constants file: the field is named, and so are the valid values.
  const FeatureTable table = MakeBeamRuns(BeamConfig{});
  const std::string good =
      ConstantsToJsonText(Calibrate(table, Inverse(EnergyModel::kStandard)).constants);
  const auto edit = [&](const std::string& from, const std::string& to) {
    std::string text = good;
    const size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return at == std::string::npos ? text : text.replace(at, from.size(), to);
  };
  const std::string bogus = edit("\"objective\": \"inverse_response\"", "\"objective\": \"bogus\"");
  ExpectInputError(bogus, "c.json: /fit/objective: unknown objective 'bogus'");
  ExpectInputError(bogus, "regression or inverse_response");
  ExpectInputError(edit("\"converged\": ", "\"converged\": 3, \"x\": "),
                   "/fit/inverse_response/converged: expected true/false");
  ExpectInputError(edit("\"inverse_response\": {", "\"ir\": {"), "/fit/inverse_response: missing");
}

}  // namespace
}  // namespace sdhcal::calib
