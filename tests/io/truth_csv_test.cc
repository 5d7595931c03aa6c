#include "io/truth_csv.h"

#include <gtest/gtest.h>

#include <vector>

#include "io/input_error.h"
#include "tests/test_files.h"

namespace sdhcal {
namespace {

TruthSegment Example(int32_t seg) {
  TruthSegment s;
  s.run = 12;
  s.event = 7;
  s.segment = seg;
  s.pdg = -211;
  s.energy_gev = 3.25;
  s.x0_cm = 10.5;
  s.y0_cm = -2.125;
  s.z0_cm = 0;
  s.x1_cm = 11.0625;
  s.y1_cm = 3.5;
  s.z1_cm = 60.25;
  s.first_layer = 0;
  s.last_layer = 23;
  return s;
}

TEST(TruthCsvTest, RoundTripsRows) {
  const auto dir = testing::ScratchDir();
  const std::string path = (dir / "truth.csv").string();
  {
    TruthWriter w(path);
    w.Write(Example(0));
    w.Write(Example(1));
    w.Close();
  }
  EXPECT_EQ(testing::ListDir(dir), std::vector<std::string>{"truth.csv"});
  std::vector<TruthSegment> rows;
  ReadTruth(path, [&](const TruthSegment& s) { rows.push_back(s); });
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0], Example(0));
  EXPECT_EQ(rows[1], Example(1));
  EXPECT_EQ(testing::ReadText(path).substr(0, 4), "run,");
}

TEST(TruthCsvTest, UnclosedWriterLeavesNothing) {
  const auto dir = testing::ScratchDir();
  {
    TruthWriter w((dir / "t.csv").string());
    w.Write(Example(0));
  }
  EXPECT_TRUE(testing::ListDir(dir).empty());
}

TEST(TruthCsvTest, BadInputNamesFileAndLine) {
  const auto dir = testing::ScratchDir();
  const auto path = dir / "bad.csv";
  testing::WriteText(path, std::string(kTruthCsvHeader) +
                               "\n1,0,0,211,1,0,0,0,0,0,0,0,3\n1,0,1,211,x,0,0,0,0,0,0,0,3\n");
  try {
    ReadTruth(path.string(), [](const TruthSegment&) {});
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.csv:3: energy_gev"), std::string::npos) << e.what();
  }
  testing::WriteText(path, "run,event\n");
  EXPECT_THROW(ReadTruth(path.string(), [](const TruthSegment&) {}), InputError);
  testing::WriteText(path, std::string(kTruthCsvHeader) + "\n1,0,0,211\n");
  EXPECT_THROW(ReadTruth(path.string(), [](const TruthSegment&) {}), InputError);
  EXPECT_THROW(ReadTruth((dir / "missing.csv").string(), [](const TruthSegment&) {}),
               InputError);
}

}  // namespace
}  // namespace sdhcal
