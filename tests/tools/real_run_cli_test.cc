// A real run against the simulation, as docs/SIMULATION.md ("Two models") does it: reco gives
// a run's events the logbook's beam energy and particle (the file records none), compare and
// compare-hits keep the showers of a run that mixes them with muons (--*_nhit_above), and a
// named model sets the defaults of its digitiser settings, which a given flag overrides.
#include <gtest/gtest.h>

#include <string>

#include "tests/test_files.h"

namespace sdhcal {
namespace {

using sdhcal::testing::ReadText;
using sdhcal::testing::RunCommand;

int Sdhcal(const std::string& args, std::string* out) {
  return RunCommand(sdhcal::testing::SdhcalCommand(args), out);
}

const std::string kRun = std::string(SDHCAL_SHARED_DATA) + "/real-run/run715480.csv";

// The features rows (no comment lines, no header).
std::vector<std::string> Rows(const std::string& csv) {
  std::vector<std::string> rows;
  size_t start = 0;
  bool header = true;
  while (start < csv.size()) {
    const size_t end = csv.find('\n', start);
    const std::string line = csv.substr(start, end - start);
    start = end == std::string::npos ? csv.size() : end + 1;
    if (line.empty() || line[0] == '#') continue;
    if (header) {
      header = false;
      continue;
    }
    rows.push_back(line);
  }
  return rows;
}

TEST(RealRunCliTest, LogbookEnergyAndParticleFillWhatTheFileLacks) {
  const auto dir = testing::ScratchDir();
  std::string out;
  const std::string f = (dir / "f.csv").string();
  ASSERT_EQ(Sdhcal("reco --input=" + kRun + " --features=" + f, &out), 0) << out;
  const std::vector<std::string> plain = Rows(ReadText(f));
  ASSERT_EQ(plain.size(), 200u);
  EXPECT_NE(plain[0].find("715480,0,,0,"), std::string::npos) << plain[0];
  ASSERT_EQ(Sdhcal("reco --input=" + kRun + " --logbook_energy=80 --logbook_particle=pi- "
                   "--features=" + f, &out), 0) << out;
  const std::vector<std::string> logged = Rows(ReadText(f));
  ASSERT_EQ(logged.size(), 200u);
  for (const std::string& row : logged) {
    ASSERT_EQ(row.rfind("715480,", 0), 0u) << row;
    EXPECT_NE(row.find(",pi-,80,"), std::string::npos) << row;
  }
  // A file that records another energy or particle is refused, naming both.
  const std::string sim = (dir / "pi10.csv").string();
  ASSERT_EQ(Sdhcal("simulate --particle=pi- --energy=10 --events=5 --output=" + sim, &out), 0);
  EXPECT_NE(Sdhcal("reco --input=" + sim + " --logbook_energy=80 --features=" + f, &out), 0);
  EXPECT_NE(out.find("energy_gev=10 differs from --logbook_energy=80"), std::string::npos) << out;
  EXPECT_NE(Sdhcal("reco --input=" + sim + " --logbook_particle=e- --features=" + f, &out), 0);
  EXPECT_NE(out.find("particle=pi- differs from --logbook_particle=e-"), std::string::npos) << out;
  EXPECT_EQ(Sdhcal("reco --input=" + sim + " --logbook_energy=10 --logbook_particle=pi- "
                   "--features=" + f, &out), 0) << out;
  for (const char* bad : {"nan", "-1", "1e6"}) {
    EXPECT_NE(Sdhcal("reco --input=" + sim + " --logbook_energy=" + bad + " --features=" + f,
                     &out), 0) << bad;
    // NaN is refused by the rule of every floating flag (tools/main.cc) before the range.
    EXPECT_NE(out.find(std::string(bad) == "nan"
                           ? "bad value 'nan' for --logbook_energy (double): must be a finite"
                           : "--logbook_energy must be in [0, 10000]"),
              std::string::npos)
        << out;
  }
}

TEST(RealRunCliTest, ComparisonsKeepTheShowersOfAMixedRun) {
  const auto dir = testing::ScratchDir();
  std::string out;
  const std::string f = (dir / "f.csv").string(), t = (dir / "t.csv").string();
  ASSERT_EQ(Sdhcal("reco --input=" + kRun + " --logbook_energy=80 --logbook_particle=pi- "
                   "--features=" + f + " --tracks=" + t, &out), 0) << out;
  // The run's README: 11 hadron showers with Nhit > 500 among 200 triggers.
  ASSERT_EQ(Sdhcal("compare-hits --compare_hits_nhit_above=500 --output_dir=" +
                   (dir / "hits").string() + " --samples=run=" + kRun, &out), 0) << out;
  EXPECT_NE(ReadText(dir / "hits" / "summary.csv").find("run,events,11,"), std::string::npos);
  ASSERT_EQ(Sdhcal("compare-hits --output_dir=" + (dir / "all").string() + " --samples=run=" +
                   kRun, &out), 0) << out;
  EXPECT_NE(ReadText(dir / "all" / "summary.csv").find("run,events,200,"), std::string::npos);
  ASSERT_EQ(Sdhcal("compare --compare_nhit_above=500 --output_dir=" + (dir / "tracks").string() +
                   " --samples=run=" + f + ":" + t, &out), 0) << out;
  EXPECT_NE(out.find("run                        80       11"), std::string::npos) << out;
  EXPECT_NE(Sdhcal("compare --compare_nhit_above=-2 --output_dir=" + (dir / "x").string() +
                   " --samples=run=" + f + ":" + t, &out), 0);
  EXPECT_NE(out.find("--compare_nhit_above must be >= -1"), std::string::npos) << out;
  EXPECT_NE(Sdhcal("compare-hits --compare_hits_nhit_above=-5 --output_dir=" +
                   (dir / "y").string() + " --samples=run=" + kRun, &out), 0);
  EXPECT_NE(out.find("--compare_hits_nhit_above must be >= -1"), std::string::npos) << out;
}

TEST(RealRunCliTest, AModelSetsItsDefaultsAndAGivenFlagOverridesThem) {
  const auto dir = testing::ScratchDir();
  std::string out;
  const auto metadata = [&](const std::string& flags) {
    const std::string h = (dir / "h.csv").string();
    EXPECT_EQ(Sdhcal("simulate --particle=mu- --energy=10 --events=2 " + flags + " --output=" + h,
                     &out), 0) << out;
    return ReadText(h);
  };
  const std::string base = metadata("");
  EXPECT_NE(base.find("# model=baseline"), std::string::npos);
  EXPECT_NE(base.find("# charge_mean_pc=5.2"), std::string::npos);
  EXPECT_NE(base.find("# polya_shape=1\n"), std::string::npos);
  EXPECT_NE(base.find("# beam_gain_loss=0.4"), std::string::npos);
  const std::string sd = metadata("--model=simdigital");
  EXPECT_NE(sd.find("# model=simdigital"), std::string::npos);
  EXPECT_NE(sd.find("# charge_mean_pc=5.3"), std::string::npos);
  EXPECT_NE(sd.find("# polya_shape=2.3"), std::string::npos);
  EXPECT_NE(sd.find("# mip_multiplicity=1.7\n"), std::string::npos);
  EXPECT_NE(sd.find("# beam_gain_loss=0\n"), std::string::npos);
  EXPECT_NE(sd.find("# em_track_length_scale=0.56"), std::string::npos);
  const std::string mixed = metadata("--model=simdigital --charge_mean_pc=6 --beam_gain_loss=0.2");
  EXPECT_NE(mixed.find("# charge_mean_pc=6\n"), std::string::npos);
  EXPECT_NE(mixed.find("# beam_gain_loss=0.2"), std::string::npos);
  EXPECT_NE(mixed.find("# polya_shape=2.3"), std::string::npos);  // the model's, not given
  EXPECT_NE(Sdhcal("simulate --model=geant4 --events=1 --output=" + (dir / "x.csv").string(),
                   &out), 0);
  EXPECT_NE(out.find("unknown model 'geant4' (known: baseline, simdigital"), std::string::npos)
      << out;
}

}  // namespace
}  // namespace sdhcal
