#include "reco/stage_times.h"

namespace sdhcal {

const char* RecoStageTimes::Name(int stage) {
  static constexpr const char* kNames[kStages] = {
      "clustering",  "isolation", "profile",       "zx fill", "zx peaks", "zy index",
      "peak points", "confirm",   "clean and fit", "growth",  "accept",   "features"};
  return stage >= 0 && stage < kStages ? kNames[stage] : "?";
}

double RecoStageTimes::MicrosecondsPerEvent(int stage) const {
  if (events <= 0 || stage < 0 || stage >= kStages) return 0;
  return 1e6 * static_cast<double>(ticks[stage]) / CycleClockTicksPerSecond() /
         static_cast<double>(events);
}

}  // namespace sdhcal
