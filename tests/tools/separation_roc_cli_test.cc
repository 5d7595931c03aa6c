// `sdhcal separation`'s ROC through the binary: hand-made features files whose best points
// are known, chosen on a tuning file and measured on another; the figures and tables it
// writes next to the old outputs; a bad ROC flag.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tests/test_files.h"
#include "tests/tools/cli_helpers.h"

namespace sdhcal {
namespace {

namespace fs = std::filesystem;
using sdhcal::testing::ReadText;
using sdhcal::testing::ScratchDir;
using sdhcal::testing::WriteText;
using testing::Column;
using testing::Sdhcal;

// n rows "particle, 10 GeV, nhit 100, n3, ntracks, shower_start", events numbered from *next.
std::string Rows(int n, const std::string& particle, int n3, int ntracks, int start,
                 int* next) {
  std::string s;
  for (int i = 0; i < n; ++i, ++*next) {
    s += "1," + std::to_string(*next) + "," + particle + ",10,100," + std::to_string(100 - n3) +
         ",0," + std::to_string(n3) + ",0,0,0,0," + std::to_string(ntracks) + "," +
         std::to_string(start) + "\n";
  }
  return s;
}

// As tests/analysis/separation_roc_test.cc: 100 e− (2 with a track, 1 starting in layer 4),
// 100 π− (80 with a track; 10 late, sparse ones that `spoil` makes early and dense).
std::string Features(bool spoil) {
  int ev = 0;
  std::string s = "run,event,particle,energy_gev,nhit,n1,n2,n3,nht,nht1,nht2,nht3,ntracks,"
                  "shower_start\n";
  s += Rows(97, "e-", 8, 0, 0, &ev) + Rows(2, "e-", 8, 1, 0, &ev) + Rows(1, "e-", 8, 0, 4, &ev);
  s += Rows(80, "pi-", 3, 1, 10, &ev);
  s += spoil ? Rows(10, "pi-", 9, 0, 0, &ev) : Rows(10, "pi-", 3, 0, 6, &ev);
  s += Rows(6, "pi-", 3, 0, 0, &ev) + Rows(4, "pi-", 9, 0, 6, &ev);
  return s;
}

TEST(SeparationRocCli, ChosenOnTuningMeasuredOnOther) {
  const fs::path dir = ScratchDir();
  WriteText(dir / "tune.csv", Features(false));
  WriteText(dir / "measure.csv", Features(true));
  const auto run = Sdhcal("separation --features=" + (dir / "measure.csv").string() +
                          " --roc_tuning_features=" + (dir / "tune.csv").string() +
                          " --roc_sample='hand-made rows' --output_dir=" + (dir / "out").string());
  ASSERT_EQ(run.code, 0) << run.output;
  // The terminal names the chosen selection with its measured figures.
  EXPECT_NE(run.output.find("chosen on the tuning sample"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("ntracks>=1 | shower_start>=5 | n3_fraction<=0.03  e- rejection "
                            "98.00 ± 1.40 %"),
            std::string::npos)
      << run.output;
  const std::string best = ReadText(dir / "out" / "roc_best.csv");
  EXPECT_EQ(Column(best, "selection"),
            (std::vector<std::string>{"n3_fraction<=0.03",
                                      "ntracks>=1 | shower_start>=5 | n3_fraction<=0.03"}));
  EXPECT_EQ(Column(best, "hadron_efficiency"), (std::vector<std::string>{"0.86", "0.9"}));
  EXPECT_EQ(Column(best, "chosen_hadron_efficiency"), (std::vector<std::string>{"0.96", "1"}));
  EXPECT_EQ(Column(best, "chosen_on"), (std::vector<std::string>{"tuning", "tuning"}));

  const std::string roc = ReadText(dir / "out" / "roc.csv");
  const std::vector<std::string> selections = Column(roc, "selection");
  ASSERT_FALSE(selections.empty());
  EXPECT_EQ(selections[0], "ntracks>=1");
  EXPECT_EQ(Column(roc, "hadron_efficiency")[0], "0.8");
  EXPECT_EQ(Column(roc, "electron_rejection_pass")[0], "98");

  const auto j = nlohmann::json::parse(ReadText(dir / "out" / "roc.json"));
  EXPECT_EQ(j["best"][1]["measured"]["hadron_efficiency"]["pass"], 90);
  EXPECT_TRUE(j.contains("provenance"));
  // The figure says what it was measured on and marks the best points.
  const std::string svg = ReadText(dir / "out" / "roc_10gev.svg");
  EXPECT_NE(svg.find("on hand-made rows"), std::string::npos);
  EXPECT_NE(svg.find("best at each target"), std::string::npos);
  EXPECT_NE(ReadText(dir / "out" / "roc.html").find("ntracks&gt;=1 | shower_start&gt;=5"),
            std::string::npos);
  // The old outputs are still there.
  EXPECT_TRUE(fs::exists(dir / "out" / "separation.csv"));
  EXPECT_TRUE(fs::exists(dir / "out" / "track_counts.svg"));
}

TEST(SeparationRocCli, BadRejectionTargetIsOneLineError) {
  const fs::path dir = ScratchDir();
  WriteText(dir / "f.csv", Features(false));
  const auto run = Sdhcal("separation --features=" + (dir / "f.csv").string() +
                          " --roc_rejections=0.99,1.5 --output_dir=" + (dir / "out").string());
  EXPECT_NE(run.code, 0);
  EXPECT_NE(run.output.find("rejection target must be in (0, 1), got 1.5"), std::string::npos)
      << run.output;
  EXPECT_FALSE(fs::exists(dir / "out" / "separation.csv"));
}

}  // namespace
}  // namespace sdhcal
