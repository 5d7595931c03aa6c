// Sample comparison (paper §4, figs. 11–14): ratio and error propagation (closed form and a
// toy Monte Carlo), normalised distributions, reading features + tracks in step, and the
// report files (well-formed SVG holding the expected series).
#include "analysis/compare.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "core/event.h"
#include "io/features_csv.h"
#include "io/input_error.h"
#include "io/tracks_csv.h"
#include "report/compare_report.h"
#include "tests/report/svg_xml.h"
#include "tests/test_files.h"

namespace sdhcal::report {
namespace {

using sdhcal::testing::CountXml;
using sdhcal::testing::ParseXml;
using sdhcal::testing::XmlElement;
using sdhcal::testing::XmlTexts;

std::string ReadFile(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(CompareStatsTest, RatioPropagatesIndependentErrors) {
  // (2 ± 0.2) / (4 ± 0.3) = 0.5 ± √(0.2² + 0.5²·0.3²)/4 = 0.5 ± 0.0625.
  Measured r = Ratio({2, 0.2}, {4, 0.3});
  EXPECT_DOUBLE_EQ(r.value, 0.5);
  EXPECT_NEAR(r.error, 0.0625, 1e-15);
  // Relative errors add in quadrature: 10 % ⊕ 7.5 % = 12.5 %.
  EXPECT_NEAR(r.error / r.value, std::hypot(0.1, 0.075), 1e-15);
  // a = 0: the error is σ_a/|b|.
  r = Ratio({0, 0.1}, {-2, 0.5});
  EXPECT_EQ(r.value, 0);
  EXPECT_NEAR(r.error, 0.05, 1e-15);
  // Division by zero or a missing input: undefined.
  EXPECT_TRUE(std::isnan(Ratio({1, 0.1}, {0, 0.1}).value));
  EXPECT_TRUE(std::isnan(Ratio({1, kNaN}, {2, 0.1}).error));
  // (3 ± 0.3 − 2 ± 0.2)/2 = 0.5 ± 1.5 · √(0.1² + 0.1²).
  const Measured d = RelativeDifference({3, 0.3}, {2, 0.2});
  EXPECT_NEAR(d.value, 0.5, 1e-15);
  EXPECT_NEAR(d.error, 1.5 * std::sqrt(0.02), 1e-15);
}

// Standard normal deviates by Box–Muller from a seeded 64-bit generator (portable output).
class Normal {
 public:
  explicit Normal(uint64_t seed) : rng_(seed) {}
  double operator()() {
    const double u1 = (static_cast<double>(rng_() >> 11) + 0.5) * 0x1.0p-53;
    const double u2 = static_cast<double>(rng_() >> 11) * 0x1.0p-53;
    return std::sqrt(-2 * std::log(u1)) * std::cos(2 * std::numbers::pi * u2);
  }

 private:
  std::mt19937_64 rng_;
};

TEST(CompareStatsTest, RatioErrorMatchesToyMonteCarlo) {
  // a = 10 ± 0.3, b = 5 ± 0.2: propagated σ(a/b) = √(0.09 + 4 · 0.04)/5 = 0.1.
  Normal normal(20240601);
  RunningMean toy;
  for (int k = 0; k < 200000; ++k) toy.Add((10 + 0.3 * normal()) / (5 + 0.2 * normal()));
  const Measured r = Ratio({10, 0.3}, {5, 0.2});
  EXPECT_NEAR(toy.StdDev(), r.error, 0.02 * r.error);
  // The mean carries the second-order bias of a ratio, E[a/b] ≈ (a/b)(1 + σ_b²/b²).
  EXPECT_NEAR(toy.Mean(), r.value * (1 + 0.04 / 25), 0.001);
}

TEST(CompareStatsTest, RunningMeanAndStandardError) {
  RunningMean m;
  EXPECT_TRUE(std::isnan(m.Mean()));
  for (double v : {1.0, 2.0, 3.0, 4.0}) m.Add(v);
  EXPECT_DOUBLE_EQ(m.Mean(), 2.5);
  EXPECT_NEAR(m.StdDev(), std::sqrt(5.0 / 3), 1e-15);
  EXPECT_NEAR(m.MeanError(), std::sqrt(5.0 / 3) / 2, 1e-15);
  RunningMean one;
  one.Add(7);
  EXPECT_TRUE(std::isnan(one.MeanError()));
}

TEST(CompareTest, BinnedCountsKeepEveryEntry) {
  BinnedCounts h(0, 90, 18);  // 5° bins
  for (double v : {-1.0, 0.0, 4.99, 5.0, 89.9, 90.0, 1000.0}) h.Fill(v);
  EXPECT_EQ(h.entries, 7);
  EXPECT_EQ(h.counts[0], 3);   // underflow, 0, 4.99
  EXPECT_EQ(h.counts[1], 1);   // 5
  EXPECT_EQ(h.counts[17], 3);  // 89.9, and the overflow 90, 1000
  EXPECT_DOUBLE_EQ(h.BinLo(1), 5);
  EXPECT_DOUBLE_EQ(h.BinHi(17), 90);
}

TEST(CompareTest, NormalisedDistributionAndRatioPerBin) {
  BinnedCounts a(0, 3, 3), ref(0, 3, 3);
  a.counts = {2, 6, 2};
  a.entries = 10;
  ref.counts = {5, 5, 0};
  ref.entries = 10;
  const DistributionSeries s = NormalisedWithRatio(a, &ref);
  ASSERT_EQ(s.fraction.size(), 3u);
  EXPECT_DOUBLE_EQ(s.fraction[0].value, 0.2);
  EXPECT_NEAR(s.fraction[0].error, std::sqrt(0.2 * 0.8 / 10), 1e-15);
  EXPECT_DOUBLE_EQ(s.fraction[1].value, 0.6);
  // Bin 0: 0.2/0.5 with both binomial errors propagated.
  const double ea = std::sqrt(0.016), eb = std::sqrt(0.025);
  EXPECT_DOUBLE_EQ(s.ratio[0].value, 0.4);
  EXPECT_NEAR(s.ratio[0].error, std::sqrt(ea * ea + 0.16 * eb * eb) / 0.5, 1e-14);
  EXPECT_DOUBLE_EQ(s.ratio[1].value, 1.2);
  EXPECT_TRUE(std::isnan(s.ratio[2].value));  // empty reference bin
  // The fractions sum to one.
  EXPECT_NEAR(s.fraction[0].value + s.fraction[1].value + s.fraction[2].value, 1, 1e-15);
  EXPECT_TRUE(std::isnan(NormalisedWithRatio(a, nullptr).ratio[0].value));
  BinnedCounts other(0, 4, 3);
  EXPECT_THROW(NormalisedWithRatio(a, &other), std::invalid_argument);
}

TEST(CompareTest, ParsesSampleList) {
  const auto in = ParseCompareInputs(" g4=f1.csv:t1.csv, g4=f2.csv:t2.csv ,data=fd.csv:td.csv");
  ASSERT_EQ(in.size(), 3u);
  EXPECT_EQ(in[0].label, "g4");
  EXPECT_EQ(in[1].features, "f2.csv");
  EXPECT_EQ(in[2].tracks, "td.csv");
  EXPECT_THROW(ParseCompareInputs("f.csv:t.csv"), std::invalid_argument);
  EXPECT_THROW(ParseCompareInputs("a=f.csv"), std::invalid_argument);
  EXPECT_THROW(ParseCompareInputs("a=f.csv:t.csv:u.csv"), std::invalid_argument);
  EXPECT_THROW(ParseCompareInputs("=f.csv:t.csv"), std::invalid_argument);
  EXPECT_THROW(ParseCompareInputs(" , "), std::invalid_argument);
}

// Writes a features file and its tracks file: event e has ntracks[e] tracks, track t of
// event e has length (1 + t) λ_I and angle 10·(t + 1)°.
void WriteSample(const std::string& features, const std::string& tracks, double energy,
                 const std::vector<int>& ntracks, int64_t run, bool drop_last_track = false) {
  FeaturesWriter fw(features);
  TracksWriter tw(tracks);
  int written = 0, total = 0;
  for (int n : ntracks) total += n;
  for (size_t e = 0; e < ntracks.size(); ++e) {
    EventFeatures f;
    f.run = run;
    f.event = e;
    f.particle = "pi-";
    f.energy_gev = energy;
    f.ntracks = ntracks[e];
    f.nhit = f.n1 = 100;  // the features reader refuses more tracks than hits
    fw.Write(f);
    for (int t = 0; t < ntracks[e]; ++t) {
      if (drop_last_track && ++written == total) continue;
      TrackRecord r;
      r.run = run;
      r.event = e;
      r.track = t;
      r.length_lambda = 1 + t;
      r.angle_deg = 10.0 * (t + 1);
      tw.Write(r);
    }
  }
  fw.Close();
  tw.Close();
}

class CompareFilesTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("sdhcal_compare_test_" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string At(const std::string& name) const { return (dir_ / name).string(); }
  std::filesystem::path dir_;
};

TEST_F(CompareFilesTest, ReadsFeaturesAndTracksInStep) {
  // Sample A at 10 GeV (two files under one label) and 20 GeV; sample B at 10 GeV only.
  WriteSample(At("fa10.csv"), At("ta10.csv"), 10, {0, 1, 2}, 1);
  WriteSample(At("fa10b.csv"), At("ta10b.csv"), 10, {3}, 2);
  WriteSample(At("fa20.csv"), At("ta20.csv"), 20, {2, 2}, 3);
  WriteSample(At("fb10.csv"), At("tb10.csv"), 10, {1, 1, 1, 1}, 4);
  const std::vector<CompareInput> inputs = {
      {"A", At("fa10.csv"), At("ta10.csv")},
      {"B", At("fb10.csv"), At("tb10.csv")},
      {"A", At("fa10b.csv"), At("ta10b.csv")},
      {"A", At("fa20.csv"), At("ta20.csv")}};
  const CompareResult r = ReadCompareSamples(inputs);
  ASSERT_EQ(r.labels, (std::vector<std::string>{"A", "B"}));
  EXPECT_EQ(r.energies, (std::vector<double>{10, 20}));
  const SampleEnergy* a10 = r.Find(0, 10);
  ASSERT_TRUE(a10);
  EXPECT_EQ(a10->events, 4);
  EXPECT_EQ(a10->tracks, 6);
  // Tracks per event 0, 1, 2, 3: mean 1.5, σ = √(5/3), error σ/2.
  EXPECT_DOUBLE_EQ(a10->at(Observable::kTracks).mean.Mean(), 1.5);
  EXPECT_NEAR(a10->at(Observable::kTracks).mean.MeanError(), std::sqrt(5.0 / 3) / 2, 1e-15);
  EXPECT_EQ(a10->at(Observable::kTracks).hist.counts[3], 1);
  // Lengths 1, 1, 2, 1, 2, 3 λ_I: mean 10/6; angles 10, 10, 20, 10, 20, 30°.
  EXPECT_NEAR(a10->at(Observable::kLength).mean.Mean(), 10.0 / 6, 1e-12);
  EXPECT_NEAR(a10->at(Observable::kAngle).mean.Mean(), 100.0 / 6, 1e-12);
  EXPECT_EQ(a10->at(Observable::kAngle).hist.counts[2], 3);  // [10°, 15°)
  EXPECT_EQ(r.Find(1, 20), nullptr);
  EXPECT_EQ(r.Find(1, 10)->events, 4);

  CompareConfig only_e;
  only_e.particle = "e-";
  EXPECT_TRUE(ReadCompareSamples(inputs, only_e).energies.empty());
}

TEST_F(CompareFilesTest, MismatchedTracksFileIsAnError) {
  WriteSample(At("f.csv"), At("t.csv"), 10, {1, 2}, 1, /*drop_last_track=*/true);
  EXPECT_THROW(ReadCompareSamples({{"A", At("f.csv"), At("t.csv")}}), InputError);
  // Tracks of another run: left over.
  WriteSample(At("f2.csv"), At("t2.csv"), 10, {0, 0}, 1);
  WriteSample(At("f3.csv"), At("t3.csv"), 10, {1}, 7);
  EXPECT_THROW(ReadCompareSamples({{"A", At("f2.csv"), At("t3.csv")}}), InputError);
  EXPECT_THROW(ReadCompareSamples({{"A", At("missing.csv"), At("t3.csv")}}), InputError);
}

TEST_F(CompareFilesTest, ReportHoldsEverySeries) {
  WriteSample(At("fa.csv"), At("ta.csv"), 10, {0, 1, 2, 2, 3, 1, 1}, 1);
  WriteSample(At("fb.csv"), At("tb.csv"), 10, {1, 1, 2, 3, 3, 4}, 2);
  WriteSample(At("fa30.csv"), At("ta30.csv"), 30, {2, 3, 4}, 3);
  WriteSample(At("fb30.csv"), At("tb30.csv"), 30, {3, 3, 5}, 4);
  const std::string out = At("report");
  const CompareResult r = RunCompare({{"model A", At("fa.csv"), At("ta.csv")},
                                      {"model B", At("fb.csv"), At("tb.csv")},
                                      {"model A", At("fa30.csv"), At("ta30.csv")},
                                      {"model B", At("fb30.csv"), At("tb30.csv")}},
                                     {}, out);
  for (const std::string obs : {"ntracks", "length", "angle"}) {
    for (const std::string& stem : {"means_" + obs, obs + "_10gev", obs + "_30gev"}) {
      XmlElement root;
      std::string error;
      ASSERT_TRUE(std::filesystem::exists(out + "/" + stem + ".csv")) << stem;
      ASSERT_TRUE(ParseXml(ReadFile(out + "/" + stem + ".svg"), &root, &error))
          << stem << ": " << error;
      EXPECT_EQ(CountXml(root, [](const XmlElement& e) { return e.name == "clipPath"; }), 2)
          << stem << ": a main panel and a ratio/difference panel";
    }
  }
  {
    XmlElement page;
    std::string error;
    ASSERT_TRUE(ParseXml(ReadFile(out + "/index.html"), &page, &error)) << error;
    // 3 means figures + 3 observables × 2 energies.
    EXPECT_EQ(CountXml(page, [](const XmlElement& e) { return e.name == "svg"; }), 9);
  }

  // The track-count figure at 10 GeV: a histogram per sample (step paths in palette colours)
  // and one ratio marker per bin where both samples have entries (bins 1, 2, 3).
  XmlElement root;
  std::string error;
  ASSERT_TRUE(ParseXml(ReadFile(out + "/ntracks_10gev.svg"), &root, &error)) << error;
  const auto& palette = plot::Palette();
  for (size_t s = 0; s < 2; ++s) {
    EXPECT_EQ(CountXml(root, [&](const XmlElement& e) {
                return e.name == "path" && e.AttributeIs("stroke", palette[s]) &&
                       e.AttributeIs("stroke-width", "1.3");
              }),
              1)
        << "histogram of sample " << s;
  }
  const std::vector<std::string> texts = XmlTexts(root);
  EXPECT_NE(std::find(texts.begin(), texts.end(), "model A (7 events)"), texts.end());
  EXPECT_NE(std::find(texts.begin(), texts.end(), "model B (6 events)"), texts.end());
  // Sample B's ratio markers are squares (rect) in its colour; its legend shows a box, not a
  // square marker, so every such rect is a ratio point.
  EXPECT_EQ(CountXml(root, [&](const XmlElement& e) {
              return e.name == "rect" && e.AttributeIs("fill", palette[1]) &&
                     !e.Attribute("fill-opacity");
            }),
            3);
  // The CSV has the same points: A = {1, 3, 2, 1}/7, B = {0, 2, 1, 2, 1}/6.
  const std::string csv = ReadFile(out + "/ntracks_10gev.csv");
  EXPECT_NE(csv.find("model B,1.5,2.5,1,6,"), std::string::npos) << csv;
  const double ratio = (1.0 / 6) / (2.0 / 7);
  EXPECT_NE(csv.find("," + FormatDouble(ratio) + ","), std::string::npos) << csv;

  // Means: the relative difference of B to A at 30 GeV is (11/3 − 3)/3.
  const std::string means = ReadFile(out + "/means_ntracks.csv");
  EXPECT_NE(means.find("model B,30,3,3," + FormatDouble(11.0 / 3) + ","), std::string::npos)
      << means;
  const Measured rd = RelativeDifference(r.Find(1, 30)->at(Observable::kTracks).mean.ToMeasured(),
                                         r.Find(0, 30)->at(Observable::kTracks).mean.ToMeasured());
  EXPECT_NEAR(rd.value, (11.0 / 3 - 3) / 3, 1e-12);
  EXPECT_NE(means.find("," + FormatDouble(rd.value) + "," + FormatDouble(rd.error) + "\n"),
            std::string::npos)
      << means;
}

// Runs `sdhcal ARGS`; returns the exit code and stdout + stderr.
std::pair<int, std::string> Sdhcal(const std::string& args) {
  FILE* pipe = popen((sdhcal::testing::SdhcalCommand(args) + " 2>&1").c_str(), "r");
  std::string out;
  std::array<char, 4096> buf;
  while (size_t n = fread(buf.data(), 1, buf.size(), pipe)) out.append(buf.data(), n);
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

TEST_F(CompareFilesTest, CommandLine) {
  WriteSample(At("fa.csv"), At("ta.csv"), 10, {0, 1, 2, 2}, 1);
  WriteSample(At("fb.csv"), At("tb.csv"), 10, {1, 1, 2, 3}, 2);
  auto [code, text] = Sdhcal("compare --samples=A=" + At("fa.csv") + ":" + At("ta.csv") +
                             ",B=" + At("fb.csv") + ":" + At("tb.csv") +
                             " --output_dir=" + At("out"));
  ASSERT_EQ(code, 0) << text;
  EXPECT_NE(text.find("2 samples, 1 beam energies (reference: A)"), std::string::npos) << text;
  EXPECT_TRUE(std::filesystem::exists(At("out/ntracks_10gev.svg")));
  std::tie(code, text) = Sdhcal("compare --samples=A=" + At("fa.csv") + " --output_dir=" +
                                At("out"));
  EXPECT_EQ(code, 1);
  EXPECT_NE(text.find("no ':' between the two files"), std::string::npos) << text;
  std::tie(code, text) = Sdhcal("compare --samples=A=" + At("fa.csv") + ":" + At("tb.csv") +
                                " --output_dir=" + At("out"));
  EXPECT_EQ(code, 1);
  EXPECT_NE(text.find("the two files must come from the same sdhcal reco run"),
            std::string::npos)
      << text;
  // The separation command on the same kind of files: π− only, so no separation point.
  std::tie(code, text) = Sdhcal("separation --features=" + At("fa.csv") + " --min_tracks=2" +
                                " --output_dir=" + At("sep"));
  EXPECT_EQ(code, 0) << text;
  EXPECT_NE(text.find("no beam energy has both e- and pi- events"), std::string::npos) << text;
  EXPECT_TRUE(std::filesystem::exists(At("sep/index.html")));
  std::tie(code, text) = Sdhcal("separation --features=" + At("fa.csv") + " --min_tracks=0" +
                                " --output_dir=" + At("sep"));
  EXPECT_EQ(code, 1);
  EXPECT_NE(text.find("--min_tracks must be >= 1"), std::string::npos) << text;
}

}  // namespace
}  // namespace sdhcal::report
