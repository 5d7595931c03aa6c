// A charged particle crossing an active gap: the interface between the particle transport
// (cascade, EM showers) and the GRPC digitiser.
#pragma once

#include <cstdint>

namespace sdhcal::sim {

struct GapCrossing {
  int32_t segment = -1;    ///< truth segment id (0-based within the event)
  int32_t layer = 0;       ///< gap index k, 0-based
  float x_cm = 0;          ///< crossing point in the gap plane, cm
  float y_cm = 0;
  float ionisation = 1.f;  ///< primary ionisation relative to a perpendicular MIP (dE/dx ratio × path factor)
};

}  // namespace sdhcal::sim
