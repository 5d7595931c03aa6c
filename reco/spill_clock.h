// The time in spill of each event (issue 33, part 2), the collaboration's recipe: a new
// spill starts when the gap between two triggers exceeds 5 s, and an event's time in spill is
// its trigger time less that of its spill's first event. `sdhcal reco` writes the result as
// the features' `spill` and `time_in_spill_s` columns (docs/FORMAT.md, "Features").
#pragma once

#include <cstdint>
#include <optional>

namespace sdhcal {

/// Features columns written by reco when its inputs carry event times, in this order.
inline constexpr const char* kSpillColumn = "spill";
inline constexpr const char* kTimeInSpillColumn = "time_in_spill_s";

struct SpillClockConfig {
  double new_spill_gap_s = 5.0;  ///< a gap between triggers above this starts a spill, s

  /// Throws std::invalid_argument unless new_spill_gap_s is in (0, 10^5].
  void Validate() const;
};

/// One event's place in its spill.
struct SpillPosition {
  int64_t spill = 0;           ///< 0-based, counted from the first event fed
  /// Since the spill's first event, s. Slightly negative (by up to a readout's span, a few
  /// ms) for the events of a raw spill's first readout that precede the one read first.
  double time_in_spill_s = 0;
};

/// Feeds events in their order (stateful; one per input file).
class SpillClock {
 public:
  explicit SpillClock(SpillClockConfig config = {}) : config_(config) {}

  /// The next event's position from its absolute time (ns). A step back from the previous
  /// event's time longer than the gap (a clock reset) also starts a spill; a shorter one (a
  /// raw readout's events, latest first) does not.
  SpillPosition Next(int64_t time_ns);
  /// Forgets every event fed (the next one opens spill 0).
  void Reset() { previous_ns_.reset(); }

 private:
  SpillClockConfig config_;
  std::optional<int64_t> previous_ns_;
  int64_t spill_start_ns_ = 0;
  int64_t spill_ = -1;
};

}  // namespace sdhcal
