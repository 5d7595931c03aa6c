// The folders are the architecture (SPEC §1, docs/ARCHITECTURE.md): includes run only down
// the floors core → io → {reco, sim, fit} → {calib, analysis} → {plot, report} → app → tools
// (analysis may use calib; plot needs only core), and no library file exceeds 400 lines.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <string>

namespace sdhcal {
namespace {

namespace fs = std::filesystem;

// What each folder may include besides itself.
const std::map<std::string, std::set<std::string>>& Allowed() {
  static const std::map<std::string, std::set<std::string>> allowed = {
      {"core", {}},
      {"io", {"core"}},
      {"reco", {"core", "io"}},
      {"sim", {"core", "io"}},
      {"fit", {"core"}},
      {"calib", {"core", "io", "fit"}},
      {"analysis", {"core", "io", "reco", "sim", "fit", "calib"}},
      {"plot", {"core"}},
      {"report", {"core", "io", "reco", "sim", "fit", "calib", "analysis", "plot"}},
      {"app", {"core", "io", "reco", "sim", "fit", "calib", "analysis", "plot", "report"}},
      {"tools",
       {"core", "io", "reco", "sim", "fit", "calib", "analysis", "plot", "report", "app"}},
  };
  return allowed;
}

TEST(LayeringTest, IncludesRunDownTheFloors) {
  const fs::path root = SDHCAL_SOURCE_DIR;
  const std::regex include(R"(^\s*#\s*include\s+"([a-z_]+)/)");
  int files = 0;
  for (const auto& [folder, allowed] : Allowed()) {
    if (!fs::exists(root / folder)) continue;
    for (const auto& entry : fs::recursive_directory_iterator(root / folder)) {
      const std::string ext = entry.path().extension().string();
      if (ext != ".cc" && ext != ".h") continue;
      ++files;
      std::ifstream in(entry.path());
      std::string line;
      int line_no = 0;
      while (std::getline(in, line)) {
        ++line_no;
        std::smatch m;
        if (!std::regex_search(line, m, include)) continue;
        const std::string target = m[1];
        if (target == folder || !Allowed().count(target)) continue;
        EXPECT_TRUE(allowed.count(target))
            << entry.path().string() << ":" << line_no << " (" << folder << ") includes "
            << target << "/, which is not below it";
      }
    }
  }
  EXPECT_GT(files, 50);
}

// Only tools/ reads gflags (docs/ARCHITECTURE.md): the libraries and app/ take plain structs.
TEST(LayeringTest, OnlyToolsIncludeGflags) {
  const fs::path root = SDHCAL_SOURCE_DIR;
  const std::regex gflags(R"(^\s*#\s*include\s+<gflags/)");
  for (const auto& [folder, allowed] : Allowed()) {
    if (folder == "tools" || !fs::exists(root / folder)) continue;
    for (const auto& entry : fs::recursive_directory_iterator(root / folder)) {
      const std::string ext = entry.path().extension().string();
      if (ext != ".cc" && ext != ".h") continue;
      std::ifstream in(entry.path());
      std::string line;
      while (std::getline(in, line)) {
        EXPECT_FALSE(std::regex_search(line, gflags)) << entry.path().string() << ": " << line;
      }
    }
  }
}

TEST(LayeringTest, NoLibraryFileOver400Lines) {
  const fs::path root = SDHCAL_SOURCE_DIR;
  for (const auto& [folder, allowed] : Allowed()) {
    if (!fs::exists(root / folder)) continue;
    for (const auto& entry : fs::recursive_directory_iterator(root / folder)) {
      const std::string ext = entry.path().extension().string();
      if (ext != ".cc" && ext != ".h") continue;
      std::ifstream in(entry.path());
      std::string line;
      int lines = 0;
      while (std::getline(in, line)) ++lines;
      EXPECT_LE(lines, 400) << entry.path().string();
    }
  }
}

}  // namespace
}  // namespace sdhcal
