// Trivent's selection (SDHCAL/EventBuilder, TriventProcessor::FillTimes and processCollection)
// on synthetic time distributions whose answers follow from its rules, each beside what the
// toolkit's peak builder does with the same hits where the two differ.
#include "io/trivent_builder.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "io/raw_daq_decode.h"
#include "tests/io/raw_pad_hits.h"

namespace sdhcal {
namespace {

using raw::BuildEvents;
using raw::BuildTriventEvents;
using raw::RawEventConfig;
using raw::RawPadHit;
using raw::TriventConfig;

using testing::AddHits;

// An early noise hit, so that the earliest bin is not the one an event starts from (Trivent
// leaves the earliest bin out of the window that reaches it; see EarliestBinIsLeftOut).
std::vector<RawPadHit> WithEarlyNoise() {
  std::vector<RawPadHit> hits;
  AddHits(&hits, 10, 1, 1);
  return hits;
}

TEST(TriventBuilder, DefaultsAreTriventXml) {
  const TriventConfig c;
  EXPECT_EQ(c.time_win, 2);
  EXPECT_EQ(c.noise_cut, 3);  // xml/Trivent.xml (the processor's built-in default is 7)
  EXPECT_EQ(c.layer_cut, 3);
  EXPECT_EQ(c.trigger_time, 0);
  EXPECT_NO_THROW(c.Validate());
}

TEST(TriventBuilder, OnePeakTakesTheHitsWithinTheWindow) {
  std::vector<RawPadHit> hits = WithEarlyNoise();
  AddHits(&hits, 100, 10, 5);
  AddHits(&hits, 98, 1, 1);   // in the window
  AddHits(&hits, 102, 2, 2);  // in the window
  AddHits(&hits, 103, 1, 1);  // outside
  const auto events = BuildTriventEvents(hits, TriventConfig{});
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].time, 100u);
  EXPECT_EQ(events[0].hits.size(), 13u);
  for (uint32_t h : events[0].hits) EXPECT_NE(hits[h].time, 103u);
}

TEST(TriventBuilder, BinsBelowTheNoiseCutAndEventsBelowTheLayerCutAreDropped) {
  std::vector<RawPadHit> hits = WithEarlyNoise();
  AddHits(&hits, 100, 2, 2);  // 2 < noiseCut 3
  AddHits(&hits, 200, 6, 2);  // 2 plates < LayerCut 3
  AddHits(&hits, 300, 3, 3);  // exactly at both cuts
  const auto events = BuildTriventEvents(hits, TriventConfig{});
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].time, 300u);
}

// FillTimes walks the bins in time order and compares each with its next neighbour; ours
// takes the largest peak first. 10:4, 12:5, 14:6 hits: Trivent drops 10 (12 is larger),
// then 12 (14 is larger): one event. Ours keeps 14 first, drops 12 (within 2 of 14) and
// keeps 10 (4 ticks from 14): two events.
TEST(TriventBuilder, WalksNeighboursWhereOursTakesTheLargestFirst) {
  std::vector<RawPadHit> hits;
  AddHits(&hits, 1, 1, 1);
  AddHits(&hits, 10, 4, 4);
  AddHits(&hits, 12, 5, 5);
  AddHits(&hits, 14, 6, 6);
  const auto trivent = BuildTriventEvents(hits, TriventConfig{});
  ASSERT_EQ(trivent.size(), 1u);
  EXPECT_EQ(trivent[0].time, 14u);
  EXPECT_EQ(trivent[0].hits.size(), 11u);  // bins 12 … 16: 12 and 14
  const auto peak = BuildEvents(hits, RawEventConfig{});
  ASSERT_EQ(peak.size(), 2u);
  EXPECT_EQ(peak[0].time, 10u);
  EXPECT_EQ(peak[1].time, 14u);
}

// A bin followed within the window by one with as many hits is dropped (the later kept);
// followed by a smaller one, the smaller is dropped and the bin compared with the next.
TEST(TriventBuilder, NeighbourComparisonKeepsTheLaterOnATie) {
  std::vector<RawPadHit> hits = WithEarlyNoise();
  AddHits(&hits, 100, 5, 5);
  AddHits(&hits, 102, 5, 5);
  auto events = BuildTriventEvents(hits, TriventConfig{});
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].time, 102u);
  EXPECT_EQ(BuildEvents(hits, RawEventConfig{})[0].time, 100u);  // ours: the earlier
  hits = WithEarlyNoise();
  AddHits(&hits, 100, 8, 5);
  AddHits(&hits, 101, 3, 3);  // smaller: dropped, then 100 is compared with 102
  AddHits(&hits, 102, 9, 5);  // larger than 100: 100 is dropped
  events = BuildTriventEvents(hits, TriventConfig{});
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].time, 102u);
}

