// What the limits of docs/ROBUSTNESS.md ("Limits set by the tool") cost at their worst: the
// largest accepted inputs run within bounded memory and time, and the examples of issue 16
// (class 7), refused, cost almost nothing. Each run is measured with /usr/bin/time (peak
// RSS, wall time); the figures are printed for the documentation.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "core/geometry.h"
#include "io/hdf5_common.h"
#include "io/lcio_sio.h"
#include "tests/robustness/hostile_files.h"
#include "tests/robustness/robust_files.h"

namespace sdhcal::robust {
namespace {

struct Cost {
  int status = -1;
  double rss_mib = 0, seconds = 0;
  std::string output;
};

// Runs `sdhcal ARGS` under /usr/bin/time.
Cost Measure(const fs::path& dir, const std::string& args) {
  Cost c;
  const fs::path stats = dir / "time.txt";
  c.status = testing::RunCommand("/usr/bin/time -f '%M %e' -o " + stats.string() + " " +
                                     SDHCAL_BINARY + " " + args,
                                 &c.output);
  // The last line is "%M %e" (a failed command has "Command exited with …" before it).
  std::ifstream in(stats);
  std::string line, last;
  while (std::getline(in, line)) {
    if (!line.empty()) last = line;
  }
  double kib = 0;
  std::sscanf(last.c_str(), "%lf %lf", &kib, &c.seconds);
  c.rss_mib = kib / 1024;
  fs::remove(stats);
  return c;
}

// The bound is checked where it means something (see kMemoryIsTheTools); the figure is
// printed either way.
#define ExpectRssBelow(rss, mib) \
  do {                           \
    if (kMemoryIsTheTools) {     \
      EXPECT_LT(rss, mib);       \
    }                            \
  } while (0)

void Print(const char* what, const Cost& c) {
  std::printf("%-62s exit %d, %6.1f MiB, %5.2f s\n", what, c.status, c.rss_mib, c.seconds);
}

std::string Reco(const fs::path& d, const std::string& input) {
  return "reco --threads=2 --input=" + (d / input).string() + " --features=" +
         (d / "f.csv").string();
}

TEST(InputLimitsCostTest, Hdf5ChunksAtTheLimit) {
  const fs::path d = testing::ScratchDir();
  WriteHits(d / "ours.h5", SmallEvents(100000, 10), true);
  fs::copy_file(d / "ours.h5", d / "worst.h5");
  H5Edit(d / "worst.h5", [](hid_t f) {
    for (const char* name : {"/hits/i", "/hits/j", "/hits/k", "/hits/threshold"}) {
      hostile::Rechunk(f, name, hdf5::kMaxChunkBytes);
    }
    hostile::Rechunk(f, "/hits/segment", hdf5::kMaxChunkBytes / 4);
    hostile::Rechunk(f, "/events/event", hdf5::kMaxChunkBytes / 8);
    hostile::Rechunk(f, "/events/first_hit", hdf5::kMaxChunkBytes / 8);
  });
  const Cost ours = Measure(d, Reco(d, "ours.h5"));
  Print("reco, 1e5 events x 10 hits, our chunks (256 Ki hits)", ours);
  const Cost worst = Measure(d, Reco(d, "worst.h5"));
  Print("reco, the same with 4 MiB gzip chunks on every column", worst);
  EXPECT_EQ(ours.status, 0) << ours.output;
  EXPECT_EQ(worst.status, 0) << worst.output;
  ExpectRssBelow(worst.rss_mib, 200);
  ExpectRssBelow(worst.rss_mib, ours.rss_mib + 64);  // 7 columns x one 4 MiB chunk, plus inflation
  // The example of the issue: 2^29-entry gzip chunks (512 MiB each), refused before reading.
  WriteHits(d / "bomb.h5", SmallEvents(20, 10), true);
  H5Edit(d / "bomb.h5", [](hid_t f) { hostile::Rechunk(f, "/hits/i", 1u << 29, 1); });
  const Cost bomb = Measure(d, Reco(d, "bomb.h5"));
  Print("reco, 20 events with 2^29-entry gzip chunks (refused)", bomb);
  EXPECT_EQ(bomb.status, 1);
  ExpectRssBelow(bomb.rss_mib, 64);
  EXPECT_LT(bomb.seconds, 2.0);
}

TEST(InputLimitsCostTest, SlcioRecordsAtTheLimit) {
  const fs::path d = testing::ScratchDir();
  std::vector<hostile::CraftedEvent> events(100);
  for (int e = 0; e < 100; ++e) {
    events[e].event = e;
    for (uint8_t h = 0; h < 10; ++h) events[e].hits.push_back({h, 1, 2, 1, 0});
  }
  // A run-header record of 64 MiB (uncompressed), then the events.
  const uint32_t padding = lcio::kMaxRecordBodyBytes - 4096;
  hostile::WriteCraftedSlcio(d / "worst.slcio", {{"run", "7"}}, events, true, 7, padding);
  const Cost worst = Measure(d, Reco(d, "worst.slcio"));
  Print("reco, a 64 MiB run-header record, then 100 events", worst);
  EXPECT_EQ(worst.status, 0) << worst.output;
  ExpectRssBelow(worst.rss_mib, 200);
  // The example of the issue: 1 MB of compressed zeros claiming 1 GiB (cost 1.06 GB).
  hostile::WriteZeroRecord(d / "bomb.slcio", "LCRunHeader", (1u << 30) - 1024);
  const Cost bomb = Measure(d, Reco(d, "bomb.slcio"));
  Print("reco, 1 MB record inflating to 1 GiB (refused)", bomb);
  EXPECT_EQ(bomb.status, 1);
  ExpectRssBelow(bomb.rss_mib, 64);
  EXPECT_LT(bomb.seconds, 2.0);
}

TEST(InputLimitsCostTest, SeparationAtTheHistogramLimit) {
  const fs::path d = testing::ScratchDir();
  std::string rows = kFeaturesHeader;
  for (int e = 0; e < 1000; ++e) {
    const bool pion = e % 2;
    const int tracks = e == 1 ? 1000 : pion ? 3 : 0;
    rows += "7," + std::to_string(e) + (pion ? ",pi-" : ",e-") + ",10,5000,5000,0,0,0,0,0,0," +
            std::to_string(tracks) + ",5\n";
  }
  testing::WriteText(d / "worst.csv", rows);
  const std::string out = (d / "sep").string();
  const Cost worst = Measure(d, "separation --features=" + (d / "worst.csv").string() +
                                    " --output_dir=" + out);
  uintmax_t bytes = 0;
  for (const auto& e : fs::directory_iterator(out)) bytes += fs::file_size(e.path());
  Print("separation, one event with 1000 tracks", worst);
  std::printf("  outputs: %.0f KiB\n", bytes / 1024.0);
  EXPECT_EQ(worst.status, 0) << worst.output;
  ExpectRssBelow(worst.rss_mib, 100);
  EXPECT_LT(worst.seconds, 10);
  EXPECT_LT(bytes, 4u << 20);
  // The example of the issue: ntracks = 1e8 (ran for minutes at 5 GB, wrote 3 GB).
  testing::WriteText(d / "bomb.csv", kFeaturesHeader + "7,0,pi-,10,100,60,30,10,0,0,0,0," +
                                         "100000000,5\n");
  const Cost bomb = Measure(d, "separation --features=" + (d / "bomb.csv").string() +
                                   " --output_dir=" + (d / "sep2").string());
  Print("separation, one row with ntracks = 1e8 (refused)", bomb);
  EXPECT_EQ(bomb.status, 1);
  ExpectRssBelow(bomb.rss_mib, 64);
  EXPECT_FALSE(fs::exists(d / "sep2"));
}

}  // namespace
}  // namespace sdhcal::robust
