// A cheap clock for timing short stages (issue 18's stage table): the time-stamp counter on
// x86-64, which ticks at a fixed rate whatever the core's clock, else steady_clock's
// nanoseconds. Reading it costs tens of cycles, not the ~20 ns of a clock_gettime call.
#pragma once

#include <cstdint>

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#include <x86intrin.h>
#else
#include <chrono>
#endif

namespace sdhcal {

/// The clock's current count, in ticks (see CycleClockTicksPerSecond).
inline uint64_t CycleClockNow() {
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
  return __rdtsc();
#else
  return static_cast<uint64_t>(std::chrono::duration_cast<std::chrono::nanoseconds>(
                                   std::chrono::steady_clock::now().time_since_epoch())
                                   .count());
#endif
}

/// Ticks of CycleClockNow per second, measured once against steady_clock (over ~20 ms, the
/// first time it is called; thread-safe).
double CycleClockTicksPerSecond();

}  // namespace sdhcal
