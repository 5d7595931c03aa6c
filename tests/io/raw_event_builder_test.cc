// Time clustering on synthetic time distributions with known answers.
#include "io/raw_event_builder.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "tests/io/raw_pad_hits.h"

namespace sdhcal {
namespace {

using raw::BuildEvents;
using raw::RawEventConfig;
using raw::RawPadHit;

using testing::AddHits;

TEST(RawEventBuilder, OnePeakTakesTheHitsWithinTheWindow) {
  std::vector<RawPadHit> hits;
  AddHits(&hits, 100, 10, 5);
  AddHits(&hits, 98, 1, 1);   // in the window
  AddHits(&hits, 102, 2, 2);  // in the window
  AddHits(&hits, 103, 1, 1);  // outside
  const auto events = BuildEvents(hits, RawEventConfig{});
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].time, 100u);
  EXPECT_EQ(events[0].hits.size(), 13u);
  for (uint32_t h : events[0].hits) EXPECT_NE(hits[h].time, 103u);
}

TEST(RawEventBuilder, OfTwoPeaksWithinTheWindowTheLargerIsKept) {
  std::vector<RawPadHit> hits;
  AddHits(&hits, 200, 5, 5);
  AddHits(&hits, 202, 8, 5);  // larger, 2 ticks later
  auto events = BuildEvents(hits, RawEventConfig{});
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].time, 202u);
  EXPECT_EQ(events[0].hits.size(), 13u);
  // Three ticks apart they are two events.
  hits.clear();
  AddHits(&hits, 200, 5, 5);
  AddHits(&hits, 203, 8, 5);
  events = BuildEvents(hits, RawEventConfig{});
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].time, 200u);  // in time order
  EXPECT_EQ(events[1].time, 203u);
  // Largest first: the 203 peak takes 201 … 205, the 200 peak keeps 198 … 200.
  EXPECT_EQ(events[0].hits.size(), 5u);
  EXPECT_EQ(events[1].hits.size(), 8u);
}

TEST(RawEventBuilder, EqualPeaksKeepTheEarlier) {
  std::vector<RawPadHit> hits;
  AddHits(&hits, 51, 6, 3);
  AddHits(&hits, 50, 6, 3);
  const auto events = BuildEvents(hits, RawEventConfig{});
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].time, 50u);
  EXPECT_EQ(events[0].hits.size(), 12u);
}

TEST(RawEventBuilder, NoiseCut) {
  std::vector<RawPadHit> hits;
  AddHits(&hits, 10, 2, 2);  // below noise_cut = 3
  AddHits(&hits, 20, 3, 3);  // at it
  auto events = BuildEvents(hits, RawEventConfig{});
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].time, 20u);
  RawEventConfig strict;
  strict.noise_cut = 7;
  EXPECT_TRUE(BuildEvents(hits, strict).empty());
}

TEST(RawEventBuilder, LayerCut) {
  std::vector<RawPadHit> hits;
  AddHits(&hits, 10, 9, 2);  // 9 hits on 2 plates: not an event
  AddHits(&hits, 30, 3, 3);  // 3 hits on 3 plates: an event
  auto events = BuildEvents(hits, RawEventConfig{});
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].time, 30u);
  RawEventConfig loose;
  loose.layer_cut = 2;
  EXPECT_EQ(BuildEvents(hits, loose).size(), 2u);
}

TEST(RawEventBuilder, ARejectedPeakLeavesItsHitsToItsNeighbour) {
  std::vector<RawPadHit> hits;
  AddHits(&hits, 100, 9, 1);      // the largest peak, one plate
  AddHits(&hits, 101, 1, 1, 20);  // with this hit: 2 plates, rejected by the layer cut
  AddHits(&hits, 103, 4, 4, 10);  // 3 ticks away: its own peak, 4 plates
  const auto events = BuildEvents(hits, RawEventConfig{});
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].time, 103u);
  EXPECT_EQ(events[0].hits.size(), 5u);  // the hit at 101 was not removed by the rejected peak
}

TEST(RawEventBuilder, EmptyAndValidation) {
  EXPECT_TRUE(BuildEvents({}, RawEventConfig{}).empty());
  RawEventConfig c;
  c.layer_cut = 0;
  EXPECT_THROW(c.Validate(), std::invalid_argument);
  c = RawEventConfig{};
  c.time_window = -1;
  try {
    c.Validate();
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("--raw_time_window"), std::string::npos);
  }
}

}  // namespace
}  // namespace sdhcal
