// End to end through the `sdhcal` binary: calibrate both models on a synthetic features CSV,
// report, and check the error messages of bad inputs.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "calib/constants.h"
#include "core/sample_rng.h"
#include "io/features_csv.h"
#include "tests/test_files.h"

namespace sdhcal {
namespace {

struct CliResult {
  int code;
  std::string output;  // stdout + stderr
};

CliResult Sdhcal(const std::string& args) {
  const std::string cmd = sdhcal::testing::SdhcalCommand(args) + " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 4096> buf;
  while (size_t n = fread(buf.data(), 1, buf.size(), pipe)) out.append(buf.data(), n);
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

class ReportCliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = (std::filesystem::temp_directory_path() /
            ("sdhcal_report_cli_" + std::to_string(::getpid())))
               .string();
    std::filesystem::create_directories(dir_);
    // Hit counts ∝ E with 60 %/√E scatter, thresholds 80/15/5 %, 10 % of hits on tracks.
    FeaturesWriter w(dir_ + "/f.csv");
    sdhcal::testing::SampleRng rng(11);
    uint64_t event = 0;
    for (double e : {10.0, 30.0, 50.0, 80.0}) {
      for (int i = 0; i < 1500; ++i) {
        EventFeatures f;
        f.run = 2;
        f.event = event++;
        f.particle = "pi-";
        f.energy_gev = e;
        const double n = 20 * (e + 0.6 * std::sqrt(e) * rng.Normal());
        f.n2 = static_cast<int>(std::lround(0.15 * n));
        f.n3 = static_cast<int>(std::lround(0.05 * n));
        f.n1 = static_cast<int>(std::lround(n)) - f.n2 - f.n3;
        f.nhit = f.n1 + f.n2 + f.n3;
        f.nht1 = f.nht = static_cast<int>(0.1 * f.n1);
        f.ntracks = 1 + i % 4;
        f.shower_start = i % 9;
        w.Write(f);
      }
    }
    w.Close();
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string dir_;
};

TEST_F(ReportCliTest, CalibrateAndReport) {
  const std::string f = dir_ + "/f.csv";
  CliResult r = Sdhcal("calibrate --features=" + f + " --method=standard --output=" + dir_ + "/s.json");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("Ceres Solver Report"), std::string::npos);
  EXPECT_NE(r.output.find("alpha0"), std::string::npos);
  r = Sdhcal("calibrate --features=" + f + " --method=ht --loss=huber --output=" + dir_ + "/h.json");
  ASSERT_EQ(r.code, 0) << r.output;
  const calib::CalibrationConstants h = calib::ReadConstantsJson(dir_ + "/h.json");
  EXPECT_EQ(h.model, calib::EnergyModel::kHtWeighted);
  EXPECT_EQ(h.loss, calib::LossKind::kHuber);
  EXPECT_EQ(h.events_training, 3000);
  EXPECT_EQ(h.energies_gev, (std::vector<double>{10, 30, 50, 80}));
  r = Sdhcal("report --features=" + f + " --standard=" + dir_ + "/s.json --ht=" + dir_ +
             "/h.json --output_dir=" + dir_ + "/rep --bootstrap=20 --threads=2");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("index.html"), std::string::npos);
  for (const char* name : {"summary.csv", "summary.json", "energies.csv", "index.html",
                           "linearity.svg", "resolution.svg", "evolution.svg",
                           "ereco_50gev.svg"}) {
    EXPECT_TRUE(std::filesystem::exists(dir_ + "/rep/" + name)) << name;
  }
  // The relative resolution ≈ 0.6/√E. Linearity: the χ² fit regresses E_beam on the counts,
  // which pulls the end energies of the calibrated range toward the middle (a few % at 10 GeV
  // with 19 % resolution), while the middle energies come out right.
  std::ifstream csv(dir_ + "/rep/summary.csv");
  std::string line;
  while (std::getline(csv, line) && line.rfind("# ", 0) == 0) {  // provenance, then header
  }
  int rows = 0;
  while (std::getline(csv, line)) {
    std::stringstream ss(line);
    std::vector<double> v;
    for (std::string cell; std::getline(ss, cell, ',');) v.push_back(std::stod(cell));
    const double e = v[0], rres = v[6], linearity = v[8];
    EXPECT_NEAR(rres, 0.6 / std::sqrt(e), 0.25 * 0.6 / std::sqrt(e)) << e;
    EXPECT_LT(std::abs(linearity), e == 10 || e == 80 ? 0.08 : 0.03) << e;
    std::printf("E=%g linearity %.4f R/E %.4f\n", e, linearity, rres);
    ++rows;
  }
  EXPECT_EQ(rows, 4);
}

TEST_F(ReportCliTest, BadInputsGiveClearErrors) {
  const std::string bad = dir_ + "/bad.csv";
  std::ofstream(bad) << "run,event,particle,energy_gev,nhit,n1,n2,n3,nht,nht1,nht2,nht3,"
                        "ntracks,shower_start\n1,0,pi-,10,5,5,0,0,0,0,0,0,1,x\n";
  CliResult r = Sdhcal("calibrate --features=" + bad + " --method=standard --output=" + dir_ + "/o.json");
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.output.find(bad + ":2: column 'shower_start'"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir_ + "/o.json"));
  r = Sdhcal("calibrate --features=" + dir_ + "/f.csv --method=linear --output=" + dir_ + "/o.json");
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.output.find("unknown energy model 'linear'"), std::string::npos) << r.output;
  std::ofstream(dir_ + "/c.json") << "{\n \"format\": 3,\n}\n";
  r = Sdhcal("report --features=" + dir_ + "/f.csv --standard=" + dir_ + "/c.json --ht=" + dir_ +
             "/c.json --output_dir=" + dir_ + "/rep");
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.output.find(dir_ + "/c.json:3: invalid JSON"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace sdhcal
