// The `sdhcal` dispatcher: help, unknown commands and flags, flagfiles.
#include <gtest/gtest.h>

#include "tests/test_files.h"

namespace sdhcal {
namespace {

using sdhcal::testing::RunCommand;

std::string Sdhcal(const std::string& args, int* rc) {
  std::string out;
  *rc = RunCommand(sdhcal::testing::SdhcalCommand(args), &out);
  return out;
}

TEST(CliTest, HelpListsCommands) {
  int rc = -1;
  const std::string out = Sdhcal("help", &rc);
  EXPECT_EQ(rc, 0);
  EXPECT_NE(out.find("convert"), std::string::npos);
  EXPECT_NE(out.find("help"), std::string::npos);
}

TEST(CliTest, HelpOfACommandShowsItsFlags) {
  int rc = -1;
  const std::string a = Sdhcal("help convert", &rc);
  EXPECT_EQ(rc, 0);
  EXPECT_NE(a.find("--input"), std::string::npos);
  EXPECT_NE(a.find("--pad_pitch_cm (double, default \"1.0408\")"), std::string::npos) << a;
  const std::string b = Sdhcal("convert --help", &rc);
  EXPECT_EQ(rc, 0);
  EXPECT_EQ(a, b);
}

TEST(CliTest, UnknownCommandFails) {
  int rc = 0;
  const std::string out = Sdhcal("frobnicate", &rc);
  EXPECT_NE(rc, 0);
  EXPECT_NE(out.find("unknown command 'frobnicate'"), std::string::npos) << out;
}

TEST(CliTest, UnknownFlagFails) {
  int rc = 0;
  std::string out = Sdhcal("convert --nonsense=3", &rc);
  EXPECT_NE(rc, 0);
  EXPECT_NE(out.find("unknown flag --nonsense"), std::string::npos) << out;
  out = Sdhcal("convert stray", &rc);
  EXPECT_NE(rc, 0);
  EXPECT_NE(out.find("unexpected argument 'stray'"), std::string::npos) << out;
}

TEST(CliTest, MissingInputIsAClearError) {
  int rc = 0;
  std::string out = Sdhcal("convert --output=/tmp/never.csv", &rc);
  EXPECT_EQ(rc, 1);
  EXPECT_NE(out.find("--input is required"), std::string::npos) << out;
  out = Sdhcal("convert --input=/nonexistent/x.csv --output=/tmp/never.csv", &rc);
  EXPECT_EQ(rc, 1);
  EXPECT_NE(out.find("/nonexistent/x.csv: cannot open"), std::string::npos) << out;
}

TEST(CliTest, GeometryFlagfileIsAccepted) {
  const auto dir = sdhcal::testing::ScratchDir();
  sdhcal::testing::WriteText(dir / "a.csv", "event,i,j,k,threshold\n0,1,2,3,1\n");
  int rc = -1;
  const std::string out =
      Sdhcal("convert --flagfile=" + std::string(SDHCAL_SOURCE_DIR) +
                 "/configs/sdhcal2012.flags --input=" + (dir / "a.csv").string() +
                 " --output=" + (dir / "b.h5").string(),
             &rc);
  EXPECT_EQ(rc, 0) << out;
  // A smaller geometry makes the same file invalid: the flags reach the reader.
  Sdhcal("convert --layers=3 --input=" + (dir / "a.csv").string() +
             " --output=" + (dir / "c.h5").string(),
         &rc);
  EXPECT_NE(rc, 0);
}

}  // namespace
}  // namespace sdhcal
