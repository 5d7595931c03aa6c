// reco/spill_clock.h: a gap between triggers above 5 s starts a spill, the time in spill is
// counted from the spill's first event, a short step back (a raw readout's events, latest
// first) stays in the spill and a clock that goes back by more starts one.
#include "reco/spill_clock.h"

#include <gtest/gtest.h>

namespace sdhcal {
namespace {

constexpr int64_t kSecond = 1000000000;

TEST(SpillClockTest, GapsAboveFiveSecondsStartSpills) {
  SpillClock clock;
  const struct {
    int64_t time_ns;
    int64_t spill;
    double t;
  } cases[] = {
      {100 * kSecond, 0, 0.0},
      {100 * kSecond + 200, 0, 2e-7},                 // one BCID later
      {104 * kSecond, 0, 4.0},                        // 4 s gaps stay in the spill
      {108 * kSecond, 0, 8.0},
      {113 * kSecond, 0, 13.0},                       // exactly 5 s: not above
      {118 * kSecond + 1, 1, 0.0},                    // 5 s and 1 ns: a new spill
      {119 * kSecond + 1, 1, 1.0},
      {119 * kSecond - 2000000 + 1, 1, 0.998},        // 2 ms back: a raw readout's earlier event
      {118 * kSecond + 1 - 1000000, 1, -0.001},       // before the spill's first event read
      {10 * kSecond, 2, 0.0},                         // the clock went back 108 s
  };
  for (const auto& c : cases) {
    const SpillPosition p = clock.Next(c.time_ns);
    EXPECT_EQ(p.spill, c.spill) << c.time_ns;
    EXPECT_NEAR(p.time_in_spill_s, c.t, 1e-9) << c.time_ns;
  }
  clock.Reset();
  EXPECT_EQ(clock.Next(500 * kSecond).spill, 0);
}

TEST(SpillClockTest, ConfigIsChecked) {
  SpillClockConfig c;
  EXPECT_NO_THROW(c.Validate());
  c.new_spill_gap_s = 0;
  EXPECT_THROW(c.Validate(), std::invalid_argument);
}

}  // namespace
}  // namespace sdhcal
