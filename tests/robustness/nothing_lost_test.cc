// Nothing lost (issue 9): `reco` accounts for every event of every input (read =
// reconstructed + skipped, per file and in total); an interrupt (SIGINT, SIGTERM) or a full
// disk (a 64 KiB tmpfs, a file-size limit, /dev/full) leaves no partial output under the
// final name, no temporary file, and a message saying what happened.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/mount.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include "io/features_csv.h"
#include "tests/robustness/robust_files.h"

namespace sdhcal::robust {
namespace {

using testing::ListDir;

size_t CountRows(const fs::path& features) {
  size_t n = 0;
  ReadFeatures(features.string(), [&](const EventFeatures&) { ++n; });
  return n;
}

// Events 0 … n-1 where event e has 1 + (e * 37) % 400 hits.
std::vector<Event> VariedEvents(int n) {
  std::vector<Event> events(n);
  for (int e = 0; e < n; ++e) {
    events[e].run = 7;
    events[e].event = static_cast<uint64_t>(e);
    const int hits = 1 + (e * 37) % 400;
    for (int h = 0; h < hits; ++h) {
      events[e].hits.push_back(Hit{static_cast<uint8_t>(h % 96), static_cast<uint8_t>(h / 96),
                                   static_cast<uint8_t>(e % 48), 1, -1});
    }
  }
  return events;
}

TEST(NothingLostTest, EveryEventOfEveryFileIsAccountedFor) {
  const fs::path dir = testing::ScratchDir();
  const std::vector<Event> events = VariedEvents(300);
  const std::vector<std::string> names = {"a.csv", "b.h5", "c.slcio"};
  const size_t cap = 250;
  size_t expect_skipped = 0;
  for (const Event& e : events) expect_skipped += e.hits.size() > cap;
  ASSERT_GT(expect_skipped, 0u);
  std::string inputs;
  for (size_t k = 0; k < names.size(); ++k) {
    // One run per file: reco refuses an event (run, event) read twice (issue 35).
    const std::string& n = names[k];
    RunMetadata meta = Metadata();
    meta.Set("run", std::to_string(7 + k));
    std::vector<Event> run = events;
    for (Event& e : run) e.run = static_cast<int64_t>(7 + k);
    WriteHits(dir / n, run, false, meta);
    if (!inputs.empty()) inputs += ',';
    inputs += (dir / n).string();
  }
  const std::string base = "reco --input=" + inputs + " --features=" +
                           (dir / "f.csv").string() + " --batch_events=64 --threads=2";
  {
    const RunResult r = RunSdhcal(base);
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("900 events read = 900 reconstructed + 0 skipped"),
              std::string::npos)
        << r.output;
    EXPECT_EQ(CountRows(dir / "f.csv"), 900u);
  }
  const RunResult r = RunSdhcal(base + " --max_event_hits=" + std::to_string(cap));
  ASSERT_EQ(r.status, 0) << r.output;
  const size_t skipped = 3 * expect_skipped, reconstructed = 900 - skipped;
  EXPECT_NE(r.output.find("900 events read = " + std::to_string(reconstructed) +
                          " reconstructed + " + std::to_string(skipped) + " skipped"),
            std::string::npos)
      << r.output;
  for (const auto& n : names) {
    EXPECT_NE(r.output.find((dir / n).string() + ": 300 events read, " +
                            std::to_string(300 - expect_skipped) + " reconstructed, " +
                            std::to_string(expect_skipped) + " skipped"),
              std::string::npos)
        << n << "\n" << r.output;
  }
  EXPECT_NE(r.output.find("more skipped events not listed"), std::string::npos) << r.output;
  EXPECT_EQ(CountRows(dir / "f.csv"), reconstructed);
}

// Starts `sdhcal reco` reading from a FIFO, feeds it some events, waits until its temporary
// output exists, then delivers `sig` while reco waits for more input.
void InterruptReco(int sig) {
  const fs::path dir = testing::ScratchDir();
  const fs::path fifo = dir / "in.csv", features = dir / "f.csv", log = dir / "log";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
    dup2(fd, STDOUT_FILENO);
    dup2(fd, STDERR_FILENO);
    const std::string input = "--input=" + fifo.string();
    const std::string out = "--features=" + features.string();
    const std::string tracks = "--tracks=" + (dir / "t.csv").string();
    execl(SDHCAL_BINARY, SDHCAL_BINARY, "reco", input.c_str(), out.c_str(), tracks.c_str(),
          "--batch_events=1", static_cast<char*>(nullptr));
    _exit(127);
  }
  const int w = open(fifo.c_str(), O_WRONLY);  // blocks until reco opens it
  ASSERT_GE(w, 0);
  std::string text = "# run=1\n" + kHitsHeader;
  for (int e = 0; e < 100; ++e) text += std::to_string(e) + ",1,2,3,1\n";
  ASSERT_EQ(write(w, text.data(), text.size()), static_cast<ssize_t>(text.size()));
  // Wait for the temporary outputs (reco has started writing), then interrupt.
  bool started = false;
  for (int t = 0; t < 500 && !started; ++t) {
    size_t temps = 0;
    for (const auto& n : ListDir(dir)) temps += n.find(".tmp.") != std::string::npos;
    started = temps == 2;
    if (!started) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  EXPECT_TRUE(started) << "no temporary outputs appeared";
  std::this_thread::sleep_for(std::chrono::milliseconds(100));  // reco now blocks in read
  kill(pid, sig);
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  close(w);
  ASSERT_TRUE(WIFEXITED(status)) << "killed by signal " << WTERMSIG(status);
  EXPECT_EQ(WEXITSTATUS(status), 128 + sig);
  const std::string said = testing::ReadText(log);
  EXPECT_NE(said.find("interrupted; partial outputs removed"), std::string::npos) << said;
  EXPECT_EQ(ListDir(dir), (std::vector<std::string>{"in.csv", "log"}))
      << "partial or temporary output left behind";
}

TEST(NothingLostTest, SigintLeavesNoPartialOutput) { InterruptReco(SIGINT); }
TEST(NothingLostTest, SigtermLeavesNoPartialOutput) { InterruptReco(SIGTERM); }

// Input large enough that its features and tracks overflow a 64 KiB file system.
fs::path BigInput(const fs::path& dir) {
  const fs::path in = dir / "in.h5";
  WriteHits(in, SmallEvents(5000));
  return in;
}

void ExpectFailedWrite(const RunResult& r, const std::string& output_name, const char* reason) {
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_FALSE(LooksLikeACrash(r.output)) << r.output;
  EXPECT_NE(r.output.find(output_name), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(reason), std::string::npos) << r.output;
}

TEST(NothingLostTest, FullDiskLeavesNoPartialOutput) {
  const fs::path dir = testing::ScratchDir();
  const fs::path in = BigInput(dir);
  const fs::path small = dir / "full";
  fs::create_directories(small);
  if (mount("tmpfs", small.c_str(), "tmpfs", 0, "size=64k") != 0) {
    GTEST_SKIP() << "cannot mount a tmpfs here (needs root): " << std::strerror(errno);
  }
  struct Unmount {
    fs::path p;
    ~Unmount() { umount2(p.c_str(), MNT_DETACH); }
  } unmount{small};
  const RunResult reco = RunSdhcal("reco --input=" + in.string() + " --features=" +
                             (small / "f.csv").string() + " --tracks=" +
                             (small / "t.csv").string());
  ExpectFailedWrite(reco, (small / "f.csv").string(), "No space left on device");
  EXPECT_TRUE(ListDir(small).empty()) << "partial output on the full disk";
  const RunResult convert = RunSdhcal("convert --input=" + in.string() + " --output=" +
                                (small / "copy.h5").string());
  EXPECT_NE(convert.status, 0) << convert.output;
  EXPECT_NE(convert.output.find("copy.h5"), std::string::npos) << convert.output;
  EXPECT_TRUE(ListDir(small).empty()) << "partial HDF5 output on the full disk";
  const RunResult csv = RunSdhcal("convert --input=" + in.string() + " --output=" +
                            (small / "copy.csv").string());
  ExpectFailedWrite(csv, (small / "copy.csv").string(), "No space left on device");
  EXPECT_TRUE(ListDir(small).empty());
}

TEST(NothingLostTest, FileSizeLimitLeavesNoPartialOutput) {
  // The same failure without root: RLIMIT_FSIZE of 16 KiB, SIGXFSZ ignored (write: EFBIG).
  const fs::path dir = testing::ScratchDir();
  const fs::path in = BigInput(dir);
  const fs::path out = dir / "out";
  fs::create_directories(out);
  std::string output;
  const int status = testing::RunCommand(
      "bash -c 'ulimit -f 16; trap \"\" XFSZ; exec timeout 60 " + std::string(SDHCAL_BINARY) +
          " reco --input=" + in.string() + " --features=" + (out / "f.csv").string() + "'",
      &output);
  EXPECT_EQ(status, 1) << output;
  EXPECT_NE(output.find((out / "f.csv").string() + ": write failed: File too large"),
            std::string::npos)
      << output;
  EXPECT_TRUE(ListDir(out).empty()) << "partial output left behind";
}

TEST(NothingLostTest, DevFullIsWrittenDirectlyAndFails) {
  // A device is written in place (renaming a temporary file onto it would replace the
  // device node); /dev/full then reports the full disk.
  struct stat st {};
  if (stat("/dev/full", &st) != 0 || !S_ISCHR(st.st_mode)) GTEST_SKIP() << "no /dev/full";
  const fs::path dir = testing::ScratchDir();
  const fs::path in = BigInput(dir);
  const RunResult r = RunSdhcal("reco --input=" + in.string() + " --features=/dev/full");
  ExpectFailedWrite(r, "/dev/full: write failed", "No space left on device");
  ASSERT_EQ(stat("/dev/full", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode)) << "/dev/full was replaced";
  for (const auto& e : fs::directory_iterator("/dev")) {
    EXPECT_EQ(e.path().filename().string().find("full.tmp."), std::string::npos) << e.path();
  }
}

}  // namespace
}  // namespace sdhcal::robust
