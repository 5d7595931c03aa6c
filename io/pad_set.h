// A reusable set of pads for the "same pad twice in one event" check: one bit per pad,
// cleared by walking the event's hits, so the cost is O(hits), not O(pads), or, when the
// event has at least one hit per 8 words (an 80 GeV shower), by one fill, which is cheaper.
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "core/event.h"
#include "core/geometry.h"

namespace sdhcal {

class PadSet {
 public:
  explicit PadSet(const Geometry& g)
      : nx_(g.n_pads_x), ny_(g.n_pads_y), bits_((g.NumPads() + 63) / 64, 0) {}
  /// Inserts the pad; returns false when it was already present.
  bool Insert(const Hit& h) {
    const uint32_t idx = (uint32_t(h.k) * ny_ + h.j) * nx_ + h.i;
    uint64_t& word = bits_[idx >> 6];
    const uint64_t bit = uint64_t{1} << (idx & 63);
    if (word & bit) return false;
    word |= bit;
    return true;
  }
  /// The bits, one per pad index (k · n_pads_y + j) · n_pads_x + i, for a caller that sets
  /// them itself (the fast CSV path); Clear must still see every pad set.
  uint64_t* words() { return bits_.data(); }
  /// Removes every pad of `hits` (which must be the pads inserted since the last Clear).
  void Clear(const std::vector<Hit>& hits) {
    if (hits.size() * 8 >= bits_.size()) {
      std::fill(bits_.begin(), bits_.end(), 0);
      return;
    }
    for (const Hit& h : hits) bits_[((uint32_t(h.k) * ny_ + h.j) * nx_ + h.i) >> 6] = 0;
  }

 private:
  uint32_t nx_, ny_;
  std::vector<uint64_t> bits_;
};

}  // namespace sdhcal
