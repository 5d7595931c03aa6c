// Round trips CSV <-> HDF5 and streaming of files larger than one read batch.
#include "io/hit_io.h"

#include <gtest/gtest.h>

#include <chrono>
#include <random>
#include <thread>

#include "io/csv_hits.h"
#include "io/hdf5_hits.h"
#include "tests/test_files.h"

namespace sdhcal {
namespace {

using sdhcal::testing::ReadText;
using sdhcal::testing::ScratchDir;

RunMetadata SampleMetadata() {
  RunMetadata m;
  m.Set("run", "730");
  m.Set("particle", "pi-");
  m.Set("energy_gev", "40");
  m.Set("seed", "12345");
  m.Set("model", "default");
  return m;
}

// Events with distinct pads, sorted by (k, j, i), numbered with gaps.
std::vector<Event> RandomEvents(int n_events, int max_hits, uint64_t seed, bool with_segment) {
  std::mt19937_64 rng(seed);
  const Geometry g;
  std::vector<Event> events(n_events);
  uint64_t number = 3;
  for (auto& e : events) {
    e.run = 730;
    e.event = number;
    number += 1 + rng() % 3;
    const int n = 1 + static_cast<int>(rng() % max_hits);
    std::vector<int> pads;
    for (int h = 0; h < n; ++h) pads.push_back(static_cast<int>(rng() % g.NumPads()));
    std::sort(pads.begin(), pads.end());
    pads.erase(std::unique(pads.begin(), pads.end()), pads.end());
    for (int p : pads) {
      Hit hit;
      hit.i = p % 96;
      hit.j = (p / 96) % 96;
      hit.k = p / (96 * 96);
      hit.threshold = 1 + rng() % 3;
      hit.segment = with_segment ? static_cast<int32_t>(rng() % 20) - 1 : -1;
      e.hits.push_back(hit);
    }
  }
  return events;
}

void WriteAll(const std::string& path, const std::vector<Event>& events, bool with_segment) {
  auto w = CreateHitWriter(path, SampleMetadata(), with_segment);
  for (const auto& e : events) w->Write(e);
  w->Close();
}

std::vector<Event> ReadAll(const std::string& path, RunMetadata* meta = nullptr) {
  auto r = OpenHitReader(path, Geometry());
  if (meta) *meta = r->metadata();
  std::vector<Event> out;
  Event e;
  while (r->Next(&e)) out.push_back(e);
  return out;
}

void ExpectSameEvents(const std::vector<Event>& a, const std::vector<Event>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t e = 0; e < a.size(); ++e) {
    EXPECT_EQ(a[e].event, b[e].event);
    EXPECT_EQ(a[e].run, b[e].run);
    ASSERT_EQ(a[e].hits, b[e].hits) << "event " << a[e].event;
  }
}

// HDF5 stamps object headers with their creation time unless told not to: the same events
// written a second apart must still give the same bytes (outputs are deterministic).
TEST(HitIoTest, Hdf5BytesDependOnlyOnTheContent) {
  const auto dir = ScratchDir();
  const auto events = RandomEvents(20, 30, 5, true);
  WriteAll((dir / "a.h5").string(), events, true);
  std::this_thread::sleep_for(std::chrono::milliseconds(1100));
  WriteAll((dir / "b.h5").string(), events, true);
  EXPECT_EQ(ReadText(dir / "a.h5"), ReadText(dir / "b.h5"));
}

TEST(HitIoTest, CsvRoundTripKeepsEventsAndMetadata) {
  const auto dir = ScratchDir();
  const auto events = RandomEvents(50, 40, 1, true);
  WriteAll((dir / "a.csv").string(), events, true);
  RunMetadata meta;
  ExpectSameEvents(events, ReadAll((dir / "a.csv").string(), &meta));
  EXPECT_EQ(meta, SampleMetadata());
  EXPECT_EQ(ReadText(dir / "a.csv").substr(0, 14), "# run=730\n# pa");
}

TEST(HitIoTest, Hdf5RoundTripKeepsEventsMetadataAndEmptyEvents) {
  const auto dir = ScratchDir();
  auto events = RandomEvents(30, 40, 2, false);
  events[4].hits.clear();  // an event with no hits survives in HDF5
  WriteAll((dir / "a.h5").string(), events, false);
  RunMetadata meta;
  ExpectSameEvents(events, ReadAll((dir / "a.h5").string(), &meta));
  EXPECT_EQ(meta, SampleMetadata());
}

TEST(HitIoTest, CsvToHdf5ToCsvIsByteIdentical) {
  const auto dir = ScratchDir();
  for (bool seg : {false, true}) {
    const auto events = RandomEvents(200, 100, 3, seg);
    WriteAll((dir / "a.csv").string(), events, seg);
    {
      auto r = OpenHitReader((dir / "a.csv").string(), Geometry());
      auto w = CreateHitWriter((dir / "b.h5").string(), r->metadata(), r->has_segment());
      Event e;
      while (r->Next(&e)) w->Write(e);
      w->Close();
    }
    {
      auto r = OpenHitReader((dir / "b.h5").string(), Geometry());
      EXPECT_EQ(r->has_segment(), seg);
      auto w = CreateHitWriter((dir / "c.csv").string(), r->metadata(), r->has_segment());
      Event e;
      while (r->Next(&e)) w->Write(e);
      w->Close();
    }
    EXPECT_EQ(ReadText(dir / "a.csv"), ReadText(dir / "c.csv")) << "segment=" << seg;
  }
}

TEST(HitIoTest, Hdf5StreamsFilesLargerThanOneBatch) {
  const auto dir = ScratchDir();
  // More events than one batch holds, and enough hits to need several hit batches.
  const int n_events = static_cast<int>(kHdf5BatchEvents) + 3000;
  auto events = RandomEvents(n_events, 260, 4, true);
  // One event alone larger than the hit budget of a batch is read on its own.
  Event& big = events[n_events / 2];
  big.hits.clear();
  for (int k = 0; k < 48; ++k)
    for (int j = 0; j < 96; ++j)
      for (int i = 0; i < 96; ++i)
        if ((i + j + k) % 2 == 0) big.hits.push_back(Hit{uint8_t(i), uint8_t(j), uint8_t(k), 1, 0});
  size_t total = 0;
  for (const auto& e : events) total += e.hits.size();
  ASSERT_GT(total, kHdf5BatchHits * 2);
  WriteAll((dir / "big.h5").string(), events, true);
  ExpectSameEvents(events, ReadAll((dir / "big.h5").string()));
}

TEST(HitIoTest, CsvStreamsFilesLargerThanTheReadBuffer) {
  const auto dir = ScratchDir();
  const auto events = RandomEvents(3000, 300, 5, false);  // about 7 MB of text
  WriteAll((dir / "big.csv").string(), events, false);
  ASSERT_GT(std::filesystem::file_size(dir / "big.csv"), 4u << 20);
  ExpectSameEvents(events, ReadAll((dir / "big.csv").string()));
}

TEST(HitIoTest, UnknownExtensionIsAnError) {
  EXPECT_THROW(OpenHitReader("/tmp/x.txt", Geometry()), std::exception);
  EXPECT_FALSE(IsHitFile("x.root"));
  EXPECT_TRUE(IsHitFile("x.h5"));
}

TEST(HitIoTest, UnclosedWriterLeavesNothingBehind) {
  const auto dir = ScratchDir();
  for (const char* name : {"x.csv", "x.h5"}) {
    auto w = CreateHitWriter((dir / name).string(), SampleMetadata(), false);
    w->Write(RandomEvents(1, 5, 6, false)[0]);
    w.reset();  // destroyed without Close(): as when a later stage throws
  }
  EXPECT_TRUE(sdhcal::testing::ListDir(dir).empty());
}

}  // namespace
}  // namespace sdhcal
