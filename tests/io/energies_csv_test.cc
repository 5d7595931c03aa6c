#include "io/energies_csv.h"

#include <gtest/gtest.h>

#include <array>
#include <filesystem>
#include <stdexcept>

#include "core/event.h"
#include "tests/test_files.h"

namespace sdhcal {
namespace {

using sdhcal::testing::ListDir;
using sdhcal::testing::ReadText;
using sdhcal::testing::ScratchDir;

TEST(EnergiesCsv, WritesTheHeaderAndShortestExactNumbers) {
  const auto dir = ScratchDir();
  const std::string path = (dir / "e.csv").string();
  EnergiesCsvWriter csv(path, {"e_std", "e_ht"});
  csv.Add(-3, 18446744073709551615ull, 10, std::array{0.1, 1.0 / 3});
  csv.Add(4, 0, 12.5, std::array{-2.0, 1e-300});
  EXPECT_FALSE(std::filesystem::exists(path));  // nothing under the final name before Commit
  csv.Commit();
  EXPECT_EQ(ReadText(path),
            "run,event,energy_gev,e_std,e_ht\n"
            "-3,18446744073709551615,10,0.1,0.3333333333333333\n"
            "4,0,12.5,-2,1e-300\n");
}

TEST(EnergiesCsv, OneColumnAndNoRows) {
  const auto dir = ScratchDir();
  EnergiesCsvWriter csv((dir / "e.csv").string(), {"e_ht"});
  csv.Commit();
  EXPECT_EQ(ReadText(dir / "e.csv"), "run,event,energy_gev,e_ht\n");
}

TEST(EnergiesCsv, AWrongNumberOfEnergiesThrowsAndLeavesNoFile) {
  const auto dir = ScratchDir();
  {
    EnergiesCsvWriter csv((dir / "e.csv").string(), {"e_std", "e_ht"});
    EXPECT_THROW(csv.Add(1, 2, 10, std::array{1.0}), std::invalid_argument);
  }
  EXPECT_TRUE(ListDir(dir).empty());  // the temporary file went with the writer
}

TEST(EnergiesCsv, ManyRowsAreWrittenInBlocks) {
  const auto dir = ScratchDir();
  EnergiesCsvWriter csv((dir / "e.csv").string(), {"e_std"});
  std::string expected = "run,event,energy_gev,e_std\n";
  for (int i = 0; i < 20000; ++i) {  // ~300 kB: several 64 kB blocks
    csv.Add(1, i, 40, std::array{0.5 * i});
    expected += "1," + std::to_string(i) + ",40," + FormatDouble(0.5 * i) + "\n";
  }
  csv.Commit();
  EXPECT_EQ(ReadText(dir / "e.csv"), expected);
}

}  // namespace
}  // namespace sdhcal
