#include "reco/bit_counters.h"

#include <gtest/gtest.h>

#include <random>
#include <vector>

namespace sdhcal {
namespace {

// CountAtLeast against counting each bit position one by one, for thresholds on the
// vectorised path (4 … 7) and off it, lane counts on and off it, and sparse and dense masks.
TEST(BitCounters, CountAtLeastMatchesCountingEachBit) {
  std::mt19937_64 rng(99);
  std::vector<uint64_t> scratch;
  int checked_set = 0, checked_clear = 0;
  for (const int lanes : {1, 2, 4, 8, 12}) {
    for (const int threshold : {1, 2, 3, 4, 5, 7, 8, 12, 20}) {
      for (int trial = 0; trial < 20; ++trial) {
        const int n_masks = 40;
        std::vector<uint64_t> masks(static_cast<size_t>(n_masks) * lanes);
        const int density = trial % 4;  // AND of 0 … 3 random words: 1/2 … 1/16 of bits set
        for (uint64_t& m : masks) {
          m = rng();
          for (int d = 0; d < density; ++d) m &= rng();
        }
        // A subset of the masks, in a scrambled order, some repeated.
        std::vector<int> index;
        const int m = static_cast<int>(rng() % 35);
        for (int q = 0; q < m; ++q) index.push_back(static_cast<int>(rng() % n_masks));
        std::vector<uint64_t> out(lanes, 0xDEADBEEF);
        CountAtLeast(masks.data(), lanes, index.data(), m, threshold, &scratch, out.data());
        for (int l = 0; l < lanes; ++l) {
          for (int b = 0; b < 64; ++b) {
            int count = 0;
            for (const int q : index) count += (masks[q * lanes + l] >> b) & 1;
            const bool expected = count >= threshold;
            ASSERT_EQ(((out[l] >> b) & 1) != 0, expected)
                << "lanes " << lanes << " threshold " << threshold << " lane " << l << " bit " << b;
            (expected ? checked_set : checked_clear)++;
          }
        }
      }
    }
  }
  EXPECT_GT(checked_set, 1000);
  EXPECT_GT(checked_clear, 1000);
}

}  // namespace
}  // namespace sdhcal
