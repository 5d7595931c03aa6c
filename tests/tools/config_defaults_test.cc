// One source per setting: the config structs hold the defaults, the flags take them
// (tools/*_flags.cc), and this test fails when configs/*.flags or the README's table "The
// paper's numbers and their flags" say something else.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "core/geometry.h"
#include "reco/layer_efficiency.h"
#include "reco/reco_config.h"
#include "analysis/energy_report.h"
#include "calib/calibrator.h"

namespace sdhcal {
namespace {

using Values = std::vector<double>;

// Every flag a flagfile or the README table may set, with its struct default (the
// reconstruction's from `r`: the defaults, or the paper's recipe).
std::map<std::string, Values> StructDefaults(const RecoConfig& r = RecoConfig()) {
  const Geometry g;
  const EfficiencyConfig e;
  const report::ReportConfig rep;
  const double deg = 180 / std::numbers::pi;
  return {
      {"layers", {double(g.n_layers)}},
      {"layer_pitch_cm", {g.layer_pitch_cm}},
      {"pads_x", {double(g.n_pads_x)}},
      {"pads_y", {double(g.n_pads_y)}},
      {"pad_pitch_cm", {g.pad_pitch_cm}},
      {"asic_pads", {double(g.asic_pads)}},
      {"absorber_cm", {g.absorber_cm}},
      {"lambda_i_cm", {g.lambda_i_cm}},
      {"x0_cm", {g.x0_cm}},
      {"thresholds_pc", {g.thresholds_pc[0], g.thresholds_pc[1], g.thresholds_pc[2]}},
      {"ht_max_cluster_hits", {double(r.isolation.max_hits)}},
      {"ht_isolation_half_window_cm", {r.isolation.half_window_cm}},
      {"ht_isolation_max_neighbours", {double(r.isolation.max_neighbours)}},
      {"ht_isolation_dense_hits", {double(r.isolation.dense_neighbour_hits)}},
      {"ht_theta_bins", {double(r.hough.n_theta)}},
      {"ht_rho_bin_cm", {r.hough.rho_bin_cm}},
      {"ht_rho_min_cm", {r.hough.rho_min_cm}},
      {"ht_rho_max_cm", {r.hough.rho_max_cm}},
      {"ht_min_votes", {double(r.hough.min_votes)}},
      {"ht_collect_rho_bins", {double(r.hough.collect_rho_bins)}},
      {"ht_in_layer_veto", {double(r.hough.in_layer_veto)}},
      {"ht_clean_layers", {double(r.cleaning.layer_window)}},
      {"ht_clean_min_neighbours", {double(r.cleaning.min_neighbours)}},
      {"ht_clean_same_layer", {double(r.cleaning.count_same_layer)}},
      {"ht_min_clusters", {double(r.cleaning.min_clusters)}},
      {"ht_split", {double(r.split.enabled)}},
      {"ht_split_max_gap_layers", {double(r.split.max_gap_layers)}},
      {"ht_split_activity_cm", {r.split.activity_radius_cm}},
      {"ht_grow", {double(r.growth.enabled)}},
      {"ht_grow_max_cluster_hits", {double(r.growth.max_cluster_hits)}},
      {"ht_grow_distance_cm", {r.growth.max_distance_cm}},
      {"ht_grow_layer_margin", {double(r.growth.layer_margin)}},
      {"ht_grow_max_iterations", {double(r.growth.max_iterations)}},
      {"ht_trim_distance_cm", {r.trim.max_distance_cm}},
      {"ht_trim_end_max_hits", {double(r.trim.end_max_hits)}},
      {"ht_trim_end_clusters", {double(r.trim.end_max_clusters)}},
      {"ht_quality_max_chi2ndf", {r.fit.max_chi2ndf}},
      {"ht_incoming_fit_layers", {double(r.observables.incoming_fit_layers)}},
      {"ht_incoming_max_first_layer", {double(r.observables.incoming_max_first_layer)}},
      {"ht_incoming_max_angle_deg", {r.observables.incoming_max_angle_rad * deg}},
      {"ht_shower_start_min_hits", {double(r.observables.shower_start_min_hits)}},
      {"ht_shower_start_layers", {double(r.observables.shower_start_layers)}},
      {"eff_radius_cm", {e.search_radius_cm}},
      {"fit_window_sigmas", {rep.two_step.window_sigmas}},
  };
}

// "0.114,5,15" -> {0.114, 5, 15}; "true"/"false" -> 1/0.
Values ParseValues(const std::string& text) {
  if (text == "true") return {1};
  if (text == "false") return {0};
  Values out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    size_t used = 0;
    out.push_back(std::stod(item, &used));
    EXPECT_EQ(used, item.size()) << "not a number: '" << item << "' in '" << text << "'";
  }
  return out;
}

// Checks one "--name=value" setting found at `where` against the struct defaults.
void CheckSetting(const std::string& setting, const std::string& where,
                  const RecoConfig& reco = RecoConfig()) {
  ASSERT_EQ(setting.rfind("--", 0), 0u) << where << ": " << setting;
  const size_t eq = setting.find('=');
  ASSERT_NE(eq, std::string::npos) << where << ": " << setting << " has no value";
  const std::string name = setting.substr(2, eq - 2);
  const auto defaults = StructDefaults(reco);
  const auto it = defaults.find(name);
  ASSERT_NE(it, defaults.end()) << where << ": --" << name
                                << " is not known to this test; add its struct default";
  const Values got = ParseValues(setting.substr(eq + 1));
  ASSERT_EQ(got.size(), it->second.size()) << where << ": " << setting;
  for (size_t v = 0; v < got.size(); ++v) {
    EXPECT_NEAR(got[v], it->second[v], 1e-12 * (1 + std::abs(it->second[v])))
        << where << ": " << setting << " differs from the struct default";
  }
}

std::string Source(const std::string& rel) {
  return std::string(SDHCAL_SOURCE_DIR) + "/" + rel;
}

TEST(ConfigDefaults, FlagfilesMatchTheStructs) {
  int files = 0, settings = 0;
  for (const auto& entry : std::filesystem::directory_iterator(Source("configs"))) {
    if (entry.path().extension() != ".flags") continue;
    // A recipe that deviates from the defaults on purpose; tested against CalibConfig::Paper().
    if (entry.path().filename() == "calib_paper.flags") continue;
    ++files;
    std::ifstream in(entry.path());
    std::string line;
    int line_no = 0;
    while (std::getline(in, line)) {
      ++line_no;
      const size_t b = line.find_first_not_of(" \t\r");
      if (b == std::string::npos || line[b] == '#') continue;
      const size_t e = line.find_last_not_of(" \t\r");
      // configs/hough_paper.flags is the paper's recipe (RecoConfig::Paper()), not the
      // defaults (issue 32's finder, docs/RECO.md "The finder").
      const bool paper = entry.path().filename() == "hough_paper.flags";
      CheckSetting(line.substr(b, e + 1 - b),
                   entry.path().filename().string() + ":" + std::to_string(line_no),
                   paper ? RecoConfig::Paper() : RecoConfig());
      ++settings;
    }
  }
  EXPECT_GE(files, 2);
  EXPECT_GE(settings, 30);
}

// configs/calib_paper.flags and CalibConfig::Paper() are the same recipe, and it is not the
// defaults (which calibrate better: docs/CALIBRATION.md, "Choosing the defaults").
TEST(ConfigDefaults, CalibPaperFlagfileIsThePaperConfig) {
  std::ifstream in(Source("configs/calib_paper.flags"));
  ASSERT_TRUE(in);
  std::map<std::string, std::string> got;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    ASSERT_EQ(line.rfind("--", 0), 0u) << line;
    const size_t eq = line.find('=');
    ASSERT_NE(eq, std::string::npos) << line;
    got[line.substr(2, eq - 2)] = line.substr(eq + 1);
  }
  const calib::CalibConfig paper = calib::CalibConfig::Paper(), defaults;
  EXPECT_EQ(got, (std::map<std::string, std::string>{
                     {"objective", calib::ObjectiveName(paper.objective)},
                     {"loss", calib::LossName(paper.loss)},
                     {"linearity_degree", std::to_string(paper.linearity_degree)}}));
  EXPECT_NE(calib::LossName(defaults.loss), got["loss"]);
  EXPECT_NE(std::to_string(defaults.linearity_degree), got["linearity_degree"]);
}

TEST(ConfigDefaults, ReadmeTableMatchesTheStructs) {
  std::ifstream in(Source("README.md"));
  ASSERT_TRUE(in) << "cannot open README.md";
  std::string line;
  bool in_section = false;
  int settings = 0;
  while (std::getline(in, line)) {
    if (line.rfind("## ", 0) == 0) {
      in_section = line.find("The paper's numbers and their flags") != std::string::npos;
      continue;
    }
    if (!in_section || line.rfind("|", 0) != 0) continue;
    // Every `--name=value` in backticks in the table's flag column.
    for (size_t a = line.find("`--"); a != std::string::npos; a = line.find("`--", a + 1)) {
      const size_t b = line.find('`', a + 1);
      ASSERT_NE(b, std::string::npos) << "README.md: unclosed ` in: " << line;
      CheckSetting(line.substr(a + 1, b - a - 1), "README.md table", RecoConfig::Paper());
      ++settings;
      a = b;
    }
  }
  EXPECT_GE(settings, 10) << "README.md: the table \"The paper's numbers and their flags\" "
                             "was not found or lists no flag";
}

}  // namespace
}  // namespace sdhcal
