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
  // Issue 33: Trivent's rules by default, 184 events of 2744 hits; the peak builder's 196.
  EXPECT_TRUE(Has(r.output, "  events built         184 (trivent: timeWin 2, noiseCut 3, "
                            "LayerCut 3, TriggerTime 0)\n"))
      << r.output;
  EXPECT_TRUE(Has(r.output, "  hits as built        2744 ")) << r.output;
  const CliRun peak =
      Sdhcal("rawdump --input=" + kRun728753 + " " + kGeometry2015 + " --raw_builder=peak");
  ASSERT_EQ(peak.code, 0) << peak.output;
  EXPECT_TRUE(Has(peak.output, "  events built         196 (peak: ")) << peak.output;
  EXPECT_TRUE(Has(peak.output, "  hits in events       2855 ")) << peak.output;
  const CliRun bad = Sdhcal("rawdump --input=" + kRun728753 + " " + kGeometry2015 +
                            " --raw_builder=marlin");
  EXPECT_NE(bad.code, 0);
  EXPECT_TRUE(Has(bad.output, "--raw_builder='marlin': expected trivent or peak")) << bad.output;
}

// Issue 33: run 726353's table has 55 plates; reco and effmap need no geometry flag beyond
// --raw_geometry (the layers and the Hough rho axis follow from the table).
TEST(RawdumpCli, Run726353NeedsNoGeometryFlags) {
  const auto dir = ScratchDir();
  const std::string run = "--input=" + kRaw + "SPS_Dec2014_DHCAL_726353_I0_0_1event.slcio" +
                          " --raw_geometry=" + kRaw + "dif_geometry_2014-12.csv";
  CliRun r = Sdhcal("reco --threads=2 " + run + " --features=" + (dir / "f.csv").string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(Has(r.output, "sdhcal reco: 1461 events read = 1461 reconstructed + 0 skipped; "
                            "6 tracks"))
      << r.output;
  r = Sdhcal("effmap --threads=2 " + run + " --output_dir=" + (dir / "maps").string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(Has(r.output, "sdhcal effmap: 1461 events, 6 HT tracks, 4 of high quality")) << r.output;
  // An explicit flag still wins: 48 layers put plates 49-55 outside the geometry.
  r = Sdhcal("convert --layers=48 " + run + " --output=" + (dir / "x.h5").string());
  EXPECT_NE(r.code, 0);
  EXPECT_TRUE(Has(r.output, "is outside the geometry")) << r.output;
}

// A raw run whose only buffers are skipped is an error (it gave an empty file and status 0),
// and convert says how many buffers it skipped.
TEST(RawdumpCli, ConvertReportsSkippedBuffersAndRefusesARunWithoutEvents) {
  const auto dir = ScratchDir();
  const std::string geometry = WriteTestGeometry(dir);
  std::vector<uint8_t> bad = EncodeDif(raw::DaqLayout::kDimDaq, 11, 5000, {{1, 0, 2, 4000}});
  bad[60] ^= 1;  // CRC mismatch
  const std::string file = (dir / "run.slcio").string();
  const std::vector<uint8_t> noise = EncodeDif(raw::DaqLayout::kDimDaq, 12, 5000, {{2, 0, 1, 4900}});
  WriteRawSlcio(file, 150,
                {EncodedReadout{0,
                                {EncodeDif(raw::DaqLayout::kDimDaq, 10, 5000,
                                           {{1, 0, 1, 4000}, {1, 1, 1, 4000}, {1, 2, 1, 3990}}),
                                 bad, noise}}});
  const std::string out = (dir / "out.h5").string();
  CliRun r = Sdhcal("convert --input=" + file + " --raw_geometry=" + geometry +
                    " --skip_corrupt_dif --output=" + out);
  EXPECT_NE(r.code, 0);
  EXPECT_TRUE(Has(r.output, file + ": no event built from its 1 readouts (3 DIF buffers, 1 corrupt "
                                   "and skipped"))
      << r.output;
  EXPECT_FALSE(std::filesystem::exists(out));
  // With DIF 11 intact the readout has its event, and convert reports 0 skipped.
  WriteRawSlcio(file, 150,
                {EncodedReadout{0,
                                {EncodeDif(raw::DaqLayout::kDimDaq, 10, 5000, {{1, 0, 1, 4000}}),
                                 EncodeDif(raw::DaqLayout::kDimDaq, 11, 5000, {{1, 0, 1, 4000}}),
                                 EncodeDif(raw::DaqLayout::kDimDaq, 12, 5000,
                                           {{1, 0, 1, 4000}, {2, 0, 1, 4900}}),
                                 bad}}});
  r = Sdhcal("convert --input=" + file + " --raw_geometry=" + geometry +
             " --skip_corrupt_dif --output=" + out);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(Has(r.output, "sdhcal convert: 1 corrupt DIF buffers skipped (--skip_corrupt_dif); "
                            "first: " + file + ": readout 0, DIF 11, byte 71: CRC 0x"))
      << r.output;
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

// The noise map of run 728753 as a mask: rawdump writes it, convert and reco drop and count
// the masked hits, effmap takes it.
TEST(RawdumpCli, NoiseMapIsAMask) {
  const auto dir = ScratchDir();
  const std::string mask = (dir / "mask.csv").string();
  CliRun r = Sdhcal("rawdump --input=" + kRun728753 + " " + kGeometry2015 + " --noise_map=" + mask);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(Has(r.output, "  noise                8493 hits outside events over 0.008923 s "
                            "of readouts; 250 pads above 1000 Hz, 14 ASICs above 20000 Hz\n"))
      << r.output;
  const std::string text = ReadText(mask);
  EXPECT_TRUE(Has(text, "# sdhcal_command=rawdump\n")) << text;
  EXPECT_TRUE(Has(text, "\nkind,k,i,j,asic,hits,rate_hz\n")) << text;
  size_t pads = 0, asics = 0;
  for (size_t p = text.find("\npad,"); p != std::string::npos; p = text.find("\npad,", p + 1)) ++pads;
  for (size_t p = text.find("\nasic,"); p != std::string::npos; p = text.find("\nasic,", p + 1)) {
    ++asics;
  }
  EXPECT_EQ(pads, 250u);
  EXPECT_EQ(asics, 14u);
  r = Sdhcal("convert --input=" + kRun728753 + " " + kGeometry2015 + " --mask=" + mask +
             " --output=" + (dir / "masked.h5").string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(Has(r.output, "hits on masked pads or ASICs dropped (--mask)")) << r.output;
  r = Sdhcal("reco --threads=2 --input=" + kRun728753 + " " + kGeometry2015 + " --mask=" + mask +
             " --features=" + (dir / "f.csv").string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(Has(r.output, "hits on masked pads or ASICs dropped (--mask)")) << r.output;
  r = Sdhcal("effmap --threads=2 --input=" + kRun728753 + " " + kGeometry2015 + " --mask=" + mask +
             " --output_dir=" + (dir / "maps").string());
  EXPECT_EQ(r.code, 0) << r.output;
}

}  // namespace
}  // namespace sdhcal::testing
