// Event display (paper figs. 2, 3, 5, 6): a known event — a beam muon through the 48 layers
// plus one noise hit — is drawn with its track hits in the highlight colour in every
// projection, the noise hit in its threshold colour, the fitted line, and the accumulator.
#include "report/event_display.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tests/reco/synthetic_events.h"
#include "tests/report/svg_xml.h"
#include "tests/test_files.h"

namespace sdhcal::report {
namespace {

using sdhcal::testing::CountXml;
using sdhcal::testing::ParseXml;
using sdhcal::testing::XmlElement;
using sdhcal::testing::XmlTexts;

struct KnownEvent {
  Geometry geometry;
  Event event;
  size_t muon_hits = 0;
};

// A muon along z at x = 30.5 cm, y = 60.5 cm (pad multiplicity about 1.7), and one
// threshold-3 noise hit far from it.
KnownEvent MuonWithNoise() {
  KnownEvent k;
  k.event.run = 3;
  k.event.event = 17;
  sdhcal::testing::AddTrack(k.geometry, &k.event, 30.5, 60.5, 0, 0);
  k.muon_hits = k.event.hits.size();
  sdhcal::testing::AddHit(k.geometry, &k.event, 80, 10, 20, 3);
  return k;
}

int CountFill(const XmlElement& root, const std::string& element, const std::string& color) {
  return CountXml(root, [&](const XmlElement& e) {
    return e.name == element && e.AttributeIs("fill", color);
  });
}

TEST(EventDisplayTest, TrackHitsAreTheMuonsHits) {
  const KnownEvent k = MuonWithNoise();
  RecoScratch scratch;
  const EventReco reco = ReconstructEvent(k.event, k.geometry, RecoConfig{}, &scratch);
  ASSERT_EQ(reco.tracks.size(), 1u);
  const std::vector<int> track_of_hit = TrackOfHit(k.event, reco);
  ASSERT_EQ(track_of_hit.size(), k.event.hits.size());
  for (size_t h = 0; h < k.muon_hits; ++h) EXPECT_EQ(track_of_hit[h], 0) << "hit " << h;
  EXPECT_EQ(track_of_hit.back(), -1);  // the noise hit
}

TEST(EventDisplayTest, DrawsTrackHitsInTheHighlightColour) {
  const KnownEvent k = MuonWithNoise();
  RecoScratch scratch;
  const EventReco reco = ReconstructEvent(k.event, k.geometry, RecoConfig{}, &scratch);
  ASSERT_EQ(reco.tracks.size(), 1u);
  EventDisplayConfig config;
  config.title = "known muon";
  const std::string svg = EventDisplaySvg(k.event, k.geometry, reco, &scratch.first,
                                          scratch.zx_binning.get(), scratch.peaks, config);
  XmlElement root;
  std::string error;
  ASSERT_TRUE(ParseXml(svg, &root, &error)) << error;
  ASSERT_EQ(root.name, "svg");
  // Four figures: three projections and the accumulator, each a nested <svg>.
  EXPECT_EQ(CountXml(root, [](const XmlElement& e) { return e.name == "svg"; }), 1 + 4);

  // Every muon hit is a red square in each of the three projections (+1 legend sample);
  // the noise hit is a square of the threshold-3 colour in each (+1 legend sample).
  EXPECT_EQ(CountFill(root, "rect", config.track_color), static_cast<int>(3 * k.muon_hits + 1));
  EXPECT_EQ(CountFill(root, "rect", config.threshold_colors[2]), 3 + 1);
  EXPECT_EQ(CountFill(root, "rect", config.threshold_colors[0]), 1);  // legend only
  // One fitted line per projection in the highlight colour (+1 legend line).
  EXPECT_EQ(CountXml(root, [&](const XmlElement& e) {
              return e.name == "path" && e.AttributeIs("stroke", config.track_color) &&
                     e.AttributeIs("fill", "none");
            }),
            3);
  EXPECT_EQ(CountXml(root, [&](const XmlElement& e) {
              return e.name == "line" && e.AttributeIs("stroke", config.track_color);
            }),
            1);
  // The accumulator (the fourth figure): one cell per non-empty (θ, ρ) bin, plus the
  // 64-step colour bar; the accepted peak is a red circle (+1 legend sample).
  int filled_bins = 0;
  for (int i = 0; i < scratch.first.n_theta; ++i) {
    for (int b = 0; b < scratch.first.n_rho; ++b) filled_bins += scratch.first.Count(i, b) > 0;
  }
  EXPECT_GT(filled_bins, 48 * 50);  // 48 candidates, ~100 θ samples each (overlaps merge)
  std::vector<const XmlElement*> figures;
  for (const XmlElement& c : root.children) {
    if (c.name == "svg") figures.push_back(&c);
  }
  ASSERT_EQ(figures.size(), 4u);
  EXPECT_EQ(CountXml(*figures[3], [](const XmlElement& e) {
              const std::string* f = e.Attribute("fill");
              return e.name == "rect" && f && f->rfind("#", 0) == 0;
            }),
            filled_bins + 64);
  EXPECT_EQ(CountFill(root, "circle", config.track_color), 1 + 1);
  const std::vector<std::string> texts = XmlTexts(root);
  const auto has = [&](const std::string& t) {
    return std::find(texts.begin(), texts.end(), t) != texts.end();
  };
  EXPECT_TRUE(has("known muon"));
  EXPECT_TRUE(has("HT track hits (" + std::to_string(k.muon_hits) + ")"));
  EXPECT_TRUE(has("threshold 3 (1 hits)"));
  EXPECT_TRUE(has("HT tracks (1)"));
  EXPECT_TRUE(has("z [cm]"));
  EXPECT_TRUE(has("x [cm]"));
  EXPECT_TRUE(has("y [cm]"));

  // Without the accumulator: the three projections only.
  config.show_accumulator = false;
  ASSERT_TRUE(ParseXml(EventDisplaySvg(k.event, k.geometry, reco, &scratch.first,
                                       scratch.zx_binning.get(), scratch.peaks, config),
                       &root, &error))
      << error;
  EXPECT_EQ(CountXml(root, [](const XmlElement& e) { return e.name == "svg"; }), 1 + 3);
}

TEST(EventDisplayTest, DiagnosticsOutputIsTheFirstTransformAndChangesNothingElse) {
  const KnownEvent k = MuonWithNoise();
  RecoScratch scratch;
  EventReco plain, with;
  ReconstructEvent(k.event, k.geometry, RecoConfig{}, &scratch, &plain);
  RecoDiagnostics diagnostics;
  ReconstructEvent(k.event, k.geometry, RecoConfig{}, &scratch, &with, &diagnostics);
  EXPECT_EQ(plain.features.nhit, with.features.nhit);
  EXPECT_EQ(plain.track_clusters, with.track_clusters);
  ASSERT_EQ(plain.tracks.size(), with.tracks.size());
  ASSERT_TRUE(diagnostics.zx_binning.has_value());
  EXPECT_EQ(diagnostics.zx_accumulator.n_points, static_cast<int>(with.candidates.size()));
  EXPECT_EQ(diagnostics.zx_accumulator.counts, scratch.first.counts);
  EXPECT_FALSE(diagnostics.zx_peaks.empty());
  const EventDisplayConfig config;
  EXPECT_EQ(EventDisplaySvg(k.event, k.geometry, with, &diagnostics, config),
            DisplayEvent(k.event, k.geometry, RecoConfig{}, config));
  EXPECT_EQ(EventDisplaySvg(k.event, k.geometry, with, &diagnostics, config),
            EventDisplaySvg(k.event, k.geometry, with, &scratch.first, scratch.zx_binning.get(),
                            scratch.peaks, config));
}

TEST(EventDisplayTest, EmptyEventStillDraws) {
  const Geometry g;
  Event empty;
  const std::string svg = DisplayEvent(empty, g, RecoConfig{}, EventDisplayConfig{});
  XmlElement root;
  std::string error;
  ASSERT_TRUE(ParseXml(svg, &root, &error)) << error;
  EXPECT_EQ(CountFill(root, "rect", plot::kRed), 1);  // the legend sample only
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

TEST(EventDisplayCliTest, DrawsTheRequestedEventOfASimulatedRun) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("sdhcal_display_cli_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string hits = (dir / "pi.csv").string(), out = (dir / "ev.svg").string();
  auto [code, text] = Sdhcal("simulate --particle=pi- --energy=20 --events=12 --first_event=100 "
                             "--run=9 --seed=5 --threads=1 --output=" + hits);
  ASSERT_EQ(code, 0) << text;
  std::tie(code, text) = Sdhcal("display --input=" + hits + " --event=107 --output=" + out);
  ASSERT_EQ(code, 0) << text;
  std::ifstream in(out);
  std::stringstream svg;
  svg << in.rdbuf();
  XmlElement root;
  std::string error;
  ASSERT_TRUE(ParseXml(svg.str(), &root, &error)) << error;
  const std::vector<std::string> texts = XmlTexts(root);
  ASSERT_FALSE(texts.empty());
  EXPECT_EQ(texts[0].rfind("Run 9, event 107: \u03c0\u2212 20 GeV, ", 0), 0u) << texts[0];

  std::tie(code, text) = Sdhcal("display --input=" + hits + " --event=5 --output=" + out);
  EXPECT_EQ(code, 1);
  EXPECT_NE(text.find("no event 5 (the file holds 12 events numbered 100 ... 111)"),
            std::string::npos)
      << text;
  std::tie(code, text) =
      Sdhcal("display --input=" + hits + " --format=jpg --output=" + out);
  EXPECT_EQ(code, 1);
  EXPECT_NE(text.find("--format must be svg, png or html"), std::string::npos) << text;
  std::filesystem::remove_all(dir);
}

// The event browser: N events from --event on in one page, each with its number, its
// display (projections and accumulator) and the stepping controls; the events after the
// file's last are simply not there; --events without an .html output is refused.
TEST(EventDisplayCliTest, BrowserStepsThroughTheRequestedEvents) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("sdhcal_browser_cli_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string hits = (dir / "pi.csv").string(), page = (dir / "events.html").string();
  auto [code, text] = Sdhcal("simulate --particle=pi- --energy=20 --events=12 --first_event=100 "
                             "--run=9 --seed=5 --threads=1 --output=" + hits);
  ASSERT_EQ(code, 0) << text;
  std::tie(code, text) =
      Sdhcal("display --input=" + hits + " --event=103 --events=4 --output=" + page);
  ASSERT_EQ(code, 0) << text;
  EXPECT_NE(text.find("4 events (103 ... 106)"), std::string::npos) << text;
  std::ifstream in(page);
  std::stringstream html;
  html << in.rdbuf();
  const std::string h = html.str();
  for (int n = 103; n <= 106; ++n) {
    EXPECT_NE(h.find("data-event=\"" + std::to_string(n) + "\""), std::string::npos) << n;
  }
  EXPECT_EQ(h.find("data-event=\"102\""), std::string::npos);
  EXPECT_EQ(h.find("data-event=\"107\""), std::string::npos);
  for (const char* part : {"id=\"prev\"", "id=\"next\"", "id=\"number\"", "<script>",
                           "accumulator of the (z, x) transform", "z\u2013x projection",
                           "z\u2013y projection", "x\u2013y projection"}) {
    EXPECT_NE(h.find(part), std::string::npos) << part;
  }
  // Self-contained: nothing is loaded from elsewhere.
  EXPECT_EQ(h.find("src=\""), std::string::npos);
  EXPECT_EQ(h.find("href=\"http"), std::string::npos);
  // Past the end of the file: the events that exist.
  std::tie(code, text) =
      Sdhcal("display --input=" + hits + " --event=110 --events=5 --output=" + page);
  ASSERT_EQ(code, 0) << text;
  EXPECT_NE(text.find("2 events (110 ... 111)"), std::string::npos) << text;
  std::tie(code, text) =
      Sdhcal("display --input=" + hits + " --events=3 --output=" + (dir / "ev.svg").string());
  EXPECT_EQ(code, 1);
  EXPECT_NE(text.find("--events writes the event browser"), std::string::npos) << text;
  std::filesystem::remove_all(dir);
}

TEST(EventDisplayTest, ThresholdColoursDifferInLightness) {
  // Printed in grey, thresholds 1, 2 and 3 must still be told apart (issue 34: two similar
  // blues): relative luminance at least 0.15 apart, and none is the track colour.
  const EventDisplayConfig config;
  const auto luminance = [](const std::string& hex) {
    const long v = std::strtol(hex.c_str() + 1, nullptr, 16);
    return (0.2126 * ((v >> 16) & 255) + 0.7152 * ((v >> 8) & 255) + 0.0722 * (v & 255)) / 255;
  };
  for (int a = 0; a < 3; ++a) {
    EXPECT_NE(config.threshold_colors[a], config.track_color);
    for (int b = a + 1; b < 3; ++b) {
      EXPECT_GT(std::abs(luminance(config.threshold_colors[a]) -
                         luminance(config.threshold_colors[b])),
                0.15)
          << config.threshold_colors[a] << " " << config.threshold_colors[b];
    }
  }
}

}  // namespace
}  // namespace sdhcal::report
