// e/π separation (paper §3.3): counting, rejection and efficiency arithmetic on hand-made
// features, the Wilson bounds, and the report files (well-formed SVG with the expected series).
#include "analysis/separation.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "report/separation_report.h"
#include "tests/report/svg_xml.h"

namespace sdhcal::report {
namespace {

using sdhcal::testing::CountXml;
using sdhcal::testing::ParseXml;
using sdhcal::testing::XmlElement;
using sdhcal::testing::XmlTexts;

// `n` events of (particle, energy) with `tracks` tracks each, appended to *out.
void AddEvents(std::vector<EventFeatures>* out, const std::string& particle, double energy,
               int n, int tracks) {
  for (int k = 0; k < n; ++k) {
    EventFeatures f;
    f.run = 1;
    f.event = out->size();
    f.particle = particle;
    f.energy_gev = energy;
    f.ntracks = tracks;
    out->push_back(f);
  }
}

// e−: 97 events with 0 tracks, 2 with 1, 1 with 3. π−: 2 with 0, 10 with 1, 38 with 4.
std::vector<EventFeatures> HandMade() {
  std::vector<EventFeatures> f;
  AddEvents(&f, "e-", 10, 97, 0);
  AddEvents(&f, "pi-", 10, 10, 1);
  AddEvents(&f, "e-", 10, 2, 1);
  AddEvents(&f, "pi-", 10, 2, 0);
  AddEvents(&f, "e-", 10, 1, 3);
  AddEvents(&f, "pi-", 10, 38, 4);
  AddEvents(&f, "e-", 20, 5, 0);  // no pions at 20 GeV: no separation point
  return f;
}

std::string ReadFile(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(SeparationTest, CountsPerParticleAndEnergy) {
  const SeparationResult r = ComputeSeparation(HandMade());
  ASSERT_EQ(r.samples.size(), 3u);  // (e-, 10), (e-, 20), (pi-, 10)
  const TrackCountSample* e = r.Find("e-", 10);
  const TrackCountSample* pi = r.Find("pi-", 10);
  ASSERT_TRUE(e && pi);
  EXPECT_EQ(e->events, 100);
  EXPECT_EQ(e->counts, (std::vector<int64_t>{97, 2, 0, 1}));
  EXPECT_EQ(pi->counts, (std::vector<int64_t>{2, 10, 0, 0, 38}));
  EXPECT_EQ(e->AtLeast(1), 3);
  EXPECT_EQ(pi->AtLeast(2), 38);
  EXPECT_EQ(pi->AtLeast(0), 50);
  EXPECT_EQ(pi->AtLeast(9), 0);
  // Mean and its error: values 0×2, 1×10, 4×38 → mean 162/50 = 3.24.
  const Measured m = pi->MeanTracks();
  EXPECT_DOUBLE_EQ(m.value, 3.24);
  const double var = (2 * 3.24 * 3.24 + 10 * 2.24 * 2.24 + 38 * 0.76 * 0.76) / 49;
  EXPECT_NEAR(m.error, std::sqrt(var / 50), 1e-12);
}

TEST(SeparationTest, RejectionAndEfficiencyOfAtLeastOneTrack) {
  const SeparationResult r = ComputeSeparation(HandMade());
  ASSERT_EQ(r.points.size(), 1u);
  const SeparationPoint& p = r.points[0];
  EXPECT_EQ(p.energy_gev, 10);
  EXPECT_EQ(p.electron_rejection.pass, 97);
  EXPECT_EQ(p.electron_rejection.total, 100);
  EXPECT_DOUBLE_EQ(p.electron_rejection.value, 0.97);
  EXPECT_NEAR(p.electron_rejection.error, std::sqrt(0.97 * 0.03 / 100), 1e-15);
  EXPECT_EQ(p.hadron_efficiency.pass, 48);
  EXPECT_DOUBLE_EQ(p.hadron_efficiency.value, 0.96);
  EXPECT_NEAR(p.hadron_efficiency.error, std::sqrt(0.96 * 0.04 / 50), 1e-15);
}

TEST(SeparationTest, CutOnNTracks) {
  SeparationConfig c;
  c.min_tracks = 2;
  const SeparationResult r = ComputeSeparation(HandMade(), c);
  ASSERT_EQ(r.points.size(), 1u);
  EXPECT_DOUBLE_EQ(r.points[0].electron_rejection.value, 0.99);  // only the 3-track e−
  EXPECT_DOUBLE_EQ(r.points[0].hadron_efficiency.value, 0.76);   // the 38 four-track π−
  // The scan holds N = 1 … 5 whatever min_tracks is.
  ASSERT_EQ(r.scan.size(), 5u);
  EXPECT_DOUBLE_EQ(r.scan[0][0].electron_rejection.value, 0.97);
  EXPECT_DOUBLE_EQ(r.scan[1][0].hadron_efficiency.value, 0.76);
  EXPECT_DOUBLE_EQ(r.scan[3][0].electron_rejection.value, 1.0);  // N = 4
  EXPECT_DOUBLE_EQ(r.scan[3][0].hadron_efficiency.value, 0.76);
  EXPECT_DOUBLE_EQ(r.scan[4][0].hadron_efficiency.value, 0.0);   // N = 5
  c.min_tracks = 0;
  EXPECT_THROW(ComputeSeparation(HandMade(), c), std::invalid_argument);
}

TEST(SeparationTest, BinomialFractionAndWilsonBounds) {
  // p = 0: the Wilson upper bound at z = 1 is 1/(n + 1); the binomial error vanishes.
  Fraction f = BinomialFraction(0, 100);
  EXPECT_EQ(f.value, 0);
  EXPECT_EQ(f.error, 0);
  EXPECT_EQ(f.lower, 0);
  EXPECT_NEAR(f.upper, 1.0 / 101, 1e-15);
  f = BinomialFraction(100, 100);
  EXPECT_NEAR(f.lower, 100.0 / 101, 1e-15);
  EXPECT_NEAR(f.upper, 1, 1e-15);
  // Away from the edges the interval brackets p and is about ±σ wide.
  f = BinomialFraction(500, 1000);
  EXPECT_NEAR(f.upper - f.value, f.error, 1e-4);
  EXPECT_NEAR(f.value - f.lower, f.error, 1e-4);
  EXPECT_TRUE(std::isnan(BinomialFraction(0, 0).value));
  EXPECT_THROW(BinomialFraction(3, 2), std::invalid_argument);
}

TEST(SeparationTest, ReportFilesHoldTheNumbersAndSeries) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("sdhcal_separation_test_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::vector<EventFeatures> f = HandMade();
  AddEvents(&f, "e-", 50, 40, 0);
  AddEvents(&f, "pi-", 50, 60, 2);
  SeparationConfig c;
  c.figure_energies_gev = {10, 30, 50};  // 30 is missing from the data: skipped
  const SeparationResult r = WriteSeparationReport(f, c, dir.string());
  ASSERT_EQ(r.points.size(), 2u);
  for (const char* name : {"separation.csv", "separation.json", "samples.csv", "scan.csv",
                           "track_counts.csv", "track_counts.svg", "selection.svg",
                           "index.html"}) {
    EXPECT_TRUE(std::filesystem::exists(dir / name)) << name;
  }
  const std::string csv = ReadFile(dir / "separation.csv");
  // 10 GeV: the paper's 99 % and 95 % sit next to the measured 97 % and 96 %.
  EXPECT_NE(csv.find("\n10,1,100,0.97,"), std::string::npos) << csv;
  EXPECT_NE(csv.find(",0.99,0.95\n"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\n50,1,40,1,0,"), std::string::npos) << csv;

  XmlElement root;
  std::string error;
  const std::string svg = ReadFile(dir / "track_counts.svg");
  ASSERT_TRUE(ParseXml(svg, &root, &error)) << error;
  EXPECT_EQ(root.name, "svg");
  // One panel per drawn energy (10 and 50), each with a π− and an e− histogram.
  const std::vector<std::string> texts = XmlTexts(root);
  auto has_text = [&](const std::string& t) {
    return std::find(texts.begin(), texts.end(), t) != texts.end();
  };
  EXPECT_TRUE(has_text("10 GeV"));
  EXPECT_TRUE(has_text("50 GeV"));
  EXPECT_FALSE(has_text("30 GeV"));
  EXPECT_TRUE(has_text("\u03c0\u2212 (50 events)"));
  EXPECT_TRUE(has_text("e\u2212 (100 events)"));
  EXPECT_TRUE(has_text("\u03c0\u2212 (60 events)"));
  EXPECT_EQ(CountXml(root, [](const XmlElement& e) { return e.name == "clipPath"; }), 2);
  const int pion_hists = CountXml(root, [](const XmlElement& e) {
    return e.name == "path" && e.AttributeIs("fill", "#0072b2") &&
           e.AttributeIs("stroke", "#0072b2");
  });
  EXPECT_EQ(pion_hists, 2);
  ASSERT_TRUE(ParseXml(ReadFile(dir / "selection.svg"), &root, &error)) << error;
  // The page is well-formed too (XHTML-compatible: escaped text, closed tags).
  ASSERT_TRUE(ParseXml(ReadFile(dir / "index.html"), &root, &error)) << error;
  EXPECT_EQ(CountXml(root, [](const XmlElement& e) { return e.name == "table"; }), 3);
  EXPECT_EQ(CountXml(root, [](const XmlElement& e) { return e.name == "svg"; }), 2);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace sdhcal::report
