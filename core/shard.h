// One job's share of a large input (`--shard=I/N`, issue 17): shard I of N takes a contiguous
// range of the events of all inputs together, in input order, so that the N outputs laid end
// to end (`sdhcal merge`) are exactly the output of one job.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <utility>

namespace sdhcal {

/// Most shards a run may be split into.
inline constexpr uint64_t kMaxShards = 100000;

struct Shard {
  uint64_t index = 0;  ///< I, 0-based
  uint64_t count = 1;  ///< N; 1 = the whole input

  bool whole() const { return count == 1; }
  /// Events [first, last) of `total` (0-based, over all inputs in order): shard I gets
  /// [⌊I·total/N⌋, ⌊(I+1)·total/N⌋), so sizes differ by at most one and every event is in
  /// exactly one shard.
  std::pair<uint64_t, uint64_t> Range(uint64_t total) const;
  /// "I/N".
  std::string ToString() const;
};

/// Parses "I/N" (0 <= I < N <= kMaxShards). Throws std::invalid_argument naming --shard,
/// the valid range and the text given.
Shard ParseShard(std::string_view text);

}  // namespace sdhcal
