#include "io/raw_event_builder.h"

#include <algorithm>
#include <bitset>
#include <numeric>
#include <set>

#include "core/config_check.h"

namespace sdhcal::raw {

void RawEventConfig::Validate() const {
  const RangeCheck r("raw event-building settings");
  r.Int(time_window, 0, 1000, "time_window (--raw_time_window)");
  r.Int(noise_cut, 1, 1000000, "noise_cut (--raw_noise_cut)");
  r.Int(layer_cut, 1, 255, "layer_cut (--raw_layer_cut)");
}

std::vector<BuiltEvent> BuildEvents(const std::vector<RawPadHit>& hits,
                                    const RawEventConfig& config) {
  // Hit indices in time order; the histogram is the runs of equal times.
  std::vector<uint32_t> order(hits.size());
  std::iota(order.begin(), order.end(), 0u);
  std::stable_sort(order.begin(), order.end(),
                   [&](uint32_t a, uint32_t b) { return hits[a].time < hits[b].time; });
  struct Bin {
    uint32_t time;
    uint32_t count;
  };
  std::vector<Bin> candidates;
  for (size_t n = 0; n < order.size();) {
    size_t m = n;
    while (m < order.size() && hits[order[m]].time == hits[order[n]].time) ++m;
    if (m - n >= static_cast<size_t>(config.noise_cut)) {
      candidates.push_back({hits[order[n]].time, static_cast<uint32_t>(m - n)});
    }
    n = m;
  }
  // Largest first, earlier on a tie: a candidate within the window of a kept one is dropped.
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const Bin& a, const Bin& b) { return a.count > b.count; });
  const int64_t w = config.time_window;
  std::set<int64_t> kept;
  std::vector<uint32_t> peaks;
  for (const Bin& c : candidates) {
    const auto near = kept.lower_bound(int64_t{c.time} - w);
    if (near != kept.end() && *near <= int64_t{c.time} + w) continue;
    kept.insert(c.time);
    peaks.push_back(c.time);
  }
  std::vector<bool> used(hits.size(), false);
  std::vector<BuiltEvent> events;
  const auto by_time = [&](uint32_t index, int64_t t) { return int64_t{hits[index].time} < t; };
  for (const uint32_t t : peaks) {
    const auto first = std::lower_bound(order.begin(), order.end(), int64_t{t} - w, by_time);
    BuiltEvent event{t, {}};
    std::bitset<256> plates;
    for (auto it = first; it != order.end() && int64_t{hits[*it].time} <= int64_t{t} + w; ++it) {
      if (used[*it]) continue;
      event.hits.push_back(*it);
      plates.set(hits[*it].plate);
    }
    if (plates.count() < static_cast<size_t>(config.layer_cut)) continue;
    for (const uint32_t h : event.hits) used[h] = true;
    std::sort(event.hits.begin(), event.hits.end());
    events.push_back(std::move(event));
  }
  std::sort(events.begin(), events.end(),
            [](const BuiltEvent& a, const BuiltEvent& b) { return a.time < b.time; });
  return events;
}

}  // namespace sdhcal::raw
