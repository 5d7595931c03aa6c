// Hostile but valid events (issue 9): a layer with every pad fired (9216 hits), an event of
// 10^5 hits, events with zero hits, and a run of 10^5 empty events. Each goes through
// `sdhcal reco` in bounded time and memory, and --max_event_hits skips (and counts) what is
// over the cap.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "io/features_csv.h"
#include "tests/robustness/robust_files.h"

namespace sdhcal::robust {
namespace {

constexpr double kMaxRssMiB = 200;  // issue 9: reco stays under 200 MB whatever the input

// A full layer k: every one of the 96 x 96 pads, thresholds cycling 1, 2, 3.
Event FullLayer(uint64_t number, int k) {
  Event e;
  e.run = 7;
  e.event = number;
  for (int j = 0; j < 96; ++j) {
    for (int i = 0; i < 96; ++i) {
      e.hits.push_back(Hit{static_cast<uint8_t>(i), static_cast<uint8_t>(j),
                           static_cast<uint8_t>(k), static_cast<uint8_t>(1 + (i + j) % 3), -1});
    }
  }
  return e;
}

// `n` distinct pads spread over the whole detector by a fixed pseudo-random permutation.
Event ManyHits(uint64_t number, int n) {
  const uint32_t pads = 48 * 96 * 96;
  Event e;
  e.run = 7;
  e.event = number;
  // h -> (h * 40507 + 17) mod pads is a bijection of 0 … pads-1 (pads = 2^14 * 27, 40507 is
  // odd and not a multiple of 3).
  for (int h = 0; h < n; ++h) {
    const uint32_t p = static_cast<uint32_t>((uint64_t{static_cast<uint32_t>(h)} * 40507 + 17) % pads);
    e.hits.push_back(Hit{static_cast<uint8_t>(p % 96), static_cast<uint8_t>(p / 96 % 96),
                         static_cast<uint8_t>(p / (96 * 96)), static_cast<uint8_t>(1 + h % 3),
                         -1});
  }
  return e;
}

std::vector<EventFeatures> Features(const fs::path& path) {
  std::vector<EventFeatures> rows;
  ReadFeatures(path.string(), [&](const EventFeatures& f) { rows.push_back(f); });
  return rows;
}

std::string Reco(const fs::path& dir, const std::string& input, const std::string& extra = "") {
  return "reco --input=" + (dir / input).string() + " --features=" + (dir / "f.csv").string() +
         " --tracks=" + (dir / "t.csv").string() + " --threads=2 " + extra;
}

TEST(HostileEventsTest, FullLayerAndTenToTheFiveHits) {
  const fs::path dir = testing::ScratchDir();
  std::vector<Event> events = SmallEvents(2);
  events.push_back(FullLayer(2, 20));
  events.push_back(ManyHits(3, 100000));
  events.push_back(SmallEvents(5)[4]);
  WriteHits(dir / "in.h5", events);
  const RunResult r = RunSdhcal(Reco(dir, "in.h5"), 120);
  ASSERT_EQ(r.status, 0) << r.output;
  std::printf("full layer + 1e5-hit event: %.2f s, max child RSS %.0f MiB\n", r.seconds,
              MaxChildRssMiB());
  EXPECT_LT(r.seconds, 60.0);
  EXPECT_NE(r.output.find("5 events read = 5 reconstructed + 0 skipped"), std::string::npos)
      << r.output;
  const auto rows = Features(dir / "f.csv");
  ASSERT_EQ(rows.size(), 5u);
  EXPECT_EQ(rows[2].event, 2u);
  EXPECT_EQ(rows[2].nhit, 9216);
  EXPECT_EQ(rows[2].n1, 3072);
  EXPECT_EQ(rows[2].n2, 3072);
  EXPECT_EQ(rows[2].n3, 3072);
  // One layer is one big cluster: no MIP candidate, so no track.
  EXPECT_EQ(rows[2].ntracks, 0);
  EXPECT_EQ(rows[3].nhit, 100000);
  EXPECT_EQ(rows[3].n1 + rows[3].n2 + rows[3].n3, 100000);
  EXPECT_EQ(rows[4].event, 4u);
  // Under AddressSanitizer the peak RSS is the sanitizer's (`sdhcal version` alone: 188 MiB).
  if (kMemoryIsTheTools) {
    EXPECT_LT(MaxChildRssMiB(), kMaxRssMiB);
  }
}

TEST(HostileEventsTest, CapSkipsAndCountsEventsOverIt) {
  const fs::path dir = testing::ScratchDir();
  std::vector<Event> events = SmallEvents(3);
  events.push_back(FullLayer(3, 0));
  events.push_back(ManyHits(4, 100000));
  events.push_back(SmallEvents(6)[5]);
  WriteHits(dir / "in.csv", events);
  const RunResult r = RunSdhcal(Reco(dir, "in.csv", "--max_event_hits=5000"), 120);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("6 events read = 4 reconstructed + 2 skipped"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("skipped event 3: 9216 hits > --max_event_hits=5000"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("skipped event 4: 100000 hits > --max_event_hits=5000"),
            std::string::npos)
      << r.output;
  const auto rows = Features(dir / "f.csv");
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[2].event, 2u);
  EXPECT_EQ(rows[3].event, 5u);
  EXPECT_LT(r.seconds, 20.0);
}

TEST(HostileEventsTest, ZeroHitEventsAreReconstructedAsEmpty) {
  const fs::path dir = testing::ScratchDir();
  std::vector<Event> events = SmallEvents(4, 5);
  events[0].hits.clear();
  events[2].hits.clear();
  // (A CSV cannot hold an event without hits: it has one row per hit. `convert` says so.)
  for (const char* name : {"in.h5", "in.slcio"}) {
    SCOPED_TRACE(name);
    WriteHits(dir / name, events);
    const RunResult r = RunSdhcal(Reco(dir, name), 60);
    ASSERT_EQ(r.status, 0) << r.output;
    const auto rows = Features(dir / "f.csv");
    ASSERT_EQ(rows.size(), 4u);
    for (int e : {0, 2}) {
      EXPECT_EQ(rows[e].event, static_cast<uint64_t>(e));
      EXPECT_EQ(rows[e].nhit, 0);
      EXPECT_EQ(rows[e].ntracks, 0);
      EXPECT_EQ(rows[e].nht, 0);
    }
    EXPECT_EQ(rows[1].nhit, 5);
  }
  const RunResult r = RunSdhcal("convert --input=" + (dir / "in.h5").string() + " --output=" +
                                (dir / "out.csv").string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("2 of the 4 events have no hits"), std::string::npos) << r.output;
}

TEST(HostileEventsTest, TenToTheFiveEmptyEvents) {
  const fs::path dir = testing::ScratchDir();
  {
    auto w = CreateHitWriter((dir / "in.h5").string(), Metadata(), false);
    Event e;
    e.run = 7;
    for (uint64_t n = 0; n < 100000; ++n) {
      e.event = 2 * n + 1;
      w->Write(e);
    }
    w->Close();
  }
  const RunResult r = RunSdhcal(Reco(dir, "in.h5"), 120);
  ASSERT_EQ(r.status, 0) << r.output;
  std::printf("1e5 empty events: %.2f s, max child RSS %.0f MiB\n", r.seconds, MaxChildRssMiB());
  EXPECT_LT(r.seconds, 30.0);
  EXPECT_NE(r.output.find("100000 events read = 100000 reconstructed + 0 skipped"),
            std::string::npos)
      << r.output;
  uint64_t rows = 0, last = 0;
  bool all_empty = true;
  ReadFeatures((dir / "f.csv").string(), [&](const EventFeatures& f) {
    ++rows;
    last = f.event;
    all_empty &= f.nhit == 0 && f.ntracks == 0;
  });
  EXPECT_EQ(rows, 100000u);
  EXPECT_EQ(last, 199999u);
  EXPECT_TRUE(all_empty);
  // Under AddressSanitizer the peak RSS is the sanitizer's (`sdhcal version` alone: 188 MiB).
  if (kMemoryIsTheTools) {
    EXPECT_LT(MaxChildRssMiB(), kMaxRssMiB);
  }
}

}  // namespace
}  // namespace sdhcal::robust
