#include "reco/spill_clock.h"

#include <cmath>
#include <stdexcept>

#include "core/event.h"

namespace sdhcal {

void SpillClockConfig::Validate() const {
  if (!(std::isfinite(new_spill_gap_s) && new_spill_gap_s > 0 && new_spill_gap_s <= 1e5)) {
    throw std::invalid_argument("spill clock: new_spill_gap_s must be in (0, 100000] s, got " +
                                FormatDouble(new_spill_gap_s));
  }
}

SpillPosition SpillClock::Next(int64_t time_ns) {
  // Differences in double seconds: exact enough (ns over 10^5 s) and free of overflow. A
  // raw readout's events come latest first (their numbers grow with the ticks before the
  // readout), so a step back shorter than the gap stays in the spill.
  const double step_s =
      previous_ns_ ? (static_cast<double>(time_ns) - static_cast<double>(*previous_ns_)) / 1e9 : 0;
  const bool fresh = !previous_ns_ || std::abs(step_s) > config_.new_spill_gap_s;
  if (!previous_ns_) spill_ = -1;
  if (fresh) {
    ++spill_;
    spill_start_ns_ = time_ns;
  }
  previous_ns_ = time_ns;
  return {spill_, (static_cast<double>(time_ns) - static_cast<double>(spill_start_ns_)) / 1e9};
}

}  // namespace sdhcal
