#include "reco/bit_counters.h"

#include <algorithm>
#include <bit>
#include <cstring>

namespace sdhcal {
namespace {

// Four 64-bit lanes per operation (GCC/Clang vector extension: one AVX2 register, or two
// SSE2 ones).
typedef uint64_t Lanes4 __attribute__((vector_size(32)));

// Counts of 0 … 7 in three bit planes plus an overflow plane, four lanes at a time.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__)
__attribute__((target_clones("avx2", "default")))
#endif
void CountAtLeastThreePlanes(const uint64_t* masks, int lanes, const int* index, int m,
                             int threshold, uint64_t* out) {
  for (int l0 = 0; l0 < lanes; l0 += 4) {
    Lanes4 p0 = {}, p1 = {}, p2 = {}, overflow = {};
    for (int q = 0; q < m; ++q) {
      Lanes4 carry;
      std::memcpy(&carry, masks + static_cast<size_t>(index[q]) * lanes + l0, sizeof carry);
      Lanes4 next = p0 & carry;
      p0 ^= carry;
      carry = next;
      next = p1 & carry;
      p1 ^= carry;
      carry = next;
      next = p2 & carry;
      p2 ^= carry;
      overflow |= next;
    }
    // count ≥ threshold, compared bitwise from the most significant plane down.
    const Lanes4 planes[3] = {p0, p1, p2};
    Lanes4 greater = {}, equal = ~Lanes4{};
    for (int j = 2; j >= 0; --j) {
      if ((threshold >> j) & 1) {
        equal &= planes[j];
      } else {
        greater |= equal & planes[j];
      }
    }
    const Lanes4 result = overflow | greater | equal;
    std::memcpy(out + l0, &result, sizeof result);
  }
}

}  // namespace

void CountAtLeast(const uint64_t* masks, int lanes, const int* index, int m, int threshold,
                  std::vector<uint64_t>* scratch, uint64_t* out) {
  if (threshold <= 0) {
    std::fill_n(out, lanes, ~uint64_t{0});
    return;
  }
  const int n_planes = std::bit_width(static_cast<unsigned>(threshold));  // threshold < 2^n
  if (n_planes == 3 && lanes % 4 == 0) {
    CountAtLeastThreePlanes(masks, lanes, index, m, threshold, out);
    return;
  }
  // planes[j · lanes + l]: bit j of the counts of lane l; planes[n_planes · lanes + l]:
  // counts that overflowed n_planes bits.
  scratch->assign(static_cast<size_t>(n_planes + 1) * lanes, 0);
  uint64_t* planes = scratch->data();
  for (int q = 0; q < m; ++q) {
    const uint64_t* h = masks + static_cast<size_t>(index[q]) * lanes;
    for (int l = 0; l < lanes; ++l) {
      uint64_t carry = h[l];
      for (int j = 0; j < n_planes && carry; ++j) {
        const uint64_t next = planes[j * lanes + l] & carry;
        planes[j * lanes + l] ^= carry;
        carry = next;
      }
      planes[n_planes * lanes + l] |= carry;
    }
  }
  for (int l = 0; l < lanes; ++l) {
    uint64_t greater = 0, equal = ~uint64_t{0};
    for (int j = n_planes - 1; j >= 0; --j) {
      const uint64_t plane = planes[j * lanes + l];
      if ((threshold >> j) & 1) {
        equal &= plane;
      } else {
        greater |= equal & plane;
      }
    }
    out[l] = planes[n_planes * lanes + l] | greater | equal;
  }
}

}  // namespace sdhcal
