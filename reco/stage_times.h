// Where ReconstructEvent spends its time, stage by stage (issue 18: the README's table of
// stage times comes from bench/reco_bench's BM_ReconstructStages). Filled only when the caller
// passes a RecoStageTimes; a null one costs a predictable branch per stage.
#pragma once

#include <cstdint>

#include "core/cycle_clock.h"

namespace sdhcal {

/// Time per stage of ReconstructEvent, summed over the events it was passed to.
struct RecoStageTimes {
  enum Stage {
    kClustering,   ///< 1. clusters, with the hits' layer order
    kIsolation,    ///< 2. isolated MIP candidates
    kProfile,      ///< layer profile, incoming direction, shower start
    kZxFill,       ///< 3. the (z, x) accumulator
    kZxPeaks,      ///< 4. its peaks
    kZyIndex,      ///< the (z, y) transform of all candidates
    kPeakPoints,   ///< per peak: its unused candidates
    kConfirm,      ///< 5. per peak: the (z, y) confirmation
    kCleanAndFit,  ///< 6. cleaning, 7. the fit
    kGrowth,       ///< 6b. growth (and 6c. trimming)
    kAccept,       ///< 8. accepted tracks and their observables
    kFeatures,     ///< 9. per-event features
    kStages
  };
  uint64_t ticks[kStages] = {};  ///< CycleClockNow ticks per stage
  int64_t events = 0;

  /// A short name of the stage, for tables ("clustering", "zx fill", …).
  static const char* Name(int stage);
  /// Mean µs per event of the stage (0 without events).
  double MicrosecondsPerEvent(int stage) const;
};

/// Charges the time between calls to Enter to the stage entered last (so a stage left by
/// `continue` is still charged until the next one starts). Does nothing for a null times.
class StageClock {
 public:
  explicit StageClock(RecoStageTimes* times) : times_(times) {
    if (times_) {
      ++times_->events;
      last_ = CycleClockNow();
    }
  }
  ~StageClock() { Enter(RecoStageTimes::kStages); }
  StageClock(const StageClock&) = delete;
  StageClock& operator=(const StageClock&) = delete;

  void Enter(RecoStageTimes::Stage stage) {
    if (!times_) return;
    const uint64_t now = CycleClockNow();
    if (stage_ < RecoStageTimes::kStages) times_->ticks[stage_] += now - last_;
    last_ = now;
    stage_ = stage;
  }

 private:
  RecoStageTimes* times_;
  RecoStageTimes::Stage stage_ = RecoStageTimes::kStages;  // none yet
  uint64_t last_ = 0;
};

}  // namespace sdhcal
