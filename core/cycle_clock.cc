#include "core/cycle_clock.h"

#include <chrono>

namespace sdhcal {

double CycleClockTicksPerSecond() {
  static const double rate = [] {
    using Clock = std::chrono::steady_clock;
    const auto t0 = Clock::now();
    const uint64_t c0 = CycleClockNow();
    // Long enough that the two clocks' reading costs (< 1 µs) are below 1e-4 of it.
    auto t1 = t0;
    while (t1 - t0 < std::chrono::milliseconds(20)) t1 = Clock::now();
    const uint64_t c1 = CycleClockNow();
    return static_cast<double>(c1 - c0) / std::chrono::duration<double>(t1 - t0).count();
  }();
  return rate;
}

}  // namespace sdhcal
