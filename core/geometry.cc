#include "core/geometry.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "core/event.h"

namespace sdhcal {
namespace {

// "geometry: n_layers (--layers) must be in 1 … 255, got 0".
[[noreturn]] void Fail(const char* field, const char* flag, const std::string& range,
                       const std::string& got) {
  throw std::invalid_argument(std::string("geometry: ") + field + " (--" + flag + ") must be " +
                              range + ", got " + got);
}

void RequireCount(int v, const char* field, const char* flag, int max) {
  if (v < 1 || v > max) Fail(field, flag, "in 1 … " + std::to_string(max), std::to_string(v));
}

void RequireLength(double v, const char* field, const char* flag) {
  if (!(v > 0) || !std::isfinite(v)) Fail(field, flag, "a finite length > 0", FormatDouble(v));
}

}  // namespace

void Geometry::Validate() const {
  RequireCount(n_layers, "n_layers", "layers", 255);
  RequireCount(n_pads_x, "n_pads_x", "pads_x", 255);
  RequireCount(n_pads_y, "n_pads_y", "pads_y", 255);
  RequireCount(asic_pads, "asic_pads", "asic_pads", 255);
  RequireLength(layer_pitch_cm, "layer_pitch_cm", "layer_pitch_cm");
  RequireLength(pad_pitch_cm, "pad_pitch_cm", "pad_pitch_cm");
  RequireLength(absorber_cm, "absorber_cm", "absorber_cm");
  RequireLength(lambda_i_cm, "lambda_i_cm", "lambda_i_cm");
  RequireLength(x0_cm, "x0_cm", "x0_cm");
  for (const double t : thresholds_pc) {
    if (!(t > 0) || !std::isfinite(t)) {
      Fail("thresholds_pc", "thresholds_pc", "three finite charges > 0", FormatDouble(t));
    }
  }
  if (!(thresholds_pc[0] < thresholds_pc[1] && thresholds_pc[1] < thresholds_pc[2])) {
    Fail("thresholds_pc", "thresholds_pc", "increasing",
         FormatDouble(thresholds_pc[0]) + "," + FormatDouble(thresholds_pc[1]) + "," +
             FormatDouble(thresholds_pc[2]));
  }
}

std::string FormatThresholds(const Geometry& g) {
  return FormatDouble(g.thresholds_pc[0]) + "," + FormatDouble(g.thresholds_pc[1]) + "," +
         FormatDouble(g.thresholds_pc[2]);
}

}  // namespace sdhcal
