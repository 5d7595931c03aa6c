// Issue 16, class 9: inputs that used to be accepted silently although they lose meaning are
// refused (duplicate events) or warned about (a one-energy calibration).
#include <gtest/gtest.h>

#include <string>

#include "tests/robustness/robust_files.h"

namespace sdhcal::robust {
namespace {

using testing::ListDir;
using testing::ReadText;
using testing::WriteText;

// A features file of `events` simulated π− at `energy` GeV (run `run`).
fs::path Features(const fs::path& dir, int energy, int run, int events = 60) {
  const std::string tag = std::to_string(energy) + "_" + std::to_string(run);
  const fs::path hits = dir / ("h" + tag + ".h5"), features = dir / ("f" + tag + ".csv");
  RunResult r = RunSdhcal("simulate --events=" + std::to_string(events) + " --energy=" +
                          std::to_string(energy) + " --run=" + std::to_string(run) +
                          " --output=" + hits.string());
  EXPECT_EQ(r.status, 0) << r.output;
  r = RunSdhcal("reco --input=" + hits.string() + " --features=" + features.string());
  EXPECT_EQ(r.status, 0) << r.output;
  fs::remove(hits);
  return features;
}

// The data rows of a features CSV (everything after the header line).
std::string Rows(const fs::path& f) {
  const std::string text = ReadText(f);
  return text.substr(text.find('\n') + 1);
}

TEST(SilentAcceptanceTest, DuplicateEventsAreRefused) {
  const fs::path dir = testing::ScratchDir();
  const fs::path a = Features(dir, 20, 7);
  const std::string text = ReadText(a);
  // 1. A row repeated inside one file; 2. a copy of a file under another name (a different
  // file, so not caught as a repeated input); 3. two files concatenated into one.
  WriteText(dir / "repeated.csv", text + Rows(a).substr(0, Rows(a).find('\n') + 1));
  WriteText(dir / "copy.csv", text);
  WriteText(dir / "both.csv", text + Rows(a));
  const std::string inputs[] = {(dir / "repeated.csv").string(),
                                a.string() + "," + (dir / "copy.csv").string(),
                                (dir / "both.csv").string()};
  const auto before = ListDir(dir);
  for (const std::string& features : inputs) {
    const RunResult r = RunSdhcal("calibrate --features=" + features +
                                  " --linearity_degree=0 --output=" + (dir / "c.json").string());
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_NE(r.output.find("duplicate event (run 7, event"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("data row"), std::string::npos) << r.output;
    EXPECT_EQ(ListDir(dir), before);
  }
  if (!HasFailure()) fs::remove_all(dir);
}

TEST(SilentAcceptanceTest, OneEnergyCalibrationIsWarnedAbout) {
  const fs::path dir = testing::ScratchDir();
  const fs::path a = Features(dir, 20, 7, 200);
  const RunResult r = RunSdhcal("calibrate --features=" + a.string() +
                                " --linearity_degree=0 --output=" + (dir / "c.json").string());
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("single beam energy (20 GeV)"), std::string::npos) << r.output;
  // Two energies: no warning.
  const fs::path b = Features(dir, 40, 8, 200);
  const RunResult two = RunSdhcal("calibrate --features=" + a.string() + "," + b.string() +
                                  " --linearity_degree=0 --output=" + (dir / "c2.json").string());
  EXPECT_EQ(two.status, 0) << two.output;
  EXPECT_EQ(two.output.find("single beam energy"), std::string::npos) << two.output;
  if (!HasFailure()) fs::remove_all(dir);
}

TEST(SilentAcceptanceTest, HeaderOnlyTruthIsRefused) {
  const fs::path dir = testing::ScratchDir();
  const fs::path hits = dir / "hits.h5", truth = dir / "truth.csv";
  RunResult r = RunSdhcal("simulate --events=20 --output=" + hits.string() +
                          " --truth=" + truth.string());
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string text = ReadText(truth);
  WriteText(dir / "header_only.csv", text.substr(0, text.find('\n') + 1));
  const auto before = ListDir(dir);
  r = RunSdhcal("evaluate --input=" + hits.string() + " --truth=" +
                (dir / "header_only.csv").string() + " --output=" + (dir / "e.json").string());
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("header_only.csv: holds no truth segment"), std::string::npos)
      << r.output;
  EXPECT_EQ(ListDir(dir), before);
  if (!HasFailure()) fs::remove_all(dir);
}

}  // namespace
}  // namespace sdhcal::robust
