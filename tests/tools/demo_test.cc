// `sdhcal demo` end to end on small runs: every stage runs and the report it links exists.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <sstream>

#include "tests/test_files.h"

namespace sdhcal {
namespace {

using sdhcal::testing::ReadText;
using sdhcal::testing::RunCommand;
using sdhcal::testing::ScratchDir;

// The column `name` of a CSV with a header (after its "#" provenance lines), one value per
// data row.
std::vector<double> Column(const std::string& csv, const std::string& name) {
  std::istringstream in(csv);
  std::string line, cell;
  while (std::getline(in, line) && !line.empty() && line[0] == '#') {
  }
  std::istringstream header(line);
  int index = -1;
  for (int k = 0; std::getline(header, cell, ','); ++k) {
    if (cell == name) index = k;
  }
  EXPECT_GE(index, 0) << "no column " << name;
  std::vector<double> values;
  while (std::getline(in, line)) {
    std::istringstream row(line);
    for (int k = 0; std::getline(row, cell, ','); ++k) {
      if (k == index) values.push_back(std::stod(cell));
    }
  }
  return values;
}

TEST(DemoTest, RunsTheWholeChainAndWritesTheReports) {
  const auto dir = ScratchDir() / "demo";
  std::string out;
  const int rc = RunCommand(std::string(SDHCAL_BINARY) + " demo --events=300 --threads=2 " +
                                "--output_dir=" + dir.string(),
                            &out);
  ASSERT_EQ(rc, 0) << out;
  EXPECT_NE(out.find("Headline (evaluation half)"), std::string::npos) << out;
  // The commands it prints name the binary as it was invoked, so they run as printed.
  EXPECT_NE(out.find("\n$ " + std::string(SDHCAL_BINARY) + " simulate --"), std::string::npos)
      << out;
  EXPECT_EQ(out.find("\n$ sdhcal "), std::string::npos) << out;
  for (const char* file : {"index.html", "report/index.html", "report/linearity.svg",
                           "report/resolution.svg", "report/evolution.svg",
                           "report_uncorrected/index.html", "effmap_muons/index.html",
                           "effmap_pions/index.html", "separation/index.html",
                           "compare/index.html", "hits_compare/index.html", "event_display.svg",
                           "event_browser.html"}) {
    EXPECT_TRUE(std::filesystem::exists(dir / file)) << file;
  }
  EXPECT_NE(ReadText(dir / "constants/standard.json").find("\"linearity_correction\": {"),
            std::string::npos);
  const std::string summary = ReadText(dir / "report/summary.csv");
  const std::vector<double> energies = Column(summary, "energy_gev");
  ASSERT_EQ(energies.size(), 8u);
  // Loose bounds: with 300 events per energy (≈ 130 per half after the selection) a peak is
  // known to ≈ 1.5 %, twice over (correction and evaluation). The chain is calibrated, not
  // merely run; the correction itself is tested in tests/calib.
  for (const char* col : {"linearity_std", "linearity_ht"}) {
    for (double lin : Column(summary, col)) EXPECT_LT(std::abs(lin), 0.08) << col;
  }
  for (double r : Column(summary, "rres_std")) EXPECT_TRUE(r > 0.03 && r < 0.4) << r;
  EXPECT_EQ(Column(ReadText(dir / "report_uncorrected/summary.csv"), "energy_gev"), energies);

  // Issue 34: the efficiency maps count every track. Per layer, the ASICs' tracks (asics.csv)
  // add up to at least 95 % of the layer's (layers.csv), in fact to all of them: a crossing
  // on the dead ASIC 15:78 is counted apart (dead_crossings), in neither.
  for (const char* effmap : {"effmap_muons", "effmap_pions"}) {
    const std::string layers = ReadText(dir / effmap / "layers.csv");
    const std::string asics = ReadText(dir / effmap / "asics.csv");
    const std::vector<double> layer_tracks = Column(layers, "tracks");
    const std::vector<double> dead = Column(layers, "dead_crossings");
    const std::vector<double> asic_layer = Column(asics, "layer");
    const std::vector<double> asic_tracks = Column(asics, "tracks");
    ASSERT_EQ(layer_tracks.size(), 48u) << effmap;
    ASSERT_EQ(asic_tracks.size(), asic_layer.size()) << effmap;
    std::vector<double> sum(48, 0.0);
    for (size_t n = 0; n < asic_tracks.size(); ++n) sum[static_cast<int>(asic_layer[n])] += asic_tracks[n];
    for (int k = 1; k < 47; ++k) {
      ASSERT_GT(layer_tracks[k], 0) << effmap << " layer " << k;
      EXPECT_GE(sum[k], 0.95 * layer_tracks[k]) << effmap << " layer " << k;
      EXPECT_EQ(sum[k], layer_tracks[k]) << effmap << " layer " << k;
    }
    EXPECT_GT(dead[15], 0) << effmap << ": the beam crosses the dead ASIC 15:78";
  }

  // The dashboard: the headline table, the key figures as images, the runs, and a link to
  // every page; the event browser is among them.
  const std::string index = ReadText(dir / "index.html");
  for (const char* part : {"Headline: energy linearity and resolution", "stat ⊕ syst",
                           "<img src=\"report/linearity.svg\"", "<img src=\"report/resolution.svg\"",
                           "<img src=\"effmap_muons/efficiency_layers.svg\"",
                           "<img src=\"separation/track_counts.svg\"",
                           "<img src=\"hits_compare/nhit.svg\"", "features/pi-_80gev.csv",
                           "Software and settings", "href=\"event_browser.html\""}) {
    EXPECT_NE(index.find(part), std::string::npos) << part;
  }
  for (const auto& entry : std::filesystem::recursive_directory_iterator(dir)) {
    if (entry.path().extension() != ".html" || entry.path() == dir / "index.html") continue;
    const std::string rel = std::filesystem::relative(entry.path(), dir).generic_string();
    EXPECT_NE(index.find("href=\"" + rel + "\""), std::string::npos) << rel;
  }
  const std::string browser = ReadText(dir / "event_browser.html");
  EXPECT_NE(browser.find("data-event=\"9\""), std::string::npos);
  EXPECT_EQ(browser.find("data-event=\"10\""), std::string::npos);
}

// The help shows what the demo does when the flags are left out (it once showed the shared
// flags' own defaults, 1000 events and no folder, while the demo ran 4000 into demo-output/).
TEST(DemoTest, HelpShowsTheDemosOwnDefaults) {
  for (const char* args : {" help demo", " demo --help"}) {
    std::string out;
    ASSERT_EQ(RunCommand(std::string(SDHCAL_BINARY) + args, &out), 0) << out;
    EXPECT_NE(out.find("  --events (int64, default \"4000\")\n"), std::string::npos) << out;
    EXPECT_NE(out.find("  --output_dir (string, default \"demo-output\")\n"), std::string::npos)
        << out;
  }
  // The defaults are the demo's alone: simulate keeps the shared flag's.
  std::string out;
  ASSERT_EQ(RunCommand(std::string(SDHCAL_BINARY) + " help simulate", &out), 0) << out;
  EXPECT_EQ(out.find("  --events (int64, default \"4000\")"), std::string::npos) << out;
  EXPECT_NE(out.find("  --events (int64, default \""), std::string::npos) << out;
}

}  // namespace
}  // namespace sdhcal
