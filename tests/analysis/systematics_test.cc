// The report's systematics: the documented variations are built, combined by the documented
// rule, and carried into the report's errors and its curve fits.
#include "analysis/systematics.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "tests/report/toy_constants.h"
#include "core/sample_rng.h"

namespace sdhcal::report {
namespace {

calib::CalibrationConstants Constants(calib::EnergyModel model, double c_weight) {
  return testing::ToyConstants(model, c_weight);
}

// E_std = 0.1 · N1 with R/E = 0.6/√E; N_HT = 10 % of the hits; 10 % of the events have no
// track and a track fraction of 0.55, so that the selection variations change the sample.
calib::FeatureTable Table(uint64_t seed) {
  sdhcal::testing::SampleRng rng(seed);
  calib::FeatureTable t;
  uint64_t event = 0;
  for (double e : {10.0, 20.0, 40.0, 80.0}) {
    for (int i = 0; i < 3000; ++i) {
      EventFeatures f;
      f.run = 5;
      f.event = event++;
      f.energy_gev = e;
      f.n1 = static_cast<int>(std::lround(10 * (e + 0.6 * std::sqrt(e) * rng.Normal())));
      f.nhit = f.n1;
      const bool odd_one = i % 10 == 0;
      f.nht1 = f.nht = static_cast<int>(std::lround((odd_one ? 0.55 : 0.1) * f.n1));
      f.ntracks = odd_one ? 0 : 1 + i % 3;
      f.shower_start = 3;
      t.rows.push_back(f);
    }
  }
  return t;
}

TEST(SystematicsTest, BuildsTheDocumentedVariations) {
  const SystematicsConfig c;
  const fit::TwoStepConfig recipe;
  calib::EventSelection sel;  // min_tracks 1, track fraction 0.6, no containment cut
  std::vector<Variation> v = BuildVariations(c, recipe, sel, /*fiducial_applied=*/false);
  std::set<std::string> sources;
  for (const Variation& x : v) sources.insert(x.source);
  EXPECT_EQ(sources, (std::set<std::string>{"binning", "fit_window", "first_fit_range",
                                            "selection_min_tracks", "selection_track_fraction"}));
  ASSERT_EQ(v.size(), 3u + 2u + 2u + 2u + 2u);
  EXPECT_EQ(v[0].name, "width x0.5");
  EXPECT_DOUBLE_EQ(v[0].two_step.binning.width_factor, 0.5);
  EXPECT_EQ(v[2].two_step.binning.fixed_bins, 40);
  EXPECT_DOUBLE_EQ(v[3].two_step.window_sigmas, 1.25);
  EXPECT_DOUBLE_EQ(v[4].two_step.window_sigmas, 1.75);
  EXPECT_DOUBLE_EQ(v[6].two_step.first_fit_tail, 0.05);
  EXPECT_EQ(v[7].selection.min_tracks, 0);
  EXPECT_EQ(v[8].selection.min_tracks, 2);
  EXPECT_TRUE(v[8].reselect);
  EXPECT_FALSE(v[3].reselect);
  // A containment cut and an applied fiducial cut are varied too, both ways.
  sel.max_shower_start = 20;
  v = BuildVariations(c, recipe, sel, /*fiducial_applied=*/true);
  int fiducial = 0, start = 0;
  for (const Variation& x : v) {
    if (x.source == "selection_fiducial") {
      ++fiducial;
      EXPECT_DOUBLE_EQ(x.selection.fiducial_max_cm - x.selection.fiducial_min_cm,
                       fiducial == 1 ? 70 : 90);
    }
    if (x.source == "selection_shower_start") ++start;
  }
  EXPECT_EQ(fiducial, 2);
  EXPECT_EQ(start, 2);
}

TEST(SystematicsTest, CombinesTheLargestShiftPerSourceInQuadrature) {
  auto row = [](const std::string& source, double shift, bool ok = true) {
    VariationRow r;
    r.source = source;
    r.ok = ok;
    r.shift.fill(0.0);
    r.shift[2] = shift;
    return r;
  };
  const VariationRow rows[] = {row("binning", 0.3), row("binning", -0.4), row("fit_window", 0.3),
                               row("fit_window", 9.0, /*ok=*/false)};
  const PointQuantityArray s = CombineShifts({&rows[0], &rows[1], &rows[2], &rows[3]});
  EXPECT_DOUBLE_EQ(s[2], 0.5);  // √(0.4² + 0.3²); the failed variation is not used
  EXPECT_DOUBLE_EQ(s[0], 0.0);
}

TEST(SystematicsTest, ReportCarriesSystematicsIntoErrorsAndCurves) {
  const calib::FeatureTable table = Table(21);
  ReportConfig config;
  config.bootstrap = 20;
  const EnergyReport r = ComputeEnergyReport(table, Constants(calib::EnergyModel::kStandard, 0),
                                             Constants(calib::EnergyModel::kHtWeighted, 0.11),
                                             config);
  ASSERT_EQ(r.points.size(), 4u);
  ASSERT_EQ(r.systematics.size(), 11u * 4u);
  EXPECT_EQ(r.systematic_sources.size(), 5u);
  for (size_t i = 0; i < r.points.size(); ++i) {
    const EnergyPoint& p = r.points[i];
    std::vector<const VariationRow*> rows;
    for (const VariationRow& row : r.systematics) {
      if (row.energy_gev == p.energy_gev) rows.push_back(&row);
    }
    const PointQuantityArray expected = CombineShifts(rows);
    const PointQuantityArray total = p.TotalErrors(), stat = p.StatErrors();
    for (int q = 0; q < kPointQuantities; ++q) {
      EXPECT_DOUBLE_EQ(p.syst[q], expected[q]) << kPointQuantityNames[q];
      EXPECT_GE(total[q], stat[q]);
    }
    // Removing the trackless tenth (min_tracks 2 drops a third more) changes the sample: the
    // selection sources are non-zero; the recipe stays close to the truth R/E = 0.6/√E.
    EXPECT_GT(p.syst[2], 0);
    EXPECT_NEAR(p.standard.relative, 0.6 / std::sqrt(p.energy_gev),
                0.1 * 0.6 / std::sqrt(p.energy_gev));
  }
  // The curve fit with stat ⊕ syst has larger parameter errors than the stat-only one.
  ASSERT_TRUE(r.curve_std.ok);
  ASSERT_TRUE(r.curve_std_stat.ok);
  EXPECT_GT(r.curve_std.a_error, r.curve_std_stat.a_error);
  EXPECT_NEAR(r.curve_std.a, 0.6, 0.1);
  // The HT weighting here only rescales: no gain in R/E, and none is claimed.
  EXPECT_LT(std::abs(r.ht_gain.mean_significance), 3.0);
}

TEST(SystematicsTest, DisabledLeavesStatisticalErrorsOnly) {
  const calib::FeatureTable table = Table(22);
  ReportConfig config;
  config.bootstrap = 0;
  config.systematics.enabled = false;
  const EnergyReport r = ComputeEnergyReport(table, Constants(calib::EnergyModel::kStandard, 0),
                                             Constants(calib::EnergyModel::kHtWeighted, 0.11),
                                             config);
  EXPECT_TRUE(r.systematics.empty());
  for (const EnergyPoint& p : r.points) {
    EXPECT_TRUE(std::isnan(p.syst[2]));
    EXPECT_DOUBLE_EQ(p.TotalErrors()[2], p.standard.relative_error);
  }
  EXPECT_DOUBLE_EQ(r.curve_std.a, r.curve_std_stat.a);
}

TEST(SystematicsTest, ValidateNamesTheField) {
  SystematicsConfig c;
  c.first_fit_tails = {0.3};
  try {
    c.Validate();
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("first_fit_tails"), std::string::npos);
  }
}

}  // namespace
}  // namespace sdhcal::report