// Both peaks of a pair closer than 2 × timeWin are dropped ("touched"); ours keeps both.
TEST(TriventBuilder, PeaksCloserThanTwiceTheWindowAreBothDropped) {
  std::vector<RawPadHit> hits = WithEarlyNoise();
  AddHits(&hits, 200, 5, 5);
  AddHits(&hits, 203, 8, 5);  // 3 ticks: beyond the window, within 2 × 2
  EXPECT_TRUE(BuildTriventEvents(hits, TriventConfig{}).empty());
  EXPECT_EQ(BuildEvents(hits, RawEventConfig{}).size(), 2u);
  hits = WithEarlyNoise();
  AddHits(&hits, 200, 5, 5);
  AddHits(&hits, 204, 8, 5);  // 4 ticks: not closer than 4, two events
  const auto events = BuildTriventEvents(hits, TriventConfig{});
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].hits.size(), 5u);
  EXPECT_EQ(events[1].hits.size(), 8u);
}

// processCollection steps back from the peak while within the window and not at the first
// bin, then one forward: the earliest bin is left out of a window that reaches it.
TEST(TriventBuilder, EarliestBinIsLeftOut) {
  std::vector<RawPadHit> hits;
  AddHits(&hits, 99, 2, 2, 7);  // the earliest bin, within the window
  AddHits(&hits, 100, 3, 3);
  auto events = BuildTriventEvents(hits, TriventConfig{});
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].hits.size(), 3u);  // not the 2 hits at tick 99
  EXPECT_EQ(BuildEvents(hits, RawEventConfig{})[0].hits.size(), 5u);
  // A peak that is the earliest bin loses its own hits: no event.
  hits.clear();
  AddHits(&hits, 100, 3, 3);
  EXPECT_TRUE(BuildTriventEvents(hits, TriventConfig{}).empty());
}

TEST(TriventBuilder, NoHitIsInTwoEventsAndEventsAreInTimeOrder) {
  std::vector<RawPadHit> hits = WithEarlyNoise();
  for (uint32_t t = 100; t < 1000; t += 50) AddHits(&hits, t, 4 + t % 7, 4);
  const auto events = BuildTriventEvents(hits, TriventConfig{});
  ASSERT_EQ(events.size(), 18u);
  std::vector<int> used(hits.size(), 0);
  for (size_t e = 0; e < events.size(); ++e) {
    if (e > 0) {
      EXPECT_LT(events[e - 1].time, events[e].time);
    }
    for (uint32_t h : events[e].hits) ++used[h];
  }
  for (int u : used) EXPECT_LE(u, 1);
}

// A hit whose frame BCID is after the DIF's has a negative Streamout time: Trivent builds
// nothing from that readout. A time of −1 is allowed.
TEST(TriventBuilder, ReadoutWithANegativeTimeGivesNoEvent) {
  std::vector<RawPadHit> hits = WithEarlyNoise();
  AddHits(&hits, 100, 5, 5);
  RawPadHit late;
  late.plate = 1;
  late.frame_after_dif = true;
  late.time = raw::kBcidModulo - 2;  // −2 ticks
  hits.push_back(late);
  EXPECT_TRUE(BuildTriventEvents(hits, TriventConfig{}).empty());
  hits.back().time = raw::kBcidModulo - 1;  // −1 tick
  EXPECT_EQ(BuildTriventEvents(hits, TriventConfig{}).size(), 1u);
}

TEST(TriventBuilder, TriggerTimeLeavesLaterHitsOut) {
  std::vector<RawPadHit> hits = WithEarlyNoise();
  AddHits(&hits, 100, 5, 5);
  AddHits(&hits, 500, 5, 5);
  TriventConfig c;
  EXPECT_EQ(BuildTriventEvents(hits, c).size(), 2u);
  c.trigger_time = 300;
  const auto events = BuildTriventEvents(hits, c);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].time, 100u);
}

TEST(TriventBuilder, EmptyInputGivesNoEvent) {
  EXPECT_TRUE(BuildTriventEvents({}, TriventConfig{}).empty());
}

TEST(TriventBuilder, ValidateNamesTheFlag) {
  TriventConfig c;
  c.noise_cut = 0;
  try {
    c.Validate();
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("--trivent_noise_cut"), std::string::npos) << e.what();
  }
  c = TriventConfig{};
  c.time_win = -1;
  EXPECT_THROW(c.Validate(), std::invalid_argument);
  c = TriventConfig{};
  c.trigger_time = -1;
  EXPECT_THROW(c.Validate(), std::invalid_argument);
}

}  // namespace
}  // namespace sdhcal
