// Issue 16, classes 3 and 4 (and the "same input listed twice" of class 9): a command's
// outputs appear all together or not at all (a failed output, a signal before or between the
// renames), and two outputs, an output and an input, or two inputs that are the same file are
// refused however they are named.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "io/atomic_file.h"
#include "io/input_error.h"
#include "io/output_transaction.h"
#include "tests/robustness/robust_files.h"

namespace sdhcal::robust {
namespace {

using testing::ListDir;

std::string RunIn(const std::string& args, const fs::path& dir, int* status) {
  std::string a = args;
  for (size_t p; (p = a.find("{d}")) != std::string::npos;) a.replace(p, 3, dir.string());
  const RunResult r = RunSdhcal(a, 60);
  *status = r.status;
  return r.output;
}

struct SetCase {
  std::string name;
  std::string args;
  std::string message;
};

void PrintTo(const SetCase& c, std::ostream* os) { *os << c.name; }

class OutputSetTest : public ::testing::TestWithParam<SetCase> {};

// Every case fails on one output; none of the others may be left behind.
TEST_P(OutputSetTest, NothingIsLeftWhenOneOutputFails) {
  const SetCase& c = GetParam();
  const fs::path dir = testing::ScratchDir();
  WriteHits(dir / "in.h5", SmallEvents(5));
  fs::create_directories(dir / "rep" / "summary.json");  // a directory where a file goes
  int status = 0;
  // Features and constants for the report case.
  if (c.name.rfind("Report", 0) == 0) {
    ASSERT_EQ(0,
              (RunIn("simulate --events=300 --energy=20 --output={d}/s.h5", dir, &status), status));
    ASSERT_EQ(0, (RunIn("reco --input={d}/s.h5 --features={d}/f.csv", dir, &status), status));
    ASSERT_EQ(0, (RunIn("calibrate --features={d}/f.csv --method=standard --linearity_degree=0 "
                        "--output={d}/std.json",
                        dir, &status),
                  status));
    ASSERT_EQ(
        0,
        (RunIn(
             "calibrate --features={d}/f.csv --method=ht --linearity_degree=0 --output={d}/ht.json",
             dir, &status),
         status));
  }
  const std::vector<std::string> before = ListDir(dir), rep_before = ListDir(dir / "rep");
  const std::string out = RunIn(c.args, dir, &status);
  EXPECT_NE(status, 0) << out;
  EXPECT_LT(status, 124) << out;
  EXPECT_NE(out.find(c.message), std::string::npos) << out;
  EXPECT_EQ(ListDir(dir), before) << out;
  EXPECT_EQ(ListDir(dir / "rep"), rep_before) << out;
  if (!HasFailure()) fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(
    Commands, OutputSetTest,
    ::testing::Values(
        SetCase{"RecoTracksToFullDisk",
                "reco --input={d}/in.h5 --features={d}/feat.csv --tracks=/dev/full",
                "/dev/full: write failed"},
        SetCase{"RecoFeaturesToFullDisk",
                "reco --input={d}/in.h5 --features=/dev/full --tracks={d}/tr.csv",
                "/dev/full: write failed"},
        SetCase{"SimulateTruthToFullDisk",
                "simulate --events=3 --output={d}/hits.csv --truth=/dev/full",
                "/dev/full: write failed"},
        SetCase{"SimulateHitsIntoMissingFolder",
                "simulate --events=3 --output={d}/no/such/hits.csv --truth={d}/truth.csv",
                "no/such/hits.csv"},
        SetCase{"EffmapIntoAFileAsFolder", "effmap --input={d}/in.h5 --output_dir={d}/in.h5/x",
                "in.h5"},
        SetCase{"ReportOneTargetIsADirectory",
                "report --features={d}/f.csv --standard={d}/std.json --ht={d}/ht.json "
                "--output_dir={d}/rep --bootstrap=0",
                "summary.json"}),
    [](const auto& info) { return info.param.name; });

class SameFileTest : public ::testing::TestWithParam<SetCase> {};

TEST_P(SameFileTest, RefusedByIdentityNotByName) {
  const SetCase& c = GetParam();
  const fs::path dir = testing::ScratchDir();
  WriteHits(dir / "in.h5", SmallEvents(5));
  WriteHits(dir / "in.csv", SmallEvents(5));
  fs::create_symlink(dir / "x.csv", dir / "link.csv");  // dangling until x.csv exists
  fs::create_hard_link(dir / "in.h5", dir / "hard.csv");
  const std::vector<std::string> before = ListDir(dir);
  const auto in_csv = fs::file_size(dir / "in.csv");
  int status = 0;
  const std::string out = RunIn(c.args, dir, &status);
  EXPECT_NE(status, 0) << out;
  EXPECT_LT(status, 124) << out;
  EXPECT_NE(out.find(c.message), std::string::npos) << out;
  EXPECT_EQ(ListDir(dir), before) << out;
  EXPECT_EQ(fs::file_size(dir / "in.csv"), in_csv) << "an input was overwritten";
  if (!HasFailure()) fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(
    Commands, SameFileTest,
    ::testing::Values(
        SetCase{"FeaturesAndTracksSameName",
                "reco --input={d}/in.h5 --features={d}/x.csv --tracks={d}/x.csv",
                "each output needs its own file"},
        SetCase{"FeaturesAndTracksSpelledDifferently",
                "reco --input={d}/in.h5 --features={d}/x.csv --tracks={d}/./sub/../x.csv",
                "each output needs its own file"},
        SetCase{"TracksThroughASymlink",
                "reco --input={d}/in.h5 --features={d}/x.csv --tracks={d}/link.csv",
                "each output needs its own file"},
        SetCase{"FeaturesOverTheInput", "reco --input={d}/in.csv --features={d}/in.csv",
                "is also an output"},
        SetCase{"FeaturesOverAHardLinkOfTheInput", "reco --input={d}/in.h5 --features={d}/hard.csv",
                "is the same file as the output"},
        SetCase{"SimulateHitsAndTruthSame",
                "simulate --events=3 --output={d}/x.csv --truth={d}/x.csv", "the same file"},
        SetCase{"SameInputTwice", "reco --input={d}/in.h5,{d}/in.h5 --features={d}/f.csv",
                "is given twice as an input"},
        SetCase{"SameInputSpelledDifferently",
                "reco --input={d}/in.csv,{d}/./in.csv --features={d}/f.csv",
                "is given twice as an input"},
        SetCase{"SameInputThroughAHardLink",
                "reco --input={d}/in.h5,{d}/hard.csv --features={d}/f.csv",
                "is given twice as an input"},
        SetCase{"SimulateTruthThroughASymlink",
                "simulate --events=3 --output={d}/x.csv --truth={d}/link.csv",
                "each output needs its own file"}),
    [](const auto& info) { return info.param.name; });

// A signal between two renames of a transaction removes the renamed file too.
TEST(AllOrNothingTest, SignalBetweenRenamesRemovesEveryOutput) {
  const fs::path dir = testing::ScratchDir();
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    InstallCleanupSignalHandlers();
    internal::SetAfterRenameHook([](size_t renamed) {
      if (renamed == 1) raise(SIGTERM);
    });
    OutputTransaction outputs;
    WriteFileAtomically((dir / "a.txt").string(), "first\n");
    WriteFileAtomically((dir / "b.txt").string(), "second\n");
    outputs.Commit();
    _exit(0);  // not reached: the signal ends the child
  }
  int wstatus = 0;
  ASSERT_EQ(waitpid(pid, &wstatus, 0), pid);
  ASSERT_TRUE(WIFEXITED(wstatus));
  EXPECT_EQ(WEXITSTATUS(wstatus), 128 + SIGTERM);
  EXPECT_TRUE(ListDir(dir).empty()) << ListDir(dir).size() << " files left";
  fs::remove_all(dir);
}

// A rename that fails inside Commit (here the second output's temporary file vanishes after
// the first rename) names the file it could not rename and removes every output. (The
// message once read a path out of the staged list after clearing it: AddressSanitizer found
// it when two test runs shared a folder.)
TEST(AllOrNothingTest, FailedRenameNamesTheFileAndRemovesEveryOutput) {
  static fs::path dir;
  dir = testing::ScratchDir();
  internal::SetAfterRenameHook([](size_t renamed) {
    if (renamed != 1) return;
    for (const auto& e : fs::directory_iterator(dir)) {
      if (e.path().filename() != "a.txt") fs::remove(e.path());
    }
  });
  std::string message;
  {
    OutputTransaction outputs;
    WriteFileAtomically((dir / "a.txt").string(), "first\n");
    WriteFileAtomically((dir / "b.txt").string(), "second\n");
    try {
      outputs.Commit();
    } catch (const OutputError& e) {
      message = e.what();
    }
  }
  internal::SetAfterRenameHook(nullptr);
  EXPECT_NE(message.find((dir / "b.txt").string() + ": cannot rename into place"),
            std::string::npos)
      << message;
  EXPECT_TRUE(ListDir(dir).empty()) << ListDir(dir).size() << " files left";
  fs::remove_all(dir);
}

// The signals named in issue 16 and the other terminating ones, sent while `simulate` writes.
class SignalTest : public ::testing::TestWithParam<int> {};

TEST_P(SignalTest, InterruptedRunLeavesNothing) {
  const int sig = GetParam();
  const fs::path dir = testing::ScratchDir();
  const std::string out = (dir / "hits.csv").string(), truth = (dir / "truth.csv").string();
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const std::string o = "--output=" + out, t = "--truth=" + truth;
    execl(SDHCAL_BINARY, SDHCAL_BINARY, "simulate", "--events=200000", "--energy=50", "--threads=1",
          o.c_str(), t.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  // Wait until the run has created its temporary files, then interrupt it.
  for (int i = 0; i < 200 && ListDir(dir).size() < 2; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  EXPECT_GE(ListDir(dir).size(), 2u) << "the run never started writing";
  kill(pid, sig);
  int wstatus = 0;
  ASSERT_EQ(waitpid(pid, &wstatus, 0), pid);
  ASSERT_TRUE(WIFEXITED(wstatus)) << "killed by signal " << WTERMSIG(wstatus);
  EXPECT_EQ(WEXITSTATUS(wstatus), 128 + sig);
  EXPECT_TRUE(ListDir(dir).empty()) << ListDir(dir).size() << " files left";
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Signals, SignalTest,
                         ::testing::Values(SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGUSR1, SIGUSR2,
                                           SIGPIPE, SIGALRM),
                         [](const auto& info) { return "Signal" + std::to_string(info.param); });

}  // namespace
}  // namespace sdhcal::robust
