#include "report/energy_report.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/sample_rng.h"
#include "report/energy_chain.h"
#include "report/report_tables.h"
#include "calib/synthetic_features.h"
#include "tests/report/toy_constants.h"

namespace sdhcal::report {
namespace {

using calib::CalibrationConstants;
using calib::EnergyModel;

// E_std = 0.1 · N1 and E_ht = 0.1 · N′1 + 0.11 · N_HT with N_HT = 10 % of the hits, so
// E_ht = 1.01 · E_std (up to rounding) and R/E = 0.6/√E by construction.
CalibrationConstants Constants(EnergyModel model) { return testing::ToyConstants(model); }

calib::FeatureTable Table(uint64_t seed) {
  sdhcal::testing::SampleRng rng(seed);
  calib::FeatureTable t;
  uint64_t event = 0;
  for (double e : {10.0, 20.0, 40.0, 80.0}) {
    for (int i = 0; i < 3000; ++i) {
      EventFeatures f;
      f.run = 5;
      f.event = event++;
      f.particle = "pi-";
      f.energy_gev = e;
      f.n1 = static_cast<int>(std::lround(10 * (e + 0.6 * std::sqrt(e) * rng.Normal())));
      f.nhit = f.n1;
      f.nht1 = f.nht = static_cast<int>(std::lround(0.1 * f.n1));
      f.ntracks = 2;
      f.shower_start = 3;
      t.rows.push_back(f);
    }
  }
  return t;
}

TEST(EnergyReportTest, RecoversKnownLinearityResolutionAndDifferences) {
  const calib::FeatureTable table = Table(3);
  ReportConfig config;
  config.bootstrap = 50;
  const EnergyReport r =
      ComputeEnergyReport(table, Constants(EnergyModel::kStandard),
                          Constants(EnergyModel::kHtWeighted), config);
  ASSERT_EQ(r.points.size(), 4u);
  EXPECT_EQ(r.evaluation_half, "odd");
  EXPECT_EQ(r.events_evaluated, 6000);
  // Each evaluated event's energies are computed once and carried (energies.csv's rows).
  ASSERT_EQ(r.energies.size(), 6000u);
  for (const EventEnergy& e : r.energies) {
    EXPECT_EQ(e.event % 2, 1u);
    EXPECT_GT(e.energy_gev, 0);
  }
  for (const auto& p : r.points) {
    ASSERT_TRUE(p.standard.ok && p.ht.ok);
    EXPECT_EQ(p.events, 1500);
    EXPECT_LT(std::abs(p.linearity_std), 4 * p.linearity_std_err + 1e-3) << p.energy_gev;
    const double want = 0.6 / std::sqrt(p.energy_gev);
    EXPECT_LT(std::abs(p.standard.relative - want), 4 * p.standard.relative_error)
        << p.energy_gev;
    EXPECT_NEAR(p.delta_e, 0.01, 0.0015) << p.energy_gev;
    EXPECT_LT(std::abs(p.delta_r - 0.01), 3.5 * p.delta_r_err + 0.002) << p.energy_gev;
    // Same events: the bootstrap sees the correlation. What is left is the binning and
    // fit-window jitter of two separately binned histograms; it must stay well below an
    // uncorrelated propagation of the two σ errors.
    const double uncorrelated = std::hypot(p.standard.sigma_error / p.standard.sigma,
                                           p.ht.sigma_error / p.ht.sigma);
    EXPECT_LT(p.delta_r_err, 0.6 * uncorrelated) << p.energy_gev;
    EXPECT_GT(p.delta_r_err, 0.0);
    EXPECT_GE(p.bootstrap_used, 45);
  }
  ASSERT_TRUE(r.curve_std.ok) << r.curve_std.message;
  EXPECT_LT(std::abs(r.curve_std.a - 0.6), 4 * r.curve_std.a_error + 0.02);
  EXPECT_LT(r.curve_std.b, 3 * r.curve_std.b_error + 0.01);
  EXPECT_NEAR(fit::ResolutionCurve(r.curve_std.a, r.curve_std.b, r.curve_std.c, 80),
              0.6 / std::sqrt(80.0), 0.005);
  printf("curve a=%.3f±%.3f b=%.4f±%.4f c=%.3f±%.3f\n", r.curve_std.a, r.curve_std.a_error,
         r.curve_std.b, r.curve_std.b_error, r.curve_std.c, r.curve_std.c_error);
  for (const auto& p : r.points) {
    printf("E=%g dR/R=%.4f±%.4f dE/E=%.5f±%.5f\n", p.energy_gev, p.delta_r, p.delta_r_err,
           p.delta_e, p.delta_e_err);
  }
}

TEST(EnergyReportTest, OutputDoesNotDependOnThreads) {
  const calib::FeatureTable table = Table(4);
  ReportConfig config;
  config.bootstrap = 20;
  const auto s = Constants(EnergyModel::kStandard), h = Constants(EnergyModel::kHtWeighted);
  config.threads = 1;
  const std::string one = SummaryCsv(ComputeEnergyReport(table, s, h, config));
  config.threads = 3;
  EXPECT_EQ(one, SummaryCsv(ComputeEnergyReport(table, s, h, config)));
}

TEST(EnergyReportTest, WritesEveryFile) {
  const std::string dir = (std::filesystem::temp_directory_path() /
                           ("sdhcal_report_test_" + std::to_string(::getpid())))
                              .string();
  ReportConfig config;
  config.bootstrap = 10;
  const EnergyReport r = WriteReport(Table(5), Constants(EnergyModel::kStandard),
                                     Constants(EnergyModel::kHtWeighted), config, dir);
  for (const char* name :
       {"summary.csv", "summary.json", "energies.csv", "linearity.svg", "resolution.svg",
        "evolution.svg", "ereco_10gev.svg", "ereco_80gev.svg", "index.html"}) {
    EXPECT_TRUE(std::filesystem::exists(dir + "/" + name)) << name;
  }
  std::ifstream csv(dir + "/energies.csv");
  int lines = 0;
  for (std::string line; std::getline(csv, line);) ++lines;
  EXPECT_EQ(lines, 1 + r.events_evaluated);
  std::stringstream html;
  html << std::ifstream(dir + "/index.html").rdbuf();
  const std::string page = html.str();
  size_t svgs = 0;
  for (size_t pos = page.find("<svg"); pos != std::string::npos; pos = page.find("<svg", pos + 1)) {
    ++svgs;
  }
  EXPECT_EQ(svgs, 3u + 4u);  // three summary figures + one per energy, inline
  EXPECT_EQ(page.find("http://", page.find("<body")), page.find("http://www.w3.org/2000/svg"));
  EXPECT_NE(page.find("Summary per beam energy"), std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(EnergyReportTest, AnEnergyWithTooFewEventsIsMarkedNotFitted) {
  calib::FeatureTable table = Table(7);
  for (int i = 0; i < 6; ++i) {
    EventFeatures f = table.rows[i];
    f.energy_gev = 15;
    f.event = 100000 + i;
    table.rows.push_back(f);
  }
  ReportConfig config;
  config.bootstrap = 5;
  const EnergyReport r = ComputeEnergyReport(table, Constants(EnergyModel::kStandard),
                                             Constants(EnergyModel::kHtWeighted), config);
  ASSERT_EQ(r.points.size(), 5u);
  const EnergyPoint& p = r.points[1];
  EXPECT_EQ(p.energy_gev, 15);
  EXPECT_FALSE(p.standard.ok);
  EXPECT_TRUE(std::isnan(p.linearity_std));
  EXPECT_TRUE(std::isnan(p.delta_r));
  EXPECT_TRUE(r.curve_std.ok);  // from the four good energies
  EXPECT_EQ(r.curve_std.ndf, 1);
  EXPECT_NE(FormatSummaryTable(r).find("two-step fit failed"), std::string::npos);
}

TEST(EnergyReportTest, ChainCalibratesBothModelsAndWritesEverything) {
  calib::testing::SyntheticConfig sc;
  sc.events = 8000;
  sc.discrete_energy = true;
  const calib::FeatureTable table = calib::testing::MakeSyntheticTable(sc);
  const std::string dir = (std::filesystem::temp_directory_path() /
                           ("sdhcal_chain_test_" + std::to_string(::getpid())))
                              .string();
  ReportConfig config;
  config.bootstrap = 5;
  const EnergyChainResult r = RunEnergyChain(table, calib::CalibConfig::Paper(), config, dir);
  EXPECT_EQ(r.standard.constants.model, EnergyModel::kStandard);
  EXPECT_EQ(r.ht.constants.model, EnergyModel::kHtWeighted);
  EXPECT_EQ(r.report.points.size(), 4u);  // odd events of the 8-energy cycle: 20, 40, 60, 80
  EXPECT_EQ(calib::ReadConstantsJson(dir + "/constants_ht.json").values, r.ht.constants.values);
  EXPECT_TRUE(std::filesystem::exists(dir + "/index.html"));
  std::filesystem::remove_all(dir);
}

TEST(EnergyReportTest, InconsistentConstantsAreErrors) {
  const calib::FeatureTable table = Table(6);
  const auto s = Constants(EnergyModel::kStandard), h = Constants(EnergyModel::kHtWeighted);
  EXPECT_THROW(ComputeEnergyReport(table, h, h), std::invalid_argument);
  EXPECT_THROW(ComputeEnergyReport(table, s, s), std::invalid_argument);
  auto odd = h;
  odd.train = calib::TrainingSplit::kOdd;
  EXPECT_THROW(ComputeEnergyReport(table, s, odd), std::invalid_argument);
  auto other = h;
  other.selection.min_tracks = 3;
  EXPECT_THROW(ComputeEnergyReport(table, s, other), std::invalid_argument);
}

}  // namespace
}  // namespace sdhcal::report
