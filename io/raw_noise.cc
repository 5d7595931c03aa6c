#include "io/raw_noise.h"

#include <algorithm>

#include "core/config_check.h"

namespace sdhcal::raw {

void CountOutsideEvents(const std::vector<RawPadHit>& hits, const std::vector<BuiltEvent>& events,
                        int layer_offset, const Geometry& geometry, NoiseCounts* counts) {
  std::vector<bool> in_event(hits.size(), false);
  for (const BuiltEvent& e : events) {
    for (const uint32_t n : e.hits) in_event[n] = true;
  }
  uint64_t latest = 0;
  bool any = false;
  for (size_t n = 0; n < hits.size(); ++n) {
    const RawPadHit& h = hits[n];
    if (!h.frame_after_dif) {
      latest = std::max<uint64_t>(latest, h.time);
      any = true;
    }
    if (in_event[n] || !h.on_pad) continue;
    const int i = h.i - 1, j = h.j - 1, k = h.plate - 1 + layer_offset;
    if (!geometry.Contains(i, j, k)) continue;
    ++counts->pads[{k, i, j}];
  }
  ++counts->readouts;
  if (any) counts->ticks += latest + 1;
}

void NoiseMapConfig::Validate() const {
  const RangeCheck r("noise map settings");
  r.AboveUpTo(pad_hz, 0, 1e9, "pad_hz (--noise_pad_hz)");
  r.AboveUpTo(asic_hz, 0, 1e9, "asic_hz (--noise_asic_hz)");
}

std::vector<NoisyChannel> FindNoisy(const NoiseCounts& counts, const Geometry& geometry,
                                    const NoiseMapConfig& config) {
  config.Validate();
  std::vector<NoisyChannel> noisy;
  const double seconds = counts.Seconds();
  if (!(seconds > 0)) return noisy;
  std::map<std::pair<int, int>, uint64_t> asics;  // (k, ASIC) -> hits
  for (const auto& [pad, n] : counts.pads) {
    const auto [k, i, j] = pad;
    const int a = geometry.Asic(i, j);
    asics[{k, a}] += n;
    const double rate = static_cast<double>(n) / seconds;
    if (rate > config.pad_hz) noisy.push_back({false, k, i, j, a, n, rate});
  }
  for (const auto& [asic, n] : asics) {
    const double rate = static_cast<double>(n) / seconds;
    if (rate > config.asic_hz) noisy.push_back({true, asic.first, 0, 0, asic.second, n, rate});
  }
  return noisy;
}

}  // namespace sdhcal::raw
