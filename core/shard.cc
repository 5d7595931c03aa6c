#include "core/shard.h"

#include <charconv>
#include <stdexcept>

#include "core/printable.h"

namespace sdhcal {

std::pair<uint64_t, uint64_t> Shard::Range(uint64_t total) const {
  // 128-bit products: I · total does not overflow for any event count.
  const auto at = [&](uint64_t i) {
    return static_cast<uint64_t>(static_cast<unsigned __int128>(i) * total / count);
  };
  return {at(index), at(index + 1)};
}

std::string Shard::ToString() const { return std::to_string(index) + "/" + std::to_string(count); }

Shard ParseShard(std::string_view text) {
  const auto fail = [&]() -> Shard {
    throw std::invalid_argument("--shard must be I/N with 0 <= I < N <= " +
                                std::to_string(kMaxShards) + ", got '" + Printable(text) + "'");
  };
  const size_t slash = text.find('/');
  if (slash == std::string_view::npos) return fail();
  Shard s;
  const char* b = text.data();
  const char* e = b + text.size();
  auto r = std::from_chars(b, b + slash, s.index);
  if (r.ec != std::errc() || r.ptr != b + slash || slash == 0) return fail();
  r = std::from_chars(b + slash + 1, e, s.count);
  if (r.ec != std::errc() || r.ptr != e || slash + 1 == text.size()) return fail();
  if (s.count < 1 || s.count > kMaxShards || s.index >= s.count) return fail();
  return s;
}

}  // namespace sdhcal
