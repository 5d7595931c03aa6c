// Test-only: hits of a raw readout at chosen ticks and plates, the input of the event
// builders (io/raw_event_builder.h, io/trivent_builder.h).
#pragma once

#include <cstdint>
#include <vector>

#include "io/raw_event_builder.h"

namespace sdhcal::testing {

/// Appends `n` hits at tick `time` on plates first, first + 1, … (cycling through `plates`).
inline void AddHits(std::vector<raw::RawPadHit>* hits, uint32_t time, int n, int plates,
                    int first = 1) {
  for (int h = 0; h < n; ++h) {
    raw::RawPadHit p;
    p.time = time;
    p.plate = static_cast<uint8_t>(first + h % plates);
    p.threshold = 1;
    hits->push_back(p);
  }
}

}  // namespace sdhcal::testing
