// calib/time_correction.h: the closure on simulated spills (sim/spill.h) — the fitted curves
// take the hits lost during a spill back to the level of the spill's start, the corrected Nhit
// is flat in time and equals that of the same run without the loss — and the JSON round trip.
#include "calib/time_correction.h"

#include <gtest/gtest.h>

#include <cmath>

#include "io/input_error.h"
#include "io/output_transaction.h"
#include "reco/spill_clock.h"
#include "sim/simulator.h"
#include "tests/test_files.h"

namespace sdhcal::calib {
namespace {

// The features a run needs here (counts by threshold and the time in spill), straight from
// the simulated hits: the correction works on counts, whatever reconstructed them.
FeatureTable SimulatedRun(double loss, int events, uint64_t seed) {
  SimConfig c;
  c.beam.particle = "pi-";
  c.beam.energy_gev = 20;
  c.seed = seed;
  c.run = 7;
  c.spill.length_s = 9;
  c.spill.particles = 1000;
  c.spill.efficiency_loss = loss;
  const Simulator sim(c, Geometry{});
  FeatureTable table;
  table.extra_columns = {kSpillColumn, kTimeInSpillColumn};
  table.files = {"simulated"};
  SpillClock clock;
  SimEvent ev;
  for (int e = 0; e < events; ++e) {
    sim.Generate(static_cast<uint64_t>(e), &ev);
    EventFeatures f;
    f.run = 7;
    f.event = static_cast<uint64_t>(e);
    f.energy_gev = 20;
    f.particle = "pi-";
    for (const Hit& h : ev.event.hits) {
      (h.threshold == 1 ? f.n1 : h.threshold == 2 ? f.n2 : f.n3) += 1;
    }
    f.nhit = f.n1 + f.n2 + f.n3;
    const SpillPosition p = clock.Next(*ev.event.time_ns);
    f.extra = {static_cast<double>(p.spill), p.time_in_spill_s};
    table.rows.push_back(f);
  }
  return table;
}

double MeanNhit(const FeatureTable& t) {
  double s = 0;
  for (const EventFeatures& f : t.rows) s += f.nhit;
  return s / t.rows.size();
}

double RmsNhit(const FeatureTable& t) {
  const double mean = MeanNhit(t);
  double s = 0;
  for (const EventFeatures& f : t.rows) s += (f.nhit - mean) * (f.nhit - mean);
  return std::sqrt(s / t.rows.size());
}

TEST(TimeCorrectionTest, ClosureOnSimulatedSpills) {
  // 3 spills of 1000 20 GeV π−, the efficiency 10 % lower at the end of each: about 3000
  // events, so that the slopes are measured to a few percent, not to seed luck.
  const int n = 3000;
  FeatureTable lossy = SimulatedRun(0.10, n, 11);
  const FeatureTable flat = SimulatedRun(0.0, n, 11);  // the same showers without the loss
  EXPECT_EQ(lossy.rows.back().extra[0], 2.0);          // three spills (0, 1, 2)
  const TimeCorrection tc = FitTimeCorrection(lossy, TimeCorrectionConfig{});
  ASSERT_EQ(tc.runs.size(), 1u);
  const RunTimeCurves& r = tc.runs[0];
  EXPECT_EQ(r.events, n);
  // Before: a clear fall (about 10 % of ~480 hits over 9 s).
  EXPECT_LT(r.slope_before, -5 * r.slope_before_error);
  EXPECT_LT(r.slope_before, -2.0);
  // After: no slope beyond 3 σ, and a constant describes the profile.
  EXPECT_LT(std::abs(r.slope_after), 3 * r.slope_after_error);
  ASSERT_GT(r.flat_ndf, 20);
  EXPECT_LT(r.flat_chi2 / r.flat_ndf, 1.6);
  // The corrected counts are those of the run without the loss: the mean Nhit agrees within
  // the statistical error of a mean (the showers are the same; the digitisation differs).
  const double before = MeanNhit(lossy);
  ApplyTimeCorrection(tc, lossy);
  const double after = MeanNhit(lossy), reference = MeanNhit(flat);
  double var = 0;
  for (const EventFeatures& f : flat.rows) var += (f.nhit - reference) * (f.nhit - reference);
  const double error = std::sqrt(var / (n - 1) / n);
  EXPECT_LT(before, reference - 5 * error);
  EXPECT_NEAR(after, reference, 3 * error) << "before " << before << ", error " << error;
  for (const EventFeatures& f : lossy.rows) EXPECT_EQ(f.nhit, f.n1 + f.n2 + f.n3);
}

TEST(TimeCorrectionTest, RatioKeepsTheSpreadDifferenceNarrowsIt) {
  // docs/CALIBRATION.md, "Forms": the loss takes a fraction of each shower's hits, so the
  // difference form (the same hits added to every event at a time) narrows the Nhit
  // distribution by about the mean loss (5 % here), the ratio form restores it. The same
  // showers with and without the loss.
  const FeatureTable lossy = SimulatedRun(0.10, 3000, 11);
  const double flat = RmsNhit(SimulatedRun(0.0, 3000, 11));
  double rms[2] = {};
  for (int form = 0; form < 2; ++form) {
    TimeCorrectionConfig config;
    config.form = form == 0 ? TimeCorrectionForm::kDifference : TimeCorrectionForm::kRatio;
    FeatureTable t = lossy;
    ApplyTimeCorrection(FitTimeCorrection(t, config), t);
    rms[form] = RmsNhit(t) / flat;
  }
  // Measured (seed 11): 0.966 and 1.013. The samples share their showers, not their
  // digitisation: about 1 % of noise between them.
  EXPECT_NEAR(rms[1], 1.0, 0.025) << "ratio";
  EXPECT_LT(rms[0], rms[1] - 0.025) << "difference";
  EXPECT_GT(rms[0], 0.93) << "difference";
}

TEST(TimeCorrectionTest, JsonRoundTripAndRefusals) {
  FeatureTable t = SimulatedRun(0.10, 600, 3);
  TimeCorrectionConfig config;
  config.degree = 1;
  config.bins = 12;
  const TimeCorrection tc = FitTimeCorrection(t, config);
  const auto dir = sdhcal::testing::ScratchDir();
  const std::string path = (dir / "curves.json").string();
  WriteTimeCorrectionJson(path, tc);
  const TimeCorrection back = ReadTimeCorrectionJson(path);
  ForgetInput(path);
  EXPECT_EQ(back.config.degree, 1);
  EXPECT_EQ(back.config.bins, 12);
  ASSERT_EQ(back.runs.size(), 1u);
  EXPECT_EQ(back.runs[0].run, 7);
  EXPECT_EQ(back.runs[0].energy_gev, 20);
  EXPECT_EQ(back.runs[0].curves[1].coefficients, tc.runs[0].curves[1].coefficients);
  EXPECT_EQ(back.runs[0].Corrected(1, 300, 4.5), tc.runs[0].Corrected(1, 300, 4.5));
  // A row of a run without curves, and a table without the time column, are refused.
  FeatureTable other = t;
  other.rows[0].run = 8;
  EXPECT_THROW(ApplyTimeCorrection(back, other), InputError);
  FeatureTable old = t;
  old.extra_columns.clear();
  for (EventFeatures& f : old.rows) f.extra.clear();
  EXPECT_THROW(FitTimeCorrection(old, config), InputError);
  config.degree = 9;
  EXPECT_THROW(FitTimeCorrection(t, config), std::invalid_argument);
}

}  // namespace
}  // namespace sdhcal::calib
