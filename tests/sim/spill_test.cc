// sim/spill.h: without spills the events are those of the simulation before the option (no
// time, the same hits); with them each event has a time on the spill clock, the spills are
// apart by more than the recipe's 5 s, and the efficiency falls as documented.
#include "sim/spill.h"

#include <gtest/gtest.h>

#include "sim/simulator.h"

namespace sdhcal {
namespace {

TEST(SpillTest, OffByDefaultAndTheShowersDoNotChange) {
  SimConfig off;
  off.beam.energy_gev = 30;
  off.seed = 5;
  EXPECT_FALSE(off.spill.enabled());
  SimConfig on = off;
  on.spill.length_s = 9;
  on.spill.particles = 20;
  on.spill.efficiency_loss = 0;  // a clock without loss: the same hits, with times
  const Simulator a(off, Geometry{}), b(on, Geometry{});
  SimEvent x, y;
  for (uint64_t e = 0; e < 40; ++e) {
    a.Generate(e, &x);
    b.Generate(e, &y);
    EXPECT_FALSE(x.event.time_ns.has_value());
    ASSERT_TRUE(y.event.time_ns.has_value());
    EXPECT_EQ(x.event.hits, y.event.hits) << e;
    EXPECT_EQ(*y.event.time_ns % 200, 0);  // the DAQ's 200 ns clock
  }
  EXPECT_EQ(a.Metadata().Find("spill_length_s"), nullptr);
  EXPECT_EQ(b.Metadata().Get("spill_length_s"), "9");
}

TEST(SpillTest, ClockAndEfficiencyModel) {
  sim::SpillConfig c;
  c.length_s = 9;
  c.particles = 100;
  c.gap_s = 30;
  c.efficiency_loss = 0.1;
  const sim::SpillTime first = sim::SpillTimeOf(c, 1, 0), last = sim::SpillTimeOf(c, 1, 99);
  const sim::SpillTime next = sim::SpillTimeOf(c, 1, 100);
  EXPECT_EQ(first.spill, 0);
  EXPECT_EQ(next.spill, 1);
  EXPECT_GE(first.time_in_spill_s, 0.0);
  EXPECT_LT(first.time_in_spill_s, 0.09);
  EXPECT_GT(last.time_in_spill_s, 8.91);
  EXPECT_GT(next.time_ns - last.time_ns, 5000000000LL);  // the recipe's spill separator
  EXPECT_DOUBLE_EQ(sim::SpillEfficiencyFactor(c, 0), 1.0);
  EXPECT_DOUBLE_EQ(sim::SpillEfficiencyFactor(c, 4.5), 0.95);
  EXPECT_DOUBLE_EQ(sim::SpillEfficiencyFactor(c, 9), 0.9);
  c.loss_time_s = 2;  // saturating: most of the loss early, the same loss at the end
  EXPECT_GT(1 - sim::SpillEfficiencyFactor(c, 4.5), 0.08);
  EXPECT_NEAR(sim::SpillEfficiencyFactor(c, 9), 0.9, 1e-12);
  c.gap_s = 4;  // not above the 5 s that separate spills
  EXPECT_THROW(c.Validate(), std::invalid_argument);
}

}  // namespace
}  // namespace sdhcal
