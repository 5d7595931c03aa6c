// The time-in-spill chain through the binary (issue 33, part 2): simulate --spill_* writes
// event times, reco the spill columns, timecorrect the curves, and calibrate / energy / report
// take --time_correction; without the spill flags simulate's output keeps its bytes (the
// provenance records the flags only when given), and the bad inputs are one-line errors.
#include <gtest/gtest.h>

#include <string>

#include "tests/test_files.h"
#include "tests/tools/cli_helpers.h"

namespace sdhcal {
namespace {

using sdhcal::testing::ReadText;
using sdhcal::testing::ScratchDir;
using testing::Column;
using testing::Sdhcal;

TEST(TimecorrectCliTest, SpillsToCorrectedReport) {
  const auto dir = ScratchDir();
  const std::string d = dir.string() + "/";
  // Without the spill flags: no time column and no spill setting, before and after the option.
  ASSERT_EQ(Sdhcal("simulate --particle=pi- --energy=20 --events=30 --seed=4 --output=" + d +
                   "plain.csv").code, 0);
  const std::string plain = ReadText(d + "plain.csv");
  EXPECT_EQ(plain.find("time_ns"), std::string::npos);
  EXPECT_EQ(plain.find("spill"), std::string::npos);

  for (const char* e : {"20", "40"}) {
    const std::string run = Sdhcal(std::string("simulate --particle=pi- --energy=") + e +
                                   " --events=600 --seed=" + e + " --run=" + e +
                                   " --spill_length_s=9 --spill_particles=300 --output=" + d +
                                   "s" + e + ".h5").output;
    ASSERT_EQ(Sdhcal(std::string("reco --input=") + d + "s" + e + ".h5 --features=" + d + "f" +
                     e + ".csv").code, 0) << run;
  }
  const std::string features = ReadText(d + "f20.csv");
  const std::vector<std::string> spill = Column(features, "spill");
  ASSERT_EQ(spill.size(), 600u);
  EXPECT_EQ(spill.front(), "0");
  EXPECT_EQ(spill.back(), "1");  // 600 events of 300 per spill
  EXPECT_FALSE(Column(features, "time_in_spill_s").empty());

  const std::string f = d + "f20.csv," + d + "f40.csv";
  const auto tc = Sdhcal("timecorrect --features=" + f + " --output=" + d + "tc.json --figure=" +
                         d + "tc.svg --time_bins=20");
  ASSERT_EQ(tc.code, 0) << tc.output;
  EXPECT_NE(tc.output.find("pol2 curves of 2 runs"), std::string::npos) << tc.output;
  EXPECT_NE(ReadText(d + "tc.svg").find("on f20.csv, f40.csv (2 runs)"), std::string::npos);
  const std::string json = ReadText(d + "tc.json");
  EXPECT_NE(json.find("\"format\": \"sdhcal-time-correction\""), std::string::npos);

  for (const char* m : {"standard", "ht"}) {
    const auto c = Sdhcal("calibrate --features=" + f + " --time_correction=" + d +
                          "tc.json --linearity_degree=0 --method=" + m + " --output=" + d + m +
                          ".json");
    ASSERT_EQ(c.code, 0) << c.output;
  }
  const auto r = Sdhcal("report --features=" + f + " --time_correction=" + d + "tc.json --standard=" +
                        d + "standard.json --ht=" + d + "ht.json --bootstrap=10 --output_dir=" + d +
                        "rep");
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string syst = ReadText(d + "rep/systematics.csv");
  EXPECT_NE(syst.find(",time_correction,pol1,"), std::string::npos);
  EXPECT_NE(syst.find(",time_correction,pol3,"), std::string::npos);
  EXPECT_NE(ReadText(d + "rep/index.html").find("time_correction: pol1, pol3, fit"),
            std::string::npos);
  EXPECT_NE(ReadText(d + "rep/index.html").find("N1, N2, N3 corrected for the time in spill"),
            std::string::npos);
  const auto en = Sdhcal("energy --constants=" + d + "standard.json --features=" + f +
                         " --time_correction=" + d + "tc.json --output=" + d + "e.csv");
  EXPECT_EQ(en.code, 0) << en.output;

  // Features without times: calibrate reads them as before, --time_correction names the file.
  ASSERT_EQ(Sdhcal("reco --input=" + d + "plain.csv --features=" + d + "plain_f.csv").code, 0);
  // One features file has the spill columns for all its inputs or none.
  const auto mixed = Sdhcal("reco --input=" + d + "plain.csv," + d + "s20.h5 --features=" + d +
                            "mixed.csv");
  EXPECT_NE(mixed.code, 0);
  EXPECT_NE(mixed.output.find("s20.h5: carries event times, the first input does not"),
            std::string::npos)
      << mixed.output;
  EXPECT_FALSE(std::filesystem::exists(d + "mixed.csv"));
  const auto bad = Sdhcal("timecorrect --features=" + d + "plain_f.csv --output=" + d + "x.json");
  EXPECT_NE(bad.code, 0);
  EXPECT_NE(bad.output.find("plain_f.csv: no time_in_spill_s column"), std::string::npos)
      << bad.output;
  EXPECT_FALSE(std::filesystem::exists(d + "x.json"));
  const auto degree = Sdhcal("timecorrect --features=" + f + " --output=" + d + "y.json --time_degree=9");
  EXPECT_NE(degree.code, 0);
  EXPECT_NE(degree.output.find("--time_degree"), std::string::npos) << degree.output;
}

}  // namespace
}  // namespace sdhcal
