#include "io/trivent_builder.h"

#include <algorithm>
#include <bitset>
#include <cstdint>
#include <iterator>
#include <map>
#include <set>

#include "core/config_check.h"
#include "io/raw_daq_decode.h"

namespace sdhcal::raw {
namespace {

// Streamout's timestamp: DIF BCID − frame BCID as a signed number (the frames of one readout
// share the DIF's clock, so a negative time means the frame's BCID is after the DIF's).
int64_t StreamoutTime(const RawPadHit& h) {
  return h.frame_after_dif ? int64_t{h.time} - int64_t{kBcidModulo} : int64_t{h.time};
}

// FillTimes, first loop: the bins walked in order, each compared with its next neighbour.
void DropBins(const TriventConfig& c, std::map<int64_t, int>* times) {
  bool drop_first = false;
  auto it = times->begin();
  while (it != times->end()) {
    bool drop = it->second < c.noise_cut;
    if (!drop) {
      const auto next = std::next(it);
      // (Trivent also compares the last bin with end(), which is undefined; no neighbour.)
      if (next != times->end() && next->first - it->first <= c.time_win) {
        if (next->second >= it->second) {
          drop = true;
        } else {
          times->erase(next);
          continue;  // this bin again, against its new neighbour
        }
      }
    }
    if (!drop) {
      ++it;
    } else if (it == times->begin()) {
      drop_first = true;  // Trivent erases the first bin only after the walk
      ++it;
    } else {
      it = times->erase(it);
    }
  }
  if (drop_first) times->erase(times->begin());
}

// FillTimes, second loop: both bins of a pair closer than 2 × time_win are "touched".
void DropTouched(const TriventConfig& c, std::map<int64_t, int>* times) {
  std::set<int64_t> touched;
  for (auto it = times->begin(); it != times->end() && std::next(it) != times->end(); ++it) {
    const auto next = std::next(it);
    if (next->first - it->first < 2 * int64_t{c.time_win}) {
      touched.insert(it->first);
      touched.insert(next->first);
    }
  }
  for (const int64_t t : touched) times->erase(t);
}

}  // namespace

void TriventConfig::Validate() const {
  const RangeCheck r("Trivent event-building settings");
  r.Int(time_win, 0, 1000, "time_win (--trivent_time_win)");
  r.Int(noise_cut, 1, 1000000, "noise_cut (--trivent_noise_cut)");
  r.Int(layer_cut, 1, 255, "layer_cut (--trivent_layer_cut)");
  r.Int(trigger_time, 0, kBcidModulo - 1, "trigger_time (--trivent_trigger_time)");
}

std::vector<BuiltEvent> BuildTriventEvents(const std::vector<RawPadHit>& hits,
                                           const TriventConfig& config) {
  std::map<int64_t, int> times;                     // Trivent's Times: hits per bin
  std::map<int64_t, std::vector<uint32_t>> by_bin;  // its RawHits: the hits of each bin
  for (const RawPadHit& h : hits) {
    // processCollection: one hit earlier than −1 tick drops the readout's hits.
    if (StreamoutTime(h) < -1) return {};
  }
  for (uint32_t n = 0; n < hits.size(); ++n) {
    const int64_t t = StreamoutTime(hits[n]);
    if (config.trigger_time != 0 && t > config.trigger_time) continue;  // beyond the trigger
    ++times[t];
    by_bin[t].push_back(n);
  }
  DropBins(config, &times);
  DropTouched(config, &times);
  const int64_t w = config.time_win;
  std::vector<BuiltEvent> events;
  for (const auto& [t, count] : times) {
    const auto middle = by_bin.find(t);
    if (middle == by_bin.end()) continue;  // taken by an earlier event
    // Trivent steps back while within the window and not at the first bin, then one
    // forward: the first bin is left out even when it lies within the window.
    auto before = middle;
    while (middle->first - before->first <= w && before != by_bin.begin()) --before;
    ++before;
    auto after = middle;
    while (after != by_bin.end() && after->first - middle->first <= w) ++after;
    std::bitset<256> plates;
    for (auto b = before; b != after; ++b) {
      for (const uint32_t n : b->second) plates.set(hits[n].plate);
    }
    if (plates.count() < static_cast<size_t>(config.layer_cut)) continue;
    BuiltEvent event{hits[middle->second.front()].time, {}};
    for (auto b = before; b != after;) {
      event.hits.insert(event.hits.end(), b->second.begin(), b->second.end());
      b = by_bin.erase(b);
    }
    std::sort(event.hits.begin(), event.hits.end());
    events.push_back(std::move(event));
  }
  // A bin at −1 tick (time 2^24 − 1) is built first but numbered last: the events go out in
  // increasing time, as event numbers must increase.
  std::stable_sort(events.begin(), events.end(),
                   [](const BuiltEvent& a, const BuiltEvent& b) { return a.time < b.time; });
  return events;
}

}  // namespace sdhcal::raw
