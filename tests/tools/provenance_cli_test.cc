// Every output names the build, the command and the settings that made it (issue 29):
// `sdhcal --version`, the comment lines of the CSV tables, the hit files' metadata and the
// "provenance" object of the JSON outputs; readers skip them, and outputs stay
// byte-identical for any --threads value.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "io/features_csv.h"
#include "io/hit_io.h"
#include "tests/tools/cli_helpers.h"

namespace sdhcal::testing {
namespace {

class ProvenanceCliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = ScratchDir();
    const CliRun r = Sdhcal("simulate --particle=pi- --energy=10 --events=60 --seed=3 --output=" +
                            At("pi.csv") + " --truth=" + At("truth.csv"));
    ASSERT_EQ(r.code, 0) << r.output;
  }
  std::string At(const std::string& name) const { return (dir_ / name).string(); }
  std::string Version() const {
    const CliRun r = Sdhcal("--version");
    EXPECT_EQ(r.code, 0) << r.output;
    EXPECT_EQ(r.output.rfind("sdhcal ", 0), 0u) << r.output;
    return r.output.substr(7, r.output.find('\n') - 7);
  }
  // The leading "# key=value" lines of a text file.
  std::vector<std::string> Comments(const std::string& path) const {
    std::vector<std::string> out;
    for (const std::string& line : Lines(ReadText(path))) {
      if (line.empty() || line[0] != '#') break;
      out.push_back(line);
    }
    return out;
  }
  cli_fs::path dir_;
};

TEST_F(ProvenanceCliTest, VersionCommandAndFlagAgree) {
  const std::string version = Version();
  EXPECT_FALSE(version.empty());
  const CliRun r = Sdhcal("version");
  EXPECT_EQ(r.code, 0);
  EXPECT_EQ(r.output, "sdhcal " + version + "\n");
  EXPECT_NE(Sdhcal("help").output.find("version"), std::string::npos);
}

TEST_F(ProvenanceCliTest, RecoTablesNameVersionAndHoughSettings) {
  CliRun r = Sdhcal("reco --threads=1 --input=" + At("pi.csv") + " --features=" + At("f1.csv") +
                    " --tracks=" + At("t1.csv"));
  ASSERT_EQ(r.code, 0) << r.output;
  for (const std::string& table : {At("f1.csv"), At("t1.csv")}) {
    const std::vector<std::string> c = Comments(table);
    ASSERT_EQ(c.size(), 3u) << table;
    EXPECT_EQ(c[0], "# sdhcal_version=" + Version());
    EXPECT_EQ(c[1], "# sdhcal_command=reco");
    EXPECT_EQ(c[2].rfind("# sdhcal_settings=--", 0), 0u) << c[2];
    for (const char* setting : {" --ht_min_votes=6 ", " --ht_theta_bins=100 ", " --ht_grow=true ",
                                " --ht_rho_bin_cm=1 ", " --layers=48 "}) {
      EXPECT_NE(c[2].find(setting), std::string::npos) << setting << " in " << c[2];
    }
    // Where the files are and how the work is spread change no result.
    for (const char* absent : {"--threads", "--input", "--features", "--tracks", "--shard",
                               "--batch_events"}) {
      EXPECT_EQ(c[2].find(absent), std::string::npos) << absent << " in " << c[2];
    }
  }
  // Another setting is recorded as given.
  r = Sdhcal("reco --ht_min_votes=9 --input=" + At("pi.csv") + " --features=" + At("f9.csv"));
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(Comments(At("f9.csv"))[2].find(" --ht_min_votes=9 "), std::string::npos);
  // Readers skip the comment lines: the toolkit's own, and the header a pandas call with
  // comment="#" sees.
  EXPECT_EQ(ReadAllFeatures({At("f1.csv")}).size(), 60u);
  EXPECT_EQ(TableLines(ReadText(At("f1.csv")))[0].rfind("run,event,particle,", 0), 0u);
}

TEST_F(ProvenanceCliTest, OutputsAreByteIdenticalForAnyThreadCount) {
  for (const char* threads : {"1", "2"}) {
    const CliRun r = Sdhcal(std::string("reco --threads=") + threads + " --input=" + At("pi.csv") +
                            " --features=" + At(std::string("f") + threads + ".csv") +
                            " --tracks=" + At(std::string("t") + threads + ".csv"));
    ASSERT_EQ(r.code, 0) << r.output;
  }
  EXPECT_EQ(ReadText(At("f1.csv")), ReadText(At("f2.csv")));
  EXPECT_EQ(ReadText(At("t1.csv")), ReadText(At("t2.csv")));
  CliRun r = Sdhcal("simulate --particle=pi- --energy=10 --events=60 --seed=3 --threads=1 "
                    "--output=" + At("pi1.csv") + " --truth=" + At("truth1.csv"));
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(ReadText(At("pi.csv")), ReadText(At("pi1.csv")));
  EXPECT_EQ(ReadText(At("truth.csv")), ReadText(At("truth1.csv")));
}

