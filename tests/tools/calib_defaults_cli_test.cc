// Issue 15, part 2: `sdhcal calibrate` with no tuning flags calibrates better than the
// paper's recipe, and --flagfile=configs/calib_paper.flags is exactly the paper's recipe: the
// plain least χ², whose solution the closed form gives independently.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "calib/calibrator.h"
#include "calib/feature_table.h"
#include "tests/test_files.h"
#include "tests/tools/cli_helpers.h"

namespace sdhcal {
namespace {

using testing::Column;
using testing::Join;
using testing::PionRun;
using testing::ReadText;
using testing::Sdhcal;

// Mean |linearity| over the energies and both methods: with a few hundred evaluated events
// per energy a single peak moves by ~1 %, so the mean separates the recipes, the maximum not.
double MeanAbsLinearity(const std::string& summary_csv) {
  double sum = 0;
  int n = 0;
  for (const char* col : {"linearity_std", "linearity_ht"}) {
    for (const std::string& v : Column(summary_csv, col)) {
      sum += std::abs(std::stod(v));
      ++n;
    }
  }
  return n ? sum / n : 1.0;
}

TEST(CalibDefaultsCliTest, DefaultsBeatThePaperRecipeWhichIsThePlainLeastChi2) {
  const auto dir = testing::ScratchDir();
  std::vector<std::string> runs;
  for (int e = 10; e <= 80; e += 10) runs.push_back(PionRun(dir, e, 800, e, 4100 + e));
  const std::string features = Join(runs);
  const std::string paper_flags = std::string(SDHCAL_SOURCE_DIR) + "/configs/calib_paper.flags";
  double linearity[2] = {0, 0};
  for (int paper = 0; paper < 2; ++paper) {
    const std::string tag = paper ? "paper" : "default";
    const std::string extra = paper ? " --flagfile=" + paper_flags : "";
    for (const char* method : {"standard", "ht"}) {
      const testing::CliRun r = Sdhcal("calibrate --features=" + features + " --method=" +
                                       method + extra + " --output=" + (dir / (tag + "_" + method + ".json")).string());
      ASSERT_EQ(r.code, 0) << r.output;
    }
    const testing::CliRun r =
        Sdhcal("report --features=" + features + " --standard=" +
               (dir / (tag + "_standard.json")).string() + " --ht=" +
               (dir / (tag + "_ht.json")).string() + " --bootstrap=0 --systematics=false" +
               " --output_dir=" + (dir / tag).string());
    ASSERT_EQ(r.code, 0) << r.output;
    linearity[paper] = MeanAbsLinearity(ReadText(dir / tag / "summary.csv"));
  }
  // Here (800 events per energy, seeds 4110 … 4180): mean |linearity| 1.79 % with the
  // defaults, 2.66 % with the paper's recipe. A scan of four seed sets (offsets 4100, 5100,
  // 6100, 7100; 2026-12-24, the simulation's default model) gave 1.02-1.79 % (mean 1.27 %)
  // against 2.41-2.69 %, ratios 0.38-0.67: the bounds sit above the largest of them.
  EXPECT_LT(linearity[0], 0.02);
  EXPECT_LT(linearity[0], 0.75 * linearity[1]);

  // The paper's recipe, recorded as such, with the closed-form least-squares solution.
  const nlohmann::json j =
      nlohmann::json::parse(ReadText(dir / "paper_standard.json"));
  EXPECT_EQ(j["fit"]["loss"], "none");
  EXPECT_EQ(j["fit"]["objective"], "regression");
  EXPECT_TRUE(j["linearity_correction"].is_null());
  const calib::FeatureTable table = calib::ReadFeatureTable(runs);
  const calib::CalibConfig paper = calib::CalibConfig::Paper();
  const std::vector<double> closed =
      calib::SolveClosedForm(calib::SelectTraining(table, paper), paper.model, paper.n_scale);
  const auto names = calib::ParameterNames(paper.model);
  for (size_t k = 0; k < names.size(); ++k) {
    const double v = j["parameters"][names[k]]["value"];
    EXPECT_NEAR(v, closed[k], 1e-6 * (std::abs(closed[k]) + 1e-3)) << names[k];
  }
  // The defaults are recorded too: Huber loss and the cubic correction.
  const nlohmann::json d = nlohmann::json::parse(ReadText(dir / "default_standard.json"));
  EXPECT_EQ(d["fit"]["loss"], "huber");
  EXPECT_EQ(d["linearity_correction"]["degree"], 3);
}

}  // namespace
}  // namespace sdhcal
