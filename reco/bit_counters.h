// Bit-parallel counting: for every bit position of a few 64-bit lanes, how many of a set of
// masks have that bit set, compared with a threshold. Used by the indexed (z, y) transform
// (second_transform.h) to count, for all θ′ samples at once, the points in hot bins.
#pragma once

#include <cstdint>
#include <vector>

namespace sdhcal {

/// out[l] (l < lanes) gets bit b set when at least `threshold` (≥ 1) of the m masks
/// masks[index[q] · lanes + l], q < m, have bit b set. *scratch is a caller-owned buffer.
/// Bit-sliced binary counters, with a vectorised path for threshold 4 … 7 and lanes a
/// multiple of 4.
void CountAtLeast(const uint64_t* masks, int lanes, const int* index, int m, int threshold,
                  std::vector<uint64_t>* scratch, uint64_t* out);

}  // namespace sdhcal
