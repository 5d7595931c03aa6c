// `sdhcal energy` end to end through the binary: constants from simulated 10–80 GeV pion
// runs applied to new runs at 15, 25 and 45 GeV; the file it writes against `sdhcal report`'s
// energies.csv, byte for byte; and bad inputs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/features_csv.h"
#include "core/sample_rng.h"
#include "tests/test_files.h"
#include "tests/tools/cli_helpers.h"

namespace sdhcal {
namespace {

namespace fs = std::filesystem;
using sdhcal::testing::ListDir;
using sdhcal::testing::ReadText;
using sdhcal::testing::RunCommand;
using sdhcal::testing::ScratchDir;
using testing::Cells;
using testing::CliRun;
using testing::Column;
using testing::Join;
using testing::Lines;
using testing::PionRun;
using testing::Sdhcal;
using testing::TableLines;
using testing::WithoutProvenance;

// The counts `sdhcal energy` prints: "N events read, M failing the selection, K evaluated".
struct Counts {
  long long read = -1, failing = -1, evaluated = -1;
};
Counts PrintedCounts(const std::string& output) {
  Counts c;
  const size_t at = output.find("energy: ");
  if (at != std::string::npos) {
    std::sscanf(output.c_str() + at,
                "energy: %lld events read, %lld failing the selection, %lld evaluated", &c.read,
                &c.failing, &c.evaluated);
  }
  return c;
}

// The recorded selection of these tests' constants (calibrate's defaults), written out by
// hand rather than through calib::SelectionFilter, so that a wrong filter is caught. The
// reco features have no shower-centre columns, so the fiducial cut (auto) does not apply.
bool PassesDefaultSelection(const EventFeatures& f, int min_tracks) {
  return f.energy_gev > 0 && f.ntracks >= min_tracks && f.shower_start >= 0 && f.nhit > 0 &&
         static_cast<double>(f.nht) / f.nhit <= 0.6;
}

// (1) and (2) on simulated runs. Calibration: π− at 10, 20, …, 80 GeV, 400 events each, both
// models trained on the even event numbers with the cubic linearity correction (as the
// demo). New runs: 400 π− events at 15, 25 and 45 GeV, energies the calibration never saw,
// so their energies are interpolated by the model and by the correction.
TEST(EnergyCliTest, BeamCalibrationAppliesToNewRuns) {
  const fs::path dir = ScratchDir();
  std::vector<std::string> training, fresh;
  for (int e = 10; e <= 80; e += 10) training.push_back(PionRun(dir, e, 400, e, 7000 + e));
  for (int e : {15, 25, 45}) fresh.push_back(PionRun(dir, e, 400, 100 + e, 9000 + e));
  const std::string s = (dir / "s.json").string(), h = (dir / "h.json").string();
  for (const auto& [method, out] : {std::pair{"standard", s}, std::pair{"ht", h}}) {
    const CliRun r = Sdhcal("calibrate --features=" + Join(training) + " --method=" + method +
                         " --linearity_degree=3 --output=" + out);
    ASSERT_EQ(r.code, 0) << r.output;
  }

  // Energies for every selected event of the new runs, in input order, and the right count
  // of failing events (printed and recorded).
  const std::string out = (dir / "new.csv").string();
  CliRun r = Sdhcal("energy --constants=" + s + "," + h + " --features=" + Join(fresh) +
                 " --output=" + out);
  ASSERT_EQ(r.code, 0) << r.output;
  const std::vector<EventFeatures> rows = ReadAllFeatures(fresh);
  std::vector<std::string> expected_events;
  long long failing = 0;
  for (const EventFeatures& f : rows) {
    if (PassesDefaultSelection(f, 1)) {
      expected_events.push_back(std::to_string(f.run) + "," + std::to_string(f.event));
    } else {
      ++failing;
    }
  }
  EXPECT_GT(failing, 0);  // muon-like and EM-like pions exist, so the count is tested
  const Counts printed = PrintedCounts(r.output);
  EXPECT_EQ(printed.read, static_cast<long long>(rows.size())) << r.output;
  EXPECT_EQ(printed.failing, failing) << r.output;
  EXPECT_EQ(printed.evaluated, static_cast<long long>(expected_events.size())) << r.output;
  const std::string csv = ReadText(out);
  const std::vector<std::string> lines = TableLines(csv);
  ASSERT_EQ(lines.size(), expected_events.size() + 1);
  EXPECT_EQ(lines[0], "run,event,energy_gev,e_std,e_ht");
  for (size_t i = 0; i < expected_events.size(); ++i) {
    ASSERT_EQ(lines[i + 1].rfind(expected_events[i] + ",", 0), 0u) << lines[i + 1];
  }
  for (const char* col : {"e_std", "e_ht"}) {
    for (const std::string& cell : Column(csv, col)) {
      const double e = std::stod(cell);
      ASSERT_TRUE(std::isfinite(e) && e > 0) << col << " " << cell;
    }
  }
  const auto counts = nlohmann::json::parse(ReadText(dir / "new.counts.json"));
  EXPECT_EQ(counts["events"]["read"], rows.size());
  EXPECT_EQ(counts["events"]["failing_selection"], failing);
  EXPECT_EQ(counts["events"]["evaluated"], expected_events.size());

  // A --select_* flag given explicitly replaces the recorded value, and only that one.
  r = Sdhcal("energy --constants=" + s + " --features=" + Join(fresh) +
             " --select_min_tracks=3 --output=" + (dir / "tracks3.csv").string());
  ASSERT_EQ(r.code, 0) << r.output;
  long long failing3 = 0;
  for (const EventFeatures& f : rows) failing3 += PassesDefaultSelection(f, 3) ? 0 : 1;
  EXPECT_GT(failing3, failing);
  EXPECT_EQ(PrintedCounts(r.output).failing, failing3) << r.output;
  EXPECT_EQ(nlohmann::json::parse(ReadText(dir / "tracks3.counts.json"))["selection_flags_given"],
            nlohmann::json::array({"select_min_tracks"}));

  // The report on the same runs (--evaluate=all) evaluates the same events to the same bytes.
  const fs::path rep = dir / "report_new";
  r = Sdhcal("report --evaluate=all --bootstrap=0 --features=" + Join(fresh) + " --standard=" +
             s + " --ht=" + h + " --output_dir=" + rep.string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(WithoutProvenance(ReadText(rep / "energies.csv")), WithoutProvenance(csv));

  // Linearity at the interpolated energies. Tolerances from 13 seeds of this chain (the
  // same sizes; 2026-12-24 with the simulation's default model, training runs seeded
  // 7000 + E + 100000 k, new runs 9000 + E + 100000 k, k = 0 … 12, docs/CALIBRATION.md): the
  // mean ± standard deviation of (E − E_beam)/E_beam over the seeds was +1.2 ± 2.1 %
  // (standard) / +1.3 ± 2.8 % (HT) at 15 GeV, −0.8 ± 1.0 % / −1.2 ± 1.6 % at 25 and
  // −0.4 ± 1.3 % / −0.4 ± 1.3 % at 45 GeV; the largest |linearity| of the 13 seeds 4.6 / 5.9 %,
  // 2.3 / 3.9 % and 3.2 / 2.6 %. The spread is the new run's peak error with the correction's
  // own, fitted to ~190-event peaks. The bounds are the larger |mean| plus three standard
  // deviations, rounded up: 10 %, 6 %, 5 %.
  const std::string summary = ReadText(rep / "summary.csv");
  const std::vector<std::string> energies = Column(summary, "energy_gev");
  ASSERT_EQ(energies, (std::vector<std::string>{"15", "25", "45"}));
  const double tolerance[] = {0.10, 0.06, 0.05};
  for (const char* col : {"linearity_std", "linearity_ht"}) {
    const std::vector<std::string> lin = Column(summary, col);
    for (size_t k = 0; k < lin.size(); ++k) {
      std::printf("%s GeV %s %+.4f\n", energies[k].c_str(), col, std::stod(lin[k]));
      EXPECT_LT(std::abs(std::stod(lin[k])), tolerance[k]) << energies[k] << " GeV " << col;
    }
  }

  // (2) On the training runs, --evaluate=complement is the report's energies.csv, byte for byte.
  const fs::path rep_train = dir / "report_train";
  r = Sdhcal("report --bootstrap=0 --features=" + Join(training) + " --standard=" + s +
             " --ht=" + h + " --output_dir=" + rep_train.string());
  ASSERT_EQ(r.code, 0) << r.output;
  r = Sdhcal("energy --evaluate=complement --constants=" + h + "," + s + " --features=" +
             Join(training) + " --output=" + (dir / "train.csv").string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(WithoutProvenance(ReadText(dir / "train.csv")),
            WithoutProvenance(ReadText(rep_train / "energies.csv")));
}

// Synthetic features with the shower-centre columns, so that the recorded fiducial cut is
// applied: hit counts ∝ E with 60 %/√E scatter, as in report_cli_test.
void WriteSyntheticFeatures(const std::string& path, int per_energy) {
  FeaturesWriter w(path, {"cog_x_cm", "cog_y_cm"});
  sdhcal::testing::SampleRng rng(5);
  uint64_t event = 0;
  for (double e : {10.0, 30.0, 50.0, 80.0}) {
    for (int i = 0; i < per_energy; ++i) {
      EventFeatures f;
      f.run = 7;
      f.event = event++;
      f.particle = "pi-";
      f.energy_gev = e;
      const double n = 20 * (e + 0.6 * std::sqrt(e) * rng.Normal());
      f.n2 = static_cast<int>(std::lround(0.15 * n));
      f.n3 = static_cast<int>(std::lround(0.05 * n));
      f.n1 = static_cast<int>(std::lround(n)) - f.n2 - f.n3;
      f.nhit = f.n1 + f.n2 + f.n3;
      f.nht1 = f.nht = static_cast<int>(0.1 * f.n1);
      f.ntracks = i % 5;  // every fifth event has no track and fails the selection
      f.shower_start = i % 9;
      f.extra = {50 + 30 * rng.Normal(), 50 + 5 * rng.Normal()};  // some outside 10…90 cm
      w.Write(f);
    }
  }
  w.Close();
}

// (2) on features where the fiducial cut applies, with and without the linearity
// correction, whatever the order of --constants; one model alone gives its column only.
TEST(EnergyCliTest, ComplementIsTheReportsEnergiesByteForByte) {
  const fs::path dir = ScratchDir();
  const std::string f = (dir / "f.csv").string();
  WriteSyntheticFeatures(f, 600);
  const std::string s = (dir / "s.json").string(), h = (dir / "h.json").string();
  ASSERT_EQ(Sdhcal("calibrate --features=" + f + " --method=standard --linearity_degree=2 "
                   "--output=" + s).code, 0);
  ASSERT_EQ(Sdhcal("calibrate --features=" + f + " --method=ht --linearity_degree=2 --output=" +
                   h).code, 0);
  for (const char* correction : {"true", "false"}) {
    const fs::path rep = dir / (std::string("rep_") + correction);
    const std::string flag = std::string(" --linearity_correction=") + correction;
    CliRun r = Sdhcal("report --bootstrap=0 --features=" + f + " --standard=" + s + " --ht=" + h +
                   " --output_dir=" + rep.string() + flag);
    ASSERT_EQ(r.code, 0) << r.output;
    const std::string out = (dir / (std::string("e_") + correction + ".csv")).string();
    r = Sdhcal("energy --evaluate=complement --constants=" + h + "," + s + " --features=" + f +
               " --output=" + out + flag);
    ASSERT_EQ(r.code, 0) << r.output;
    // The same table; each names the command that wrote it (energy, report).
    EXPECT_EQ(WithoutProvenance(ReadText(out)), WithoutProvenance(ReadText(rep / "energies.csv")))
        << correction;
    EXPECT_NE(ReadText(out).find("# sdhcal_command=energy\n"), std::string::npos);
  }
  EXPECT_NE(ReadText(dir / "e_true.csv"), ReadText(dir / "e_false.csv"));
  const auto counts = nlohmann::json::parse(ReadText(dir / "e_true.counts.json"));
  EXPECT_EQ(counts["selection"]["fiducial_applied"], true);
  EXPECT_EQ(counts["evaluated_event_numbers"], "odd");

  // The ht file alone, every event (the default): its column only, and on the odd events the
  // same numbers as the report's.
  CliRun r = Sdhcal("energy --constants=" + h + " --features=" + f + " --output=" +
                 (dir / "ht.csv").string());
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string ht = ReadText(dir / "ht.csv");
  EXPECT_EQ(TableLines(ht)[0], "run,event,energy_gev,e_ht");
  const std::vector<std::string> events = Column(ht, "event"), e_ht = Column(ht, "e_ht");
  std::vector<std::string> odd;
  for (size_t i = 0; i < events.size(); ++i) {
    if (std::stoull(events[i]) % 2 == 1) odd.push_back(e_ht[i]);
  }
  EXPECT_EQ(odd, Column(ReadText(dir / "rep_true/energies.csv"), "e_ht"));
  EXPECT_EQ(PrintedCounts(r.output).evaluated, static_cast<long long>(events.size()));
}

// (3) Each bad input: exit code 1, one line naming the file or flag, and no output left.
TEST(EnergyCliTest, BadInputsGiveOneLineErrorsAndNoOutput) {
  const fs::path dir = ScratchDir();
  const std::string f = (dir / "f.csv").string();
  WriteSyntheticFeatures(f, 300);
  const std::string s = (dir / "s.json").string(), h = (dir / "h.json").string();
  const std::string s2 = (dir / "s_copy.json").string(), t2 = (dir / "s_tracks2.json").string();
  ASSERT_EQ(Sdhcal("calibrate --features=" + f + " --method=standard --output=" + s).code, 0);
  ASSERT_EQ(Sdhcal("calibrate --features=" + f + " --method=ht --output=" + h).code, 0);
  ASSERT_EQ(Sdhcal("calibrate --features=" + f + " --method=standard --select_min_tracks=2 "
                   "--output=" + t2).code, 0);
  fs::copy_file(s, s2);
  const std::string bad_json = (dir / "bad.json").string();
  sdhcal::testing::WriteText(bad_json, "{\n \"format\": 3,\n}\n");
  // A features file without its ntracks column.
  const std::string no_column = (dir / "no_ntracks.csv").string();
  std::string stripped;
  for (const std::string& line : Lines(ReadText(f))) {
    std::vector<std::string> cells = Cells(line);
    cells.erase(cells.begin() + 12);  // run,event,particle,energy_gev,nhit,n1-3,nht,nht1-3,ntracks
    stripped += Join(cells) + "\n";
  }
  sdhcal::testing::WriteText(no_column, stripped);
  ASSERT_EQ(Cells(Lines(ReadText(f))[0])[12], "ntracks");

  const fs::path out_dir = dir / "out";
  fs::create_directories(out_dir);
  const std::string out = " --output=" + (out_dir / "e.csv").string();
  const std::string missing = (dir / "missing.json").string();
  const struct {
    std::string args, message;
  } cases[] = {
      {"--constants=" + missing + " --features=" + f + out, missing + ": cannot open"},
      {"--constants=" + bad_json + " --features=" + f + out, bad_json + ":3: invalid JSON"},
      {"--constants=" + s + "," + h + "," + s2 + " --features=" + f + out,
       "--constants: " + s + " and " + s2 + " are both standard-model files"},
      {"--constants=" + t2 + "," + h + " --features=" + f + out,
       "--constants: " + t2 + " and " + h + " record different event selections"},
      {"--constants=" + s + " --features=" + f + " --evaluate=sometimes" + out,
       "--evaluate: 'sometimes' is not one of complement"},
      {"--constants=" + s + " --features=" + no_column + out, no_column + ":1: "},
      {"--constants=" + s + " --features=" + f + " --select_fiducial=maybe" + out,
       "--select_fiducial: unknown fiducial mode 'maybe'"},
      {"--features=" + f + out, "--constants is required"},
      {"--constants=" + s + " --features=" + f + " --output=" + f,
       "--output: " + f + " is also an input"},
  };
  for (const auto& c : cases) {
    const CliRun r = Sdhcal("energy " + c.args);
    EXPECT_EQ(r.code, 1) << c.args << "\n" << r.output;
    EXPECT_EQ(Lines(r.output).size(), 1u) << r.output;
    EXPECT_EQ(r.output.rfind("sdhcal energy: error: ", 0), 0u) << r.output;
    EXPECT_NE(r.output.find(c.message), std::string::npos) << "expected: " << c.message << "\n"
                                                           << r.output;
    EXPECT_TRUE(ListDir(out_dir).empty()) << c.args;
  }
  EXPECT_EQ(Lines(ReadText(f)).size(), 1201u);  // --output=f refused: the input is intact
}

}  // namespace
}  // namespace sdhcal
