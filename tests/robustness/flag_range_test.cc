// Issue 16, classes 1 and 2: numeric flags outside their documented range (NaN, ±inf,
// negative, zero, huge) are refused by the config's Validate() with one line naming the flag
// and the range; none of them crashes `simulate` or changes results by overflow.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "tests/robustness/robust_files.h"

namespace sdhcal::robust {
namespace {

using testing::ListDir;

struct FlagCase {
  std::string name;
  std::string args;  ///< "{d}" is the scratch folder holding in.h5 (3 small events)
  std::string flag;  ///< expected in the message, e.g. "--beam_x"
};

void PrintTo(const FlagCase& c, std::ostream* os) { *os << c.name; }

const std::string kSim = "simulate --events=2 --output={d}/s.csv ";
const std::string kReco = "reco --input={d}/in.h5 --features={d}/f.csv --tracks={d}/t.csv ";
const std::string kEff = "effmap --input={d}/in.h5 --output_dir={d}/eff ";
const std::string kReport =
    "report --features={d}/f.csv --standard={d}/s.json --ht={d}/h.json --output_dir={d}/r ";

std::vector<FlagCase> Cases() {
  return {
      // simulate: values that reached the digitiser's pad indices or ran for ever
      {"SimBeamXNaN", kSim + "--beam_x=nan", "--beam_x"},
      {"SimBeamYInf", kSim + "--beam_y=inf", "--beam_y"},
      {"SimBeamXFarAway", kSim + "--beam_x=1e300", "--beam_x"},
      {"SimBeamSigmaInf", kSim + "--beam_sigma=inf", "--beam_sigma"},
      {"SimChargeInf", kSim + "--charge_mean_pc=inf", "--charge_mean_pc"},
      {"SimChargeNaN", kSim + "--charge_mean_pc=nan", "--charge_mean_pc"},
      {"SimNoiseHuge", kSim + "--noise_hits=1e12", "--noise_hits"},
      {"SimEnergyNaN", kSim + "--energy=nan", "--energy"},
      {"SimEnergyHuge", kSim + "--energy=1e9", "--energy"},
      {"SimPhiInf", kSim + "--beam_phi_deg=-inf", "--beam_phi_deg"},
      {"SimPolyaZero", kSim + "--polya_shape=0", "--polya_shape"},
      {"SimPtScaleInf", kSim + "--pt_scale=inf", "--pt_scale"},
      {"SimThreadsNegative", kSim + "--threads=-3", "--threads"},
      // reco: integer overflow and infinite bins
      {"RecoGrowMarginHuge", kReco + "--ht_grow_layer_margin=2147483647", "--ht_grow_layer_margin"},
      {"RecoCollectRhoHuge", kReco + "--ht_collect_rho_bins=2147483647", "--ht_collect_rho_bins"},
      {"RecoRhoBinInf", kReco + "--ht_rho_bin_cm=inf", "--ht_rho_bin_cm"},
      {"RecoIsolationNaN", kReco + "--ht_isolation_half_window_cm=nan",
       "--ht_isolation_half_window_cm"},
      {"RecoChi2Negative", kReco + "--ht_quality_max_chi2ndf=-1", "--ht_quality_max_chi2ndf"},
      {"RecoCleanLayersHuge", kReco + "--ht_clean_layers=1000000", "--ht_clean_layers"},
      {"RecoAngleInf", kReco + "--ht_incoming_max_angle_deg=inf", "--ht_incoming_max_angle_deg"},
      {"RecoDenseHitsNegative", kReco + "--ht_isolation_dense_hits=-1", "--ht_isolation_dense_hits"},
      {"RecoThreadsNegative", kReco + "--threads=-3", "--threads"},
      {"RecoThreadsHuge", kReco + "--threads=100000", "--threads"},
      // effmap
      {"EffRadiusInf", kEff + "--eff_radius_cm=inf", "--eff_radius_cm"},
      {"EffBusyRadiusNaN", kEff + "--eff_busy_radius_cm=nan", "--eff_busy_radius_cm"},
      {"EffBusyHitsNegative", kEff + "--eff_busy_max_hits=-1", "--eff_busy_max_hits"},
      {"EffMinLayersHuge", kEff + "--eff_min_layers_each_side=100000", "--eff_min_layers_each_side"},
      // display: only -1 means "the first event"
      {"DisplayEventNegative", "display --input={d}/in.h5 --output={d}/d.svg --event=-7",
       "--event"},
      // report: checked by ReportConfig::Validate before any file is read
      {"ReportWindowZero", kReport + "--fit_window_sigmas=0", "--fit_window_sigmas"},
      {"ReportWindowNan", kReport + "--fit_window_sigmas=nan", "--fit_window_sigmas"},
      {"ReportBootstrapNegative", kReport + "--bootstrap=-1", "--bootstrap"},
      {"ReportBootstrapHuge", kReport + "--bootstrap=100000000", "--bootstrap"},
  };
}

class FlagRangeTest : public ::testing::TestWithParam<FlagCase> {};

TEST_P(FlagRangeTest, RefusedWithTheFlagAndItsRange) {
  const FlagCase& c = GetParam();
  const fs::path dir = testing::ScratchDir();
  WriteHits(dir / "in.h5", SmallEvents(3));
  const std::vector<std::string> inputs = ListDir(dir);
  std::string args = c.args;
  for (size_t p; (p = args.find("{d}")) != std::string::npos;) args.replace(p, 3, dir.string());
  const RunResult r = RunSdhcal(args, 30);
  EXPECT_NE(r.status, 0) << r.output;
  EXPECT_LT(r.status, 124) << "killed or crashed (status " << r.status << "): " << r.output;
  EXPECT_FALSE(LooksLikeACrash(r.output)) << r.output;
  EXPECT_NE(r.output.find(c.flag), std::string::npos) << r.output;
  EXPECT_TRUE(r.output.find("must be") != std::string::npos) << r.output;
  // One line.
  EXPECT_LE(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  EXPECT_EQ(ListDir(dir), inputs) << "an output (or a temporary file) was left behind";
  if (!HasFailure()) fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Flags, FlagRangeTest, ::testing::ValuesIn(Cases()),
                         [](const auto& info) { return info.param.name; });

}  // namespace
}  // namespace sdhcal::robust
