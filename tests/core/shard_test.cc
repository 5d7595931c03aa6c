// core/shard: the N ranges of a shard split cover every event exactly once, in order, with
// sizes that differ by at most one.
#include "core/shard.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <stdexcept>

namespace sdhcal {
namespace {

TEST(ShardTest, RangesPartitionTheEvents) {
  for (uint64_t total : {0ull, 1ull, 2ull, 7ull, 190ull, 1000003ull}) {
    for (uint64_t n : {1ull, 2ull, 3ull, 7ull, 64ull}) {
      uint64_t next = 0, smallest = UINT64_MAX, largest = 0;
      for (uint64_t i = 0; i < n; ++i) {
        const auto [first, last] = Shard{i, n}.Range(total);
        EXPECT_EQ(first, next) << total << " events, shard " << i << "/" << n;
        ASSERT_LE(first, last);
        next = last;
        smallest = std::min(smallest, last - first);
        largest = std::max(largest, last - first);
      }
      EXPECT_EQ(next, total);
      EXPECT_LE(largest - smallest, 1u);
    }
  }
  // No overflow near the top of the range.
  const auto [a, b] = Shard{99999, 100000}.Range(UINT64_MAX);
  EXPECT_LT(a, b);
  EXPECT_EQ(b, UINT64_MAX);
}

TEST(ShardTest, ParsesAndRefuses) {
  const Shard s = ParseShard("2/5");
  EXPECT_EQ(s.index, 2u);
  EXPECT_EQ(s.count, 5u);
  EXPECT_EQ(s.ToString(), "2/5");
  EXPECT_TRUE(ParseShard("0/1").whole());
  for (const char* bad :
       {"", "/", "1/", "/2", "2/2", "0/0", "1/0", "a/3", "1", "-1/3", "1/3x", " 1/3", "0/100001"}) {
    EXPECT_THROW(ParseShard(bad), std::invalid_argument) << bad;
  }
}

}  // namespace
}  // namespace sdhcal
