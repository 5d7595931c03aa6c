#include "calib/linearity_correction.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "calib/constants.h"
#include "core/sample_rng.h"
#include "fit/two_step_gaussian.h"
#include "io/input_error.h"

namespace sdhcal::calib {
namespace {

// A known non-linear response: the peak sits at E · r(E), a smooth bend of ±3 % like the
// one the regression leaves at the ends of 10–80 GeV.
double Response(double e) {
  const double u = std::log(e / 30.0);
  return 1.0 + 0.02 * u - 0.03 * u * u;
}

// Rows per beam energy whose "model energy" (extra[0]) is Gaussian around E · r(E).
std::vector<EventFeatures> MakeRows(const std::vector<double>& energies, int per_energy,
                                    double relative_sigma, uint64_t seed) {
  sdhcal::testing::SampleRng rng(seed);
  std::vector<EventFeatures> rows;
  for (double e : energies) {
    for (int i = 0; i < per_energy; ++i) {
      EventFeatures f;
      f.energy_gev = e;
      f.extra = {e * Response(e) * (1.0 + relative_sigma * rng.Normal())};
      rows.push_back(f);
    }
  }
  return rows;
}

std::vector<const EventFeatures*> Pointers(const std::vector<EventFeatures>& rows) {
  std::vector<const EventFeatures*> p;
  for (const auto& f : rows) p.push_back(&f);
  return p;
}

double ModelEnergy(const EventFeatures& f) { return f.extra[0]; }

const std::vector<double> kEnergies = {10, 20, 30, 40, 50, 60, 70, 80};

TEST(LinearityCorrectionTest, CorrectedPeaksLandOnTheBeamEnergies) {
  // Train on one sample, check the peaks of an independent one, as the report does.
  const auto train = MakeRows(kEnergies, 3000, 0.10, 1);
  const auto test = MakeRows(kEnergies, 3000, 0.10, 2);
  const LinearityCorrection c = FitLinearityCorrection(Pointers(train), ModelEnergy, 3);
  ASSERT_TRUE(c.enabled());
  ASSERT_EQ(c.points.size(), kEnergies.size());
  for (size_t i = 0; i < kEnergies.size(); ++i) {
    const double e = kEnergies[i];
    // Before: the peaks show the bend (−5.8 % at 10 GeV, −0.9 % at 80 GeV by construction).
    EXPECT_NEAR(c.points[i].peak_gev / e, Response(e), 4 * c.points[i].peak_error_gev / e);
    std::vector<double> corrected;
    for (const auto& f : test) {
      if (f.energy_gev == e) corrected.push_back(c.Apply(ModelEnergy(f)));
    }
    const fit::TwoStepResult peak = fit::FitTwoStepGaussian(corrected);
    ASSERT_TRUE(peak.ok);
    EXPECT_NEAR(peak.mean / e, 1.0, 0.005) << e << " GeV";
  }
}

TEST(LinearityCorrectionTest, InterpolatesExactlyWithDegreePlusOnePeaks) {
  const auto rows = MakeRows({10, 40, 80}, 2000, 0.08, 3);
  const LinearityCorrection c = FitLinearityCorrection(Pointers(rows), ModelEnergy, 2);
  ASSERT_EQ(c.points.size(), 3u);
  for (const LinearityPoint& p : c.points) {
    EXPECT_NEAR(c.Apply(p.peak_gev), p.energy_gev, 1e-9 * p.energy_gev);
  }
}

TEST(LinearityCorrectionTest, ContinuesAlongTheTangentThenStaysConstant) {
  const auto rows = MakeRows(kEnergies, 1000, 0.10, 4);
  const LinearityCorrection c = FitLinearityCorrection(Pointers(rows), ModelEnergy, 3);
  const auto k = [&](double x) { return c.Apply(c.e_ref_gev * std::exp(x)) / (c.e_ref_gev * std::exp(x)); };
  const double reach = LinearityCorrection::kTangentReach;
  for (const double end : {c.x_min, c.x_max}) {
    const double out = end == c.x_max ? 1.0 : -1.0;  // direction away from the range
    // Continuous and with a continuous slope at the end (no kink in the end peaks).
    const double h = 1e-5;
    EXPECT_NEAR(k(end + out * h), k(end), 1e-5);  // |dk/dx| < 1
    // dk/dx just inside and just outside the range.
    const double slope_in = (k(end) - k(end - out * h)) / (out * h);
    const double slope_out = (k(end + out * h) - k(end)) / (out * h);
    EXPECT_NEAR(slope_out, slope_in, 1e-3);
    // Linear up to the reach, constant beyond it (no polynomial extrapolation).
    EXPECT_NEAR(k(end + out * reach) - k(end), out * reach * slope_in, 1e-3);
    EXPECT_NEAR(k(end + out * (reach + 3)), k(end + out * reach), 1e-12);
  }
  EXPECT_EQ(c.Apply(0.0), 0.0);
  EXPECT_EQ(c.Apply(-3.0), -3.0);
  EXPECT_EQ(LinearityCorrection{}.Apply(12.5), 12.5);  // none: identity
}

TEST(LinearityCorrectionTest, TooFewEnergiesIsAnError) {
  const auto rows = MakeRows({10, 20, 30}, 500, 0.1, 5);
  EXPECT_THROW(FitLinearityCorrection(Pointers(rows), ModelEnergy, 3), std::invalid_argument);
  EXPECT_THROW(FitLinearityCorrection(Pointers(rows), ModelEnergy, 0), std::invalid_argument);
  // Energies with fewer than 50 events give no peak and do not count.
  const auto sparse = MakeRows({10, 20, 30, 40}, 40, 0.1, 6);
  EXPECT_THROW(FitLinearityCorrection(Pointers(sparse), ModelEnergy, 1), std::invalid_argument);
}

CalibrationConstants ConstantsWithCorrection() {
  CalibrationConstants c;
  c.model = EnergyModel::kStandard;
  c.names = ParameterNames(c.model);
  c.values.assign(c.names.size(), 0.0);
  c.values[0] = 0.05;  // alpha0: E = 0.05 GeV per N1 hit
  c.errors.assign(c.names.size(), 0.001);
  c.covariance.assign(c.names.size() * c.names.size(), 0.0);
  const auto rows = MakeRows(kEnergies, 1000, 0.10, 7);
  c.linearity = FitLinearityCorrection(Pointers(rows), ModelEnergy, 3);
  return c;
}

TEST(LinearityCorrectionTest, ConstantsEvaluateAppliesItAndJsonRoundTrips) {
  const CalibrationConstants c = ConstantsWithCorrection();
  EventFeatures f;
  f.nhit = f.n1 = 400;  // model: 20 GeV
  EXPECT_DOUBLE_EQ(c.EvaluateModel(f), 20.0);
  EXPECT_DOUBLE_EQ(c.Evaluate(f), c.linearity.Apply(20.0));
  EXPECT_GT(std::abs(c.Evaluate(f) - 20.0), 0.05);  // the bend at 20 GeV is ≈ −1.3 %

  const std::string text = ConstantsToJsonText(c);
  const CalibrationConstants r = ConstantsFromJsonText(text, "c.json");
  EXPECT_EQ(r.linearity.coefficients, c.linearity.coefficients);  // bit-exact
  EXPECT_EQ(r.linearity.e_ref_gev, c.linearity.e_ref_gev);
  EXPECT_EQ(r.linearity.points.size(), c.linearity.points.size());
  EXPECT_EQ(r.Evaluate(f), c.Evaluate(f));
  EXPECT_EQ(ConstantsToJsonText(r), text);
}

TEST(LinearityCorrectionTest, MalformedCorrectionNamesTheField) {
  const std::string text = ConstantsToJsonText(ConstantsWithCorrection());
  auto expect_error = [&](const std::string& from, const std::string& to,
                          const std::string& pointer) {
    std::string bad = text;
    const size_t at = bad.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    bad.replace(at, from.size(), to);
    try {
      ConstantsFromJsonText(bad, "c.json");
      ADD_FAILURE() << "no error for " << pointer;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("c.json: " + pointer), std::string::npos) << e.what();
    }
  };
  expect_error("\"degree\": 3", "\"degree\": 2", "/linearity_correction/coefficients");
  expect_error("\"degree\": 3", "\"degree\": 0", "/linearity_correction/degree");
  expect_error("\"e_ref_gev\"", "\"e_ref\"", "/linearity_correction/e_ref_gev");
  expect_error("\"x_range\": [", "\"x_range\": [\"a\",", "/linearity_correction/x_range");
  // Files written before the correction existed have no key: no correction.
  std::string old = text.substr(0, text.find(",\n  \"linearity_correction\"")) + "\n}\n";
  EXPECT_FALSE(ConstantsFromJsonText(old, "c.json").linearity.enabled());
}

}  // namespace
}  // namespace sdhcal::calib
