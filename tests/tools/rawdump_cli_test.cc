// Raw DAQ files through the command line: rawdump's counts of run 728753 (the issue's
// figures), convert and reco straight from the raw file, and a corrupt buffer refused with
// its one-line message or skipped and counted.
#include <gtest/gtest.h>

#include "tests/io/raw_daq_encoder.h"
#include "tests/tools/cli_helpers.h"

namespace sdhcal::testing {
namespace {

const std::string kRaw = std::string(SDHCAL_SHARED_DATA) + "/raw-daq/";
const std::string kRun728753 = kRaw + "SPS_2015_CMS_DHCAL_728753_I0_0_4readouts.slcio";
const std::string kGeometry2015 = "--raw_geometry=" + kRaw + "dif_geometry_2015-06-period1.csv";

bool Has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(RawdumpCli, Run728753Counts) {
  const CliRun r = Sdhcal("rawdump --input=" + kRun728753 + " " + kGeometry2015);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(Has(r.output, "  readouts             4\n")) << r.output;
  EXPECT_TRUE(Has(r.output, "  DIF buffers          28\n")) << r.output;
  EXPECT_TRUE(Has(r.output, "  frames               7534\n")) << r.output;
  EXPECT_TRUE(Has(r.output, "  hits                 11357 (threshold 1: 6367, 2: 3012, 3: 1978)"))
      << r.output;
  EXPECT_TRUE(Has(r.output, "(DIF 3)")) << r.output;
}

TEST(RawdumpCli, ConvertAndRecoReadRawFiles) {
  const auto dir = ScratchDir();
  const std::string h5 = (dir / "run.h5").string();
  CliRun r = Sdhcal("convert --input=" + kRun728753 + " " + kGeometry2015 + " --output=" + h5);
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string from_h5 = (dir / "from_h5.csv").string();
  const std::string from_raw = (dir / "from_raw.csv").string();
  r = Sdhcal("reco --threads=2 --input=" + h5 + " --features=" + from_h5);
  ASSERT_EQ(r.code, 0) << r.output;
  r = Sdhcal("reco --threads=2 --input=" + kRun728753 + " " + kGeometry2015 +
             " --features=" + from_raw);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(Column(ReadText(from_h5), "nhit"), Column(ReadText(from_raw), "nhit"));
  EXPECT_FALSE(Column(ReadText(from_raw), "nhit").empty());
}

TEST(RawdumpCli, WithoutRawGeometryTheErrorSaysHow) {
  const auto dir = ScratchDir();
  const CliRun r = Sdhcal("convert --input=" + kRun728753 + " --output=" + (dir / "x.h5").string());
  EXPECT_NE(r.code, 0);
  EXPECT_TRUE(Has(r.output, "read it with --raw_geometry=")) << r.output;
  EXPECT_TRUE(ListDir(dir).empty());
}

TEST(RawdumpCli, CorruptDifRefusedOrSkipped) {
  const auto dir = ScratchDir();
  const std::string geometry = WriteTestGeometry(dir);
  std::vector<uint8_t> bad = EncodeDif(raw::DaqLayout::kDimDaq, 11, 5000, {{1, 0, 2, 4000}});
  bad[49] = 49;  // ASIC id out of range
  const std::string file = (dir / "run.slcio").string();
  WriteRawSlcio(
      file, 150,
      {EncodedReadout{0, {EncodeDif(raw::DaqLayout::kDimDaq, 10, 5000, {{1, 0, 1, 4000}}), bad}}});
  const std::string out = (dir / "out.h5").string();
  CliRun r = Sdhcal("convert --input=" + file + " --raw_geometry=" + geometry + " --output=" + out);
  EXPECT_NE(r.code, 0);
  EXPECT_TRUE(Has(r.output, file + ": readout 0, DIF 11, byte 49: ASIC id 49 outside 1-48 "
                                   "(corrupt frame)\n"))
      << r.output;
  EXPECT_FALSE(std::filesystem::exists(out));
  r = Sdhcal("rawdump --input=" + file + " --raw_geometry=" + geometry + " --skip_corrupt_dif");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(Has(r.output, "  corrupt, skipped     1; first: " + file + ": readout 0, DIF 11"))
      << r.output;
}

}  // namespace
}  // namespace sdhcal::testing
