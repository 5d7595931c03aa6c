// `sdhcal simulate` end to end: byte-identical output for any --threads, both formats, truth,
// and errors for bad settings.
#include <gtest/gtest.h>

#include <string>

#include "io/hit_io.h"
#include "io/truth_csv.h"
#include "tests/test_files.h"

namespace sdhcal {
namespace {

std::string Simulate(const std::string& args) {
  std::string out;
  const int rc = testing::RunCommand(std::string(SDHCAL_BINARY) + " simulate " + args, &out);
  EXPECT_EQ(rc, 0) << out;
  return out;
}

TEST(SimulateCliTest, OutputDoesNotDependOnThreads) {
  const auto dir = testing::ScratchDir();
  const std::string common =
      " --particle=pi- --energy=30 --events=700 --seed=5 --dead_asics=3:70 "
      "--layer_efficiency=10:0.8";
  for (int t : {1, 2, 3}) {
    const std::string n = std::to_string(t);
    Simulate(common + " --threads=" + n + " --output=" + (dir / ("h" + n + ".csv")).string() +
             " --truth=" + (dir / ("t" + n + ".csv")).string());
  }
  const std::string h1 = testing::ReadText(dir / "h1.csv");
  const std::string t1 = testing::ReadText(dir / "t1.csv");
  EXPECT_GT(h1.size(), 100000u);
  for (const char* n : {"2", "3"}) {
    EXPECT_EQ(h1, testing::ReadText(dir / (std::string("h") + n + ".csv"))) << n << " threads";
    EXPECT_EQ(t1, testing::ReadText(dir / (std::string("t") + n + ".csv"))) << n << " threads";
  }
  EXPECT_NE(h1.find("# dead_asics=3:70"), std::string::npos);
  EXPECT_NE(h1.find("event,i,j,k,threshold,segment"), std::string::npos);
}

TEST(SimulateCliTest, AllParticlesToBothFormatsWithTruth) {
  const auto dir = testing::ScratchDir();
  const Geometry g;
  for (const char* p : {"pi-", "e-", "mu-"}) {
    for (const char* ext : {".csv", ".h5"}) {
      const auto hits = dir / (std::string(p) + ext);
      const auto truth = dir / (std::string(p) + "_truth.csv");
      Simulate(std::string("--particle=") + p + " --energy=20 --events=50 --seed=1 --output=" +
               hits.string() + " --truth=" + truth.string());
      auto reader = OpenHitReader(hits.string(), g);
      EXPECT_TRUE(reader->has_segment());
      EXPECT_EQ(reader->metadata().particle(), p);
      EXPECT_EQ(reader->metadata().energy_gev(), 20.0);
      Event ev;
      int events = 0;
      uint64_t last = 0;
      while (reader->Next(&ev)) {
        if (events > 0) {
          EXPECT_GT(ev.event, last);
        }
        last = ev.event;
        ++events;
      }
      EXPECT_EQ(events, 50);
      int rows = 0;
      ReadTruth(truth.string(), [&](const TruthSegment& s) {
        EXPECT_LT(s.event, 50u);
        ++rows;
      });
      EXPECT_GE(rows, 50);
    }
  }
}

TEST(SimulateCliTest, BadSettingsFailWithAMessage) {
  const auto dir = testing::ScratchDir();
  std::string out;
  const std::string base =
      std::string(SDHCAL_BINARY) + " simulate --events=5 --output=" + (dir / "x.csv").string();
  EXPECT_EQ(testing::RunCommand(base + " --dead_asics=99:0", &out), 1);
  EXPECT_NE(out.find("error"), std::string::npos) << out;
  EXPECT_EQ(testing::RunCommand(base + " --particle=kaon", &out), 1);
  EXPECT_EQ(testing::RunCommand(base + " --layer_efficiency=3", &out), 1);
  EXPECT_EQ(testing::RunCommand(std::string(SDHCAL_BINARY) + " simulate --events=5", &out), 1);
  EXPECT_TRUE(testing::ListDir(dir).empty());
}

}  // namespace
}  // namespace sdhcal