TEST_F(ProvenanceCliTest, HitFilesCarryTheLastWritersProvenanceAndTheRunsMetadata) {
  const std::vector<std::string> sim = Comments(At("pi.csv"));
  const auto has = [](const std::vector<std::string>& lines, const std::string& line) {
    return std::find(lines.begin(), lines.end(), line) != lines.end();
  };
  EXPECT_TRUE(has(sim, "# sdhcal_command=simulate"));
  EXPECT_TRUE(has(sim, "# sdhcal_version=" + Version()));
  EXPECT_TRUE(has(Comments(At("truth.csv")), "# sdhcal_command=simulate"));
  // A round trip through HDF5 keeps every hit and every run metadata line; the provenance is
  // the last command's.
  CliRun r = Sdhcal("convert --input=" + At("pi.csv") + " --output=" + At("pi.h5"));
  ASSERT_EQ(r.code, 0) << r.output;
  r = Sdhcal("convert --input=" + At("pi.h5") + " --output=" + At("back.csv"));
  ASSERT_EQ(r.code, 0) << r.output;
  const auto without_provenance = [](const std::string& text) {
    std::string out;
    for (const std::string& line : Lines(text)) {
      if (line.rfind("# sdhcal_", 0) != 0) out += line + "\n";
    }
    return out;
  };
  EXPECT_EQ(without_provenance(ReadText(At("back.csv"))), without_provenance(ReadText(At("pi.csv"))));
  const std::vector<std::string> back = Comments(At("back.csv"));
  EXPECT_TRUE(has(back, "# sdhcal_command=convert"));
  EXPECT_FALSE(has(back, "# sdhcal_command=simulate"));
  // The HDF5 file holds them as root attributes; its reader skips them like the CSV's.
  const auto reader = OpenHitReader(At("pi.h5"), Geometry{});
  EXPECT_EQ(reader->metadata().Find("sdhcal_command"), nullptr);
  EXPECT_NE(reader->metadata().Find("seed"), nullptr);
}

TEST_F(ProvenanceCliTest, JsonOutputsHoldAProvenanceObject) {
  CliRun r = Sdhcal("evaluate --input=" + At("pi.csv") + " --truth=" + At("truth.csv") +
                    " --output=" + At("eval.json"));
  ASSERT_EQ(r.code, 0) << r.output;
  const auto j = nlohmann::json::parse(ReadText(At("eval.json")));
  ASSERT_TRUE(j.contains("provenance")) << j.dump(2);
  EXPECT_EQ(j["provenance"]["sdhcal_version"], Version());
  EXPECT_EQ(j["provenance"]["command"], "evaluate");
  EXPECT_EQ(j["provenance"]["settings"]["ht_min_votes"], "6");
  EXPECT_FALSE(j["provenance"]["settings"].contains("threads"));
  r = Sdhcal("effmap --input=" + At("pi.csv") + " --output_dir=" + At("eff"));
  ASSERT_EQ(r.code, 0) << r.output;
  const auto e = nlohmann::json::parse(ReadText(At("eff/summary.json")));
  EXPECT_EQ(e["provenance"]["command"], "effmap");
  EXPECT_EQ(e["provenance"]["settings"]["eff_radius_cm"], "2");
  EXPECT_NE(ReadText(At("eff/index.html")).find("Made by sdhcal " + Version()), std::string::npos);
  EXPECT_EQ(TableLines(ReadText(At("eff/layers.csv")))[0].rfind("layer,", 0), 0u);
}

TEST_F(ProvenanceCliTest, MergeRefusesPartsMadeWithOtherSettings) {
  CliRun r = Sdhcal("reco --shard=0/2 --input=" + At("pi.csv") + " --features=" + At("a.csv"));
  ASSERT_EQ(r.code, 0) << r.output;
  r = Sdhcal("reco --shard=1/2 --ht_min_votes=8 --input=" + At("pi.csv") + " --features=" +
             At("b.csv"));
  ASSERT_EQ(r.code, 0) << r.output;
  r = Sdhcal("merge --features=" + At("a.csv") + "," + At("b.csv") + " --output=" + At("m.csv"));
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.output.find("b.csv:3:"), std::string::npos) << r.output;  // the settings line
  EXPECT_FALSE(cli_fs::exists(At("m.csv")));
  // Effmap's counts.csv held only the geometry and efficiency settings: the Hough settings
  // that chose the tracks differed unseen. Its provenance lines hold them all.
  for (const char* shard : {"0/2", "1/2"}) {
    r = Sdhcal(std::string("effmap --shard=") + shard +
               (shard[0] == '1' ? " --ht_min_votes=8" : "") + " --input=" + At("pi.csv") +
               " --output_dir=" + At(std::string("e") + shard[0]));
    ASSERT_EQ(r.code, 0) << r.output;
  }
  r = Sdhcal("merge --effmap=" + At("e0") + "," + At("e1") + " --output_dir=" + At("em"));
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.output.find("other version, command or settings"), std::string::npos) << r.output;
  EXPECT_FALSE(cli_fs::exists(At("em/summary.json")));
}

}  // namespace
}  // namespace sdhcal::testing
