// Robustness, round three (issue 35), classes 9-14:
//  9. failed writes: the HDF5 writer after a write fails on a full disk or under a file-size
//     limit (EFBIG) exits 1 with one line, instead of crashing in HDF5's exit handler;
// 10. shards: an empty shard (more shards than events) is valid and merges exactly; every
//     input is counted, so an empty file and a file given twice are refused sharded or not;
// 11. flags: nan and inf are refused by every floating flag, lists of no file are refused,
//     and calibrate, energy and the constants share one validation of the selection;
// 12. axes: every histogram axis holds at most 10^6 bins (fit::AxisBins), named with its flag;
// 13. tables of the raw DAQ: the DimDaq prefix's whole DIF word, pad types compared exactly,
//     one channel per pad, a folder given as a table;
// 14. numbers of a constants file bounded so that no energy overflows (1e308), and samples
//     without events refused by compare-hits as by reco.
// The failures are checked against the promise of tests/robustness/bad_case.h; the first case
// of each class is the example of the issue.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tests/robustness/bad_case.h"
#include "tests/robustness/robust_files.h"

namespace sdhcal::robust {
namespace {

using testing::ReadText;
using testing::WriteText;

const std::string kRaw = std::string(SDHCAL_SHARED_DATA) + "/raw-daq/";
const std::string kRawRun = kRaw + "SPS_2015_CMS_DHCAL_728753_I0_0_4readouts.slcio";
const std::string kEnergy =
    "energy --constants={d}/c.json --features={d}/good.csv --output={d}/e.csv";
const std::string kCalibrate =
    "calibrate --features={d}/good.csv --method=standard --output={d}/out.json";
const std::string kCompareHits = "compare-hits --samples=a={d}/in.h5 --output_dir={d}/o";

// A standard constants file and a features file to apply it to (energy, calibrate).
std::function<void(const fs::path&)> ConstantsAndFeatures() {
  return [](const fs::path& d) {
    WriteText(d / "good.csv", GoodFeaturesCsv());
    WriteText(d / "c.json", ConstantsText(calib::EnergyModel::kStandard));
  };
}

std::function<void(const fs::path&)> SmallH5() {
  return [](const fs::path& d) { WriteHits(d / "in.h5", SmallEvents(3)); };
}

// The 2015 raw tables copied into the folder, `edit` applied to the file `name`.
std::function<void(const fs::path&)> RawTables(const std::string& name,
                                               std::function<void(std::string*)> edit) {
  return [=](const fs::path& d) {
    for (const char* f : {"dif_geometry_2015-06-period1.csv", "hr2_pad_map.csv",
                          "asic_shift.csv"}) {
      std::string text = ReadText(kRaw + f);
      if (name == f) edit(&text);
      WriteText(d / f, text);
    }
  };
}

void Replace(std::string* text, const std::string& from, const std::string& to) {
  const size_t p = text->find(from);
  ASSERT_NE(p, std::string::npos) << from;
  text->replace(p, from.size(), to);
}

void AddClass10(std::vector<BadCase>& c) {
  // Shards count every file: the same file twice and a header-only file are refused whatever
  // the shard (both were accepted by shards that did not open them).
  c.push_back({"RecoShardSameFileTwice", SmallH5(),
               "reco --shard=0/2 --input={d}/in.h5,{d}/in.h5 --features={d}/f.csv", "in.h5",
               "is given twice as an input"});
  c.push_back({"RecoShardSameCsvTwice", Text("in.csv", "# run=1\n" + kHitsHeader + "0,1,2,3,1\n"),
               "reco --shard=1/3 --input={d}/in.csv,{d}/in.csv --features={d}/f.csv", "in.csv",
               "is given twice as an input"});
  // Two inputs sharing (run, event): refused by reco, not left for calibrate to refuse.
  c.push_back({"RecoInputsShareEvents",
               [](const fs::path& d) {
                 WriteHits(d / "a.csv", SmallEvents(4));
                 WriteHits(d / "b.slcio", SmallEvents(2));
               },
               "reco --input={d}/a.csv,{d}/b.slcio --features={d}/f.csv",
               "b.slcio: event 0 of run 7", "/a.csv (an event may be read once"});
  c.push_back({"EffmapInputsShareEvents",
               [](const fs::path& d) {
                 WriteHits(d / "a.h5", SmallEvents(4));
                 WriteHits(d / "b.csv", SmallEvents(4));
               },
               "effmap --input={d}/a.h5,{d}/b.csv --output_dir={d}/eff", "b.csv: event 0 of run 7",
               "/a.h5 (an event may be read once"});
  c.push_back({"RecoShardHeaderOnlyFile",
               All({SmallH5(), Text("empty.csv", "# run=1\n" + kHitsHeader)}),
               "reco --shard=0/2 --input={d}/in.h5,{d}/empty.csv --features={d}/f.csv",
               "empty.csv", "no events (header only, or a truncated file?)"});
}

const std::string kTracks =
    "run,event,track,nclusters,nhits,first_layer,last_layer,theta,rho,theta_p,rho_p,length_cm,"
    "length_lambda,angle_deg,chi2ndf_x,chi2ndf_y,quality\n"
    "7,0,0,10,12,0,9,1.5,10,1.5,10,25,1.5,3,0.5,0.5,1\n"
    "7,0,1,10,12,0,9,1.5,10,1.5,10,25,1.5,3,0.5,0.5,1\n"
    "7,1,0,10,12,0,9,1.5,10,1.5,10,25,1.5,3,0.5,0.5,1\n";

void AddClass11(std::vector<BadCase>& c) {
  // A tracks part given twice under two names: its rows were merged twice.
  c.push_back({"MergeTracksPartCopied", All({Text("t0.csv", kTracks), Text("t1.csv", kTracks)}),
               "merge --tracks={d}/t0.csv,{d}/t1.csv --output={d}/m.csv", "t1.csv",
               "tracks of event 0 of run 7, which"});
  c.push_back({"MergeZeroParts", [](const fs::path&) {},
               "merge --features=, --output={d}/m.csv", "--features=','", "lists no file"});
  c.push_back({"MergeZeroTracksParts", [](const fs::path&) {},
               "merge --tracks=' , ' --output={d}/m.csv", "--tracks", "lists no file"});
  c.push_back({"CalibrateMaxTrackFractionNan", ConstantsAndFeatures(),
               kCalibrate + " --select_max_track_fraction=nan", "--select_max_track_fraction",
               "bad value 'nan' for --select_max_track_fraction (double): must be a finite"});
  c.push_back({"EnergyMaxTrackFractionNan", ConstantsAndFeatures(),
               kEnergy + " --select_max_track_fraction=nan", "--select_max_track_fraction",
               "must be a finite number"});
  c.push_back({"EnergyFiducialReversed", ConstantsAndFeatures(),
               kEnergy + " --select_fiducial_cm=90,10", "--select_fiducial_cm",
               "fiducial_max_cm must exceed fiducial_min_cm"});
  c.push_back({"EnergyMinTracksNegative", ConstantsAndFeatures(),
               kEnergy + " --select_min_tracks=-3", "--select_min_tracks",
               "must be in 0 … 16581375, got -3"});
  c.push_back({"EnergyFiducialInf", ConstantsAndFeatures(),
               kEnergy + " --select_fiducial_cm=10,inf", "--select_fiducial_cm",
               "'inf' is not a finite number"});
  c.push_back({"CalibrateTrackFractionAboveOne", ConstantsAndFeatures(),
               kCalibrate + " --select_max_track_fraction=1.5", "--select_max_track_fraction",
               "must be in [0, 1], got 1.5"});
  c.push_back({"CalibrateShowerStartBeyondLayers", ConstantsAndFeatures(),
               kCalibrate + " --select_max_shower_start=300", "--select_max_shower_start",
               "must be in -1 … 254"});
  // A constants file recording a selection no flag may give is refused where it is read.
  c.push_back({"ConstantsSelectionReversed",
               All({ConstantsAndFeatures(),
                    [](const fs::path& d) {
                      std::string t = ReadText(d / "c.json");
                      Replace(&t, "\"fiducial_min_cm\": 10.0", "\"fiducial_min_cm\": 95.0");
                      WriteText(d / "c.json", t);
                    }}),
               kEnergy, "c.json: /selection", "fiducial_max_cm must exceed fiducial_min_cm"});
  // Constants trained on every event have no complement to evaluate.
  c.push_back({"EnergyComplementOfTrainAll",
               All({ConstantsAndFeatures(),
                    [](const fs::path& d) {
                      std::string t = ReadText(d / "c.json");
                      Replace(&t, "\"training\": \"even\"", "\"training\": \"all\"");
                      WriteText(d / "c.json", t);
                    }}),
               kEnergy + " --evaluate=complement", "--evaluate=complement",
               "the constants were trained on all events (--train=all)"});
  c.push_back({"SimulateEnergyInfFlag", [](const fs::path&) {},
               "simulate --events=2 --output={d}/s.csv --beam_theta_deg=inf", "--beam_theta_deg",
               "must be a finite number"});
  c.push_back({"SeparationEnergiesNan", ConstantsAndFeatures(),
               "separation --features={d}/good.csv --output_dir={d}/sep "
               "--separation_energies=10,nan",
               "--separation_energies", "'nan' is not a finite number"});
}

void AddClass12(std::vector<BadCase>& c) {
  c.push_back({"CompareHitsPerFiredLayerBinTiny", SmallH5(),
               kCompareHits + " --compare_hits_per_fired_layer_bin=1e-300",
               "--compare_hits_per_fired_layer_bin", "more than 1000000"});
  c.push_back({"CompareHitsNhitBins2e7", SmallH5(),
               kCompareHits + " --compare_hits_nhit_max=20000000 --compare_hits_nhit_bin=1",
               "--compare_hits_nhit_bin", "gives 20000000 bins over [0, 20000000) (nhit_max)"});
  c.push_back({"CompareHitsNhitMaxInt32", SmallH5(),
               kCompareHits + " --compare_hits_nhit_max=2147483647 --compare_hits_nhit_bin=1",
               "--compare_hits_nhit_bin", "more than 1000000"});
  c.push_back({"CompareHitsRadialHuge", SmallH5(), kCompareHits + " --compare_hits_radial_max_cm=1e12",
               "--compare_hits_radial_max_cm", "more than 1000000"});
  c.push_back({"CompareLengthBinTiny",
               Text("f.csv", GoodFeaturesCsv()),
               "compare --samples=a={d}/f.csv:{d}/t.csv --output_dir={d}/o "
               "--compare_length_bin=1e-300",
               "--compare_length_bin", "more than 1000000"});
  c.push_back({"CompareAngleBinZero", Text("f.csv", GoodFeaturesCsv()),
               "compare --samples=a={d}/f.csv:{d}/t.csv --output_dir={d}/o "
               "--compare_angle_bin_deg=0",
               "--compare_angle_bin_deg", "must be a finite number > 0"});
  c.push_back({"CompareMaxTracksHuge", Text("f.csv", GoodFeaturesCsv()),
               "compare --samples=a={d}/f.csv:{d}/t.csv --output_dir={d}/o "
               "--compare_max_tracks=2000000000",
               "--compare_max_tracks", "must be in 1 … 999999"});
}

void AddClass13(std::vector<BadCase>& c) {
  const std::string rawdump = "rawdump --input=" + kRawRun +
                              " --raw_geometry={d}/dif_geometry_2015-06-period1.csv";
  c.push_back({"RawGeometryTypeWithSpace",
               RawTables("dif_geometry_2015-06-period1.csv",
                         [](std::string* t) { Replace(t, ",pad\n", ",PAD \n"); }),
               rawdump, "dif_geometry_2015-06-period1.csv:", "type 'PAD ' is 'pad' with spaces"});
  c.push_back({"RawPadMapTwoChannelsOnOnePad",
               RawTables("hr2_pad_map.csv", [](std::string* t) { Replace(t, "\n1,0,1\n", "\n1,1,1\n"); }),
               rawdump, "hr2_pad_map.csv:", "channel 1: pad (1, 1) is already channel 0's"});
  c.push_back({"RawGeometryIsAFolder", [](const fs::path&) {},
               "rawdump --input=" + kRawRun + " --raw_geometry={d}", "--raw_geometry",
               "is a folder, not a CSV table file"});
  c.push_back({"RawGeometryDot", [](const fs::path&) {},
               "rawdump --input=" + kRawRun + " --raw_geometry=.", "(--raw_geometry) '.'",
               "is a folder"});
}

void AddClass14(std::vector<BadCase>& c) {
  c.push_back({"ReportConstant1e308",
               [](const fs::path& d) {
                 WriteText(d / "good.csv", GoodFeaturesCsv());
                 nlohmann::ordered_json j =
                     nlohmann::ordered_json::parse(ConstantsText(calib::EnergyModel::kStandard));
                 j["parameters"].begin().value()["value"] = 1e308;
                 WriteText(d / "s.json", j.dump(2));
                 WriteText(d / "h.json", ConstantsText(calib::EnergyModel::kHtWeighted));
               },
               "report --features={d}/good.csv --standard={d}/s.json --ht={d}/h.json "
               "--output_dir={d}/r",
               "s.json: /parameters/", "/value: must be within ±1e30"});
  c.push_back({"EnergyCovariance1e300",
               [](const fs::path& d) {
                 WriteText(d / "good.csv", GoodFeaturesCsv());
                 nlohmann::ordered_json j =
                     nlohmann::ordered_json::parse(ConstantsText(calib::EnergyModel::kStandard));
                 j["covariance"][0][0] = 1e300;
                 WriteText(d / "c.json", j.dump(2));
               },
               kEnergy, "c.json: /covariance/0/0", "must be within ±1e60"});
  c.push_back({"CompareHitsHeaderOnly", Text("in.csv", "# run=1\n" + kHitsHeader),
               "compare-hits --samples=a={d}/in.csv --output_dir={d}/o", "in.csv",
               "no events (header only, or a truncated file?)"});
}

std::vector<BadCase> Cases() {
  std::vector<BadCase> c;
  AddClass10(c);
  AddClass11(c);
  AddClass12(c);
  AddClass13(c);
  AddClass14(c);
  return c;
}

class RoundThreeBadInputTest : public ::testing::TestWithParam<BadCase> {};

TEST_P(RoundThreeBadInputTest, FailsCleanlyWithALocatedMessage) {
  ExpectFailsCleanly(GetParam());
}

INSTANTIATE_TEST_SUITE_P(Matrix, RoundThreeBadInputTest, ::testing::ValuesIn(Cases()),
                         [](const auto& info) { return info.param.name; });

// Runs `sdhcal ARGS` under a file-size limit of `kib` KiB with SIGXFSZ ignored, so that a
// write beyond it fails with EFBIG (a full disk alike: a tmpfs needs root to mount).
RunResult RunUnderFileLimit(const std::string& args, int kib) {
  RunResult r;
  r.status = testing::RunCommand("bash -c 'trap \"\" XFSZ; ulimit -f " + std::to_string(kib) +
                                     "; exec " + SDHCAL_BINARY + " " + args + "'",
                                 &r.output);
  return r;
}

// Class 9: the HDF5 writer crashed (SIGSEGV in H5F__close_cb at exit) after a failed write;
// the CSV and LCIO writers already failed cleanly, and are checked alongside.
TEST(RoundThreeTest, FailedWritesExitOneWithOneLine) {
  const fs::path d = testing::ScratchDir();
  WriteHits(d / "in.csv", SmallEvents(400, 200));
  const std::vector<std::string> before = testing::ListDir(d);
  const std::string sim = "simulate --particle=pi- --energy=50 --events=400 --seed=1 --output=";
  for (const std::string& args :
       {sim + (d / "x.h5").string(), sim + (d / "x.csv").string(),
        "convert --input=" + (d / "in.csv").string() + " --output=" + (d / "y.h5").string(),
        "convert --input=" + (d / "in.csv").string() + " --output=" + (d / "y.slcio").string()}) {
    SCOPED_TRACE(args);
    const RunResult r = RunUnderFileLimit(args, 64);
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_FALSE(LooksLikeACrash(r.output)) << r.output;
    EXPECT_NE(r.output.find("error: " + d.string()), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("File too large"), std::string::npos) << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
    EXPECT_EQ(testing::ListDir(d), before) << "an output (or a temporary file) was left behind";
  }
  if (!HasFailure()) fs::remove_all(d);
}

// Class 10: more shards than events. Every shard succeeds (the empty ones write header-only
// outputs) and the shards merge into exactly the single job's outputs, for CSV and HDF5.
TEST(RoundThreeTest, EmptyShardsMergeExactly) {
  const fs::path d = testing::ScratchDir();
  WriteHits(d / "in.csv", SmallEvents(5, 30));
  WriteHits(d / "in.h5", SmallEvents(5, 30));
  for (const std::string in : {"in.csv", "in.h5"}) {
    SCOPED_TRACE(in);
    const std::string input = " --input=" + (d / in).string();
    RunResult r = RunSdhcal("reco" + input + " --features=" + (d / "f.csv").string() +
                            " --tracks=" + (d / "t.csv").string());
    ASSERT_EQ(r.status, 0) << r.output;
    constexpr int kShards = 12;
    std::string features, tracks;
    for (int s = 0; s < kShards; ++s) {
      const std::string f = (d / ("f" + std::to_string(s) + ".csv")).string();
      const std::string t = (d / ("t" + std::to_string(s) + ".csv")).string();
      r = RunSdhcal("reco" + input + " --shard=" + std::to_string(s) + "/" +
                    std::to_string(kShards) + " --features=" + f + " --tracks=" + t);
      ASSERT_EQ(r.status, 0) << s << ": " << r.output;
      features += (s ? "," : "") + f;
      tracks += (s ? "," : "") + t;
    }
    EXPECT_EQ(std::count(features.begin(), features.end(), ','), kShards - 1);
    // Shard 1 of 12 over 5 events holds none: a header and nothing else.
    const std::string empty = testing::WithoutProvenance(ReadText(d / "f1.csv"));
    EXPECT_EQ(empty, kFeaturesHeader) << empty;
    r = RunSdhcal("merge --features=" + features + " --output=" + (d / "mf.csv").string());
    ASSERT_EQ(r.status, 0) << r.output;
    r = RunSdhcal("merge --tracks=" + tracks + " --output=" + (d / "mt.csv").string());
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_EQ(ReadText(d / "mf.csv"), ReadText(d / "f.csv"));
    EXPECT_EQ(ReadText(d / "mt.csv"), ReadText(d / "t.csv"));
  }
  if (!HasFailure()) fs::remove_all(d);
}

// A legal output name of 250 bytes: its temporary name (".tmp.PID.N" appended) is cut to stay
// within NAME_MAX, and the output appears under its own name.
TEST(RoundThreeTest, OutputNamesUpToNameMaxAreWritten) {
  const fs::path d = testing::ScratchDir();
  WriteHits(d / "in.h5", SmallEvents(3));
  for (const size_t length : {size_t{244}, size_t{250}, size_t{255}}) {
    const std::string name = std::string(length - 4, 'f') + ".csv";
    const RunResult r = RunSdhcal("reco --input=" + (d / "in.h5").string() + " --features=" +
                                  (d / name).string());
    EXPECT_EQ(r.status, 0) << length << ": " << r.output;
    EXPECT_TRUE(fs::exists(d / name)) << length;
    EXPECT_EQ(testing::ListDir(d).size(), 2u) << "a temporary file was left behind";
    fs::remove(d / name);
  }
  const std::string h5 = std::string(252, 'h') + ".h5";
  const RunResult r = RunSdhcal("convert --input=" + (d / "in.h5").string() + " --output=" +
                                (d / h5).string());
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(fs::exists(d / h5));
  if (!HasFailure()) fs::remove_all(d);
}

// An output that is a symbolic link is written through it: the link stays, its target holds
// the new content (the decision of docs/ROBUSTNESS.md; a regular file replaced the link).
TEST(RoundThreeTest, OutputThroughASymlinkKeepsTheLink) {
  const fs::path d = testing::ScratchDir();
  WriteHits(d / "in.h5", SmallEvents(3));
  fs::create_directories(d / "store");
  WriteText(d / "store" / "f.csv", "old\n");
  fs::create_symlink("store/f.csv", d / "f.csv");
  fs::create_symlink("store/new.h5", d / "new.h5");  // dangling: names the file to create
  RunResult r = RunSdhcal("reco --input=" + (d / "in.h5").string() + " --features=" +
                          (d / "f.csv").string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(fs::is_symlink(d / "f.csv"));
  EXPECT_NE(ReadText(d / "store" / "f.csv"), "old\n");
  EXPECT_NE(ReadText(d / "store" / "f.csv").find(kFeaturesHeader), std::string::npos);
  r = RunSdhcal("convert --input=" + (d / "in.h5").string() + " --output=" +
                (d / "new.h5").string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(fs::is_symlink(d / "new.h5"));
  EXPECT_TRUE(fs::is_regular_file(d / "store" / "new.h5"));
  EXPECT_EQ(testing::ListDir(d / "store").size(), 2u) << "a temporary file was left behind";
  if (!HasFailure()) fs::remove_all(d);
}

// Two runs onto one output set: the second is refused while the first writes (a lock per
// output, held until the first commits), naming the first's process; the first completes.
TEST(RoundThreeTest, SecondRunIntoTheSameOutputsIsRefused) {
  const fs::path d = testing::ScratchDir();
  const std::string outputs =
      " --output=" + (d / "h.h5").string() + " --truth=" + (d / "t.csv").string();
  const std::string first = std::string(SDHCAL_BINARY) +
                            " simulate --particle=pi- --energy=50 --events=6000 --seed=1" +
                            outputs + " > " + (d / "first.log").string() + " 2>&1; echo $? > " +
                            (d / "first.status").string();
  ASSERT_EQ(std::system(("(" + first + ") &").c_str()), 0);
  // Wait until the first run has opened its outputs (its temporary files exist).
  bool writing = false;
  for (int k = 0; k < 2000 && !writing; ++k) {
    for (const std::string& name : testing::ListDir(d)) writing |= name.find(".tmp.") != std::string::npos;
    if (!writing) usleep(5000);
  }
  ASSERT_TRUE(writing) << "the first run did not start";
  const RunResult second =
      RunSdhcal("simulate --particle=pi- --energy=50 --events=10 --seed=2" + outputs);
  EXPECT_EQ(second.status, 1) << second.output;
  EXPECT_NE(second.output.find("of sdhcal is writing this output now"), std::string::npos)
      << second.output;
  EXPECT_NE(second.output.find("process "), std::string::npos) << second.output;
  for (int k = 0; k < 12000 && !fs::exists(d / "first.status"); ++k) usleep(10000);
  ASSERT_TRUE(fs::exists(d / "first.status"));
  usleep(20000);
  EXPECT_EQ(ReadText(d / "first.status"), "0\n") << ReadText(d / "first.log");
  EXPECT_NE(ReadText(d / "t.csv").find("\n"), std::string::npos);
  // Once the first has ended, the same outputs may be written again.
  const RunResult third = RunSdhcal("simulate --particle=pi- --energy=50 --events=10 --seed=2" +
                                    outputs);
  EXPECT_EQ(third.status, 0) << third.output;
  if (!HasFailure()) fs::remove_all(d);
}

// The workflow's configuration is checked as a whole before anything is planned: one line per
// problem (a dry run, in about a second; skipped without snakemake).
TEST(RoundThreeTest, WorkflowConfigIsCheckedBeforePlanning) {
  std::string out;
  if (testing::RunCommand("command -v snakemake", &out) != 0) GTEST_SKIP() << "no snakemake";
  const fs::path d = testing::ScratchDir();
  WriteText(d / "bad.yaml",
            "shards_per_file: 200000\nseed: -1\nthreads:\n  reco: -2\ncampaign:\n  pi-:\n"
            "    energies: [10, 20, 20]\n    events_per_energy: 20\n    files_per_energy: 1\n"
            "  e-:\n    energies: [10]\n    events_per_energy: 4\n    files_per_energy: 1\n"
            "compare:\n  models: []\n");
  WriteText(d / "shards.yaml",
            "shards_per_file: 30\ncampaign:\n  pi-:\n    energies: [10, 20, 30, 40]\n"
            "    events_per_energy: 20\n    files_per_energy: 1\ncompare:\n  models: []\n");
  const std::string snakemake = "timeout 120 snakemake -n -q --cores 1 -s " +
                                std::string(SDHCAL_SOURCE_DIR) + "/workflow/Snakefile --directory " +
                                d.string() + " --configfile ";
  const int status = testing::RunCommand(snakemake + (d / "bad.yaml").string(), &out);
  EXPECT_NE(status, 0) << out;
  for (const char* line :
       {"the configuration has 5 problem(s):\n",
        "\nconfig: seed: -1 is not an integer in 0 ... 18446744072\n",
        "\nconfig: shards_per_file: 200000 is not an integer in 1 ... 100000\n",
        "\nconfig: threads: reco: -2 is not an integer in 1 ... 1024\n",
        "\nconfig: campaign: pi-: energies: 20 GeV is listed twice\n",
        "\nconfig: campaign: pi-: energies: 2 beam energies, but the linearity correction of "
        "degree 3 needs 4"}) {
    EXPECT_NE(out.find(line), std::string::npos) << line << "\n" << out;
  }
  EXPECT_NE(testing::RunCommand(snakemake + (d / "shards.yaml").string(), &out), 0) << out;
  EXPECT_NE(out.find("config: shards_per_file: 30 shards of files of 20 events (campaign: pi-): "
                     "some shards would be empty"),
            std::string::npos)
      << out;
  EXPECT_FALSE(fs::exists(d / "campaign")) << "planned or ran jobs";
  if (!HasFailure()) fs::remove_all(d);
}

}  // namespace
}  // namespace sdhcal::robust
