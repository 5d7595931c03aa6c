// Pads and ASICs left out of an analysis (--mask): the noisy channels and ASICs that
// `sdhcal rawdump --noise_map` finds in a raw run (docs/RAW_DAQ.md, "Noisy channels"), or any
// hand-written list in the same CSV.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/event.h"
#include "core/geometry.h"
#include "io/hit_io.h"

namespace sdhcal {

/// The mask CSV's header. Rows "pad,K,I,J,A,…" (a pad: 0-based layer k, pad i, j; A its
/// ASIC, not read) or "asic,K,,,A,…" (ASIC A = (j / asic_pads) · AsicsX + i / asic_pads of
/// layer K, 0-based); '#' lines are comments; the columns after asic are not read.
inline constexpr const char* kMaskHeader = "kind,k,i,j,asic,hits,rate_hz";

class HitMask {
 public:
  HitMask() = default;
  /// Reads a mask CSV for `geometry`. Throws InputError "FILE:LINE: reason" for a missing
  /// header, a bad kind or number, or a pad or ASIC outside `geometry`.
  static HitMask Load(const std::string& path, const Geometry& geometry);

  /// True when the hit's pad or its ASIC is masked (the hit must be inside the geometry).
  bool Masks(const Hit& h) const {
    const size_t pad = (static_cast<size_t>(h.k) * ny_ + h.j) * nx_ + h.i;
    const size_t asic = static_cast<size_t>(h.k) * asics_per_layer_ +
                        (h.j / asic_pads_) * asics_x_ + h.i / asic_pads_;
    return pads_[pad] || asics_[asic];
  }
  /// The masked ASICs as (layer, ASIC) pairs, in order (effmap treats them as dead).
  const std::vector<std::pair<int, int>>& asics() const { return asic_list_; }
  size_t n_pads() const { return n_pads_; }

 private:
  std::vector<uint8_t> pads_, asics_;
  std::vector<std::pair<int, int>> asic_list_;
  size_t n_pads_ = 0;
  int nx_ = 0, ny_ = 0, asics_x_ = 0, asics_per_layer_ = 0, asic_pads_ = 1;
};

/// A reader that drops the hits `mask` masks from the events of `inner` and counts them
/// (masked_hits()); everything else is passed through.
std::unique_ptr<HitReader> MaskHitReader(std::unique_ptr<HitReader> inner,
                                         std::shared_ptr<const HitMask> mask);

}  // namespace sdhcal
