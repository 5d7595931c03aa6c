// The dashboard (issue 34 part 1) on a hand-made results folder: the headline from
// report/summary.json with stat ⊕ syst, thumbnails of the figures that exist only, the runs
// of the features files, the efficiency map's summary, and a link to every page but those of
// logs/ and shards/.
#include "report/dashboard.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "tests/test_files.h"

namespace sdhcal::report {
namespace {

using sdhcal::testing::ReadText;
using sdhcal::testing::ScratchDir;
using sdhcal::testing::WriteText;

void Page(const std::filesystem::path& p, const std::string& title) {
  std::filesystem::create_directories(p.parent_path());
  WriteText(p, "<!DOCTYPE html><html><head><title>" + title + "</title></head></html>\n");
}

TEST(DashboardTest, HeadlineThumbnailsRunsAndEveryPage) {
  const auto dir = ScratchDir();
  Page(dir / "report/index.html", "sdhcal energy report");
  WriteText(dir / "report/linearity.svg", "<svg xmlns=\"http://www.w3.org/2000/svg\"/>");
  WriteText(dir / "report/summary.json", R"({"events": {"read": 100, "selected": 90, "evaluated": 45},
    "evaluation_half": "odd", "selection": {"min_tracks": 1, "particle": ""},
    "energies": [{"energy_gev": 10, "events": 45, "linearity_std": 0.0123, "linearity_std_err": 0.001,
      "linearity_ht": -0.004, "linearity_ht_err": 0.002, "delta_r": -0.05, "delta_r_err": 0.03,
      "standard": {"relative": 0.2, "relative_error": 0.01}, "ht": {"relative": 0.19, "relative_error": 0.01},
      "total_error": {"linearity_std": 0.004, "linearity_ht": 0.005, "rres_std": 0.02, "rres_ht": 0.03,
                      "delta_r": 0.04}}],
    "resolution_fit": {"standard": {"ok": true, "a": 0.6, "a_error": 0.05, "b": 0.01, "b_error": 0.02,
                                    "c": 0, "c_error": 1, "chi2": 3.3, "ndf": 5},
                       "ht": {"ok": false}},
    "provenance": {"sdhcal_version": "9.9", "command": "report", "settings": {"seed": "1"}}})");
  Page(dir / "effmap/mu/index.html", "SDHCAL layer efficiency");
  WriteText(dir / "effmap/mu/efficiency_layers.svg", "<svg xmlns=\"http://www.w3.org/2000/svg\"/>");
  WriteText(dir / "effmap/mu/summary.json",
            R"({"events": 10, "tracks_used": 9, "layers_measured": 46, "mean_efficiency": 0.95,
                "rms_efficiency": 0.01, "mean_multiplicity": 1.6})");
  Page(dir / "effmap/e/index.html", "SDHCAL layer efficiency");
  WriteText(dir / "effmap/e/efficiency_layers.svg", "<svg xmlns=\"http://www.w3.org/2000/svg\"/>");
  WriteText(dir / "effmap/e/summary.json",
            R"({"events": 10, "tracks_used": 0, "layers_measured": 0,
                "nothing_measured": "no HT track was found in the 10 events"})");
  Page(dir / "shards/effmap/x/index.html", "a shard");
  Page(dir / "logs/x.html", "a log");
  std::filesystem::create_directories(dir / "features");
  WriteText(dir / "features/pi.csv",
            "# sdhcal_version=9.9\nrun,event,particle,energy_gev,nhit\n7,0,pi-,10,100\n7,1,pi-,10,90\n");
  WriteText(dir / "events.svg", "<svg xmlns=\"http://www.w3.org/2000/svg\"/>");
  DashboardConfig config;
  config.title = "a test";
  WriteDashboard(dir.string(), config, Provenance{});
  const std::string h = ReadText(dir / "index.html");
  for (const char* part :
       {"<title>a test</title>", "stat ⊕ syst", "<td>10</td><td>45</td><td>+1.23 ± 0.40</td>",
        "<td>-0.40 ± 0.50</td><td>20.00 ± 2.00</td><td>19.00 ± 3.00</td><td>-5.00 ± 4.00</td>",
        "a = 0.600 ± 0.050", "HT: the fit failed", "100 events read, 90 selected, 45 evaluated",
        "<img src=\"report/linearity.svg\"", "<img src=\"effmap/mu/efficiency_layers.svg\"",
        "no HT track was found in the 10 events", "<td>features/pi.csv</td><td>7</td><td>pi-</td>"
        "<td>10</td><td>2</td>",
        "<td>9.9</td><td><code>sdhcal report</code></td><td><code>--seed=1</code>",
        "href=\"report/index.html\"", "href=\"effmap/mu/index.html\"", "href=\"effmap/e/index.html\"",
        "href=\"events.svg\""}) {
    EXPECT_NE(h.find(part), std::string::npos) << part;
  }
  // Figures that do not exist, an empty map's figure, shards and logs: not on the page.
  for (const char* part : {"resolution.svg", "<img src=\"effmap/e/", "shards/", "logs/",
                           "particle = "}) {
    EXPECT_EQ(h.find(part), std::string::npos) << part;
  }
  EXPECT_THROW(WriteDashboard((dir / "missing").string(), config), std::invalid_argument);
}

TEST(DashboardTest, AFolderWithoutAReportSaysSo) {
  const auto dir = ScratchDir();
  WriteDashboard(dir.string(), DashboardConfig{}, Provenance{});
  const std::string h = ReadText(dir / "index.html");
  EXPECT_NE(h.find("No energy report in this folder"), std::string::npos);
  EXPECT_NE(h.find("No features files"), std::string::npos);
}

}  // namespace
}  // namespace sdhcal::report
