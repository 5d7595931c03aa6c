// core/event_numbers.h: each (run, event) once, whatever the order; the file that holds it
// first is returned; consecutive numbers of one file share one span.
#include "core/event_numbers.h"

#include <gtest/gtest.h>

namespace sdhcal {
namespace {

TEST(EventNumbersTest, EachRunAndEventOnce) {
  EventNumbers n;
  for (uint64_t e = 0; e < 100; ++e) EXPECT_EQ(n.Add(7, e, 0), -1) << e;
  EXPECT_EQ(n.Add(7, 0, 1), 0);
  EXPECT_EQ(n.Add(7, 57, 1), 0);
  EXPECT_EQ(n.Add(7, 99, 0), 0);  // twice in the same file, too
  EXPECT_EQ(n.Add(8, 57, 1), -1);  // another run
  EXPECT_EQ(n.Add(7, 100, 1), -1);
  EXPECT_EQ(n.Add(7, 100, 2), 1);
}

TEST(EventNumbersTest, AnyOrderAndGaps) {
  EventNumbers n;
  for (uint64_t e : {10u, 12u, 11u, 5u, 4u, 6u, 20u, 8u, 7u, 9u}) EXPECT_EQ(n.Add(1, e, 0), -1) << e;
  for (uint64_t e = 4; e <= 12; ++e) EXPECT_EQ(n.Add(1, e, 3), 0) << e;
  EXPECT_EQ(n.Add(1, 13, 3), -1);
  EXPECT_EQ(n.Add(1, 3, 3), -1);
  EXPECT_EQ(n.Add(1, 20, 3), 0);
  EXPECT_EQ(n.Add(1, 19, 0), -1);
  EXPECT_EQ(n.Add(1, 19, 3), 0);
  EXPECT_EQ(n.Add(-5, 9223372036854775807u, 0), -1);
  EXPECT_EQ(n.Add(-5, 9223372036854775807u, 1), 0);
}

}  // namespace
}  // namespace sdhcal
