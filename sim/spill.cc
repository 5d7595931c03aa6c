#include "sim/spill.h"

#include <cmath>

#include "core/config_check.h"
#include "core/random.h"

namespace sdhcal::sim {
namespace {

// The arrival jitter's own stream: the shower's stream (seed, event) stays untouched.
constexpr uint64_t kSpillStreamSalt = 0x5350494C4C54494Dull;  // "SPILLTIM"
constexpr int64_t kClockNs = 200;                              // the DAQ's BCID period

}  // namespace

void SpillConfig::Validate() const {
  const RangeCheck r("simulation settings");
  r.Closed(length_s, 0, 100, "spill.length_s (--spill_length_s)");
  if (!enabled()) return;
  r.Int(particles, 1, 1000000000, "spill.particles (--spill_particles)");
  r.AboveUpTo(gap_s, 5, 100000, "spill.gap_s (--spill_gap_s, above the 5 s spill separator)");
  r.Closed(efficiency_loss, 0, 0.9, "spill.efficiency_loss (--spill_efficiency_loss)");
  r.Closed(loss_time_s, 0, 1000, "spill.loss_time_s (--spill_loss_time_s)");
}

SpillTime SpillTimeOf(const SpillConfig& c, uint64_t seed, uint64_t event_number) {
  SpillTime t;
  const uint64_t per_spill = static_cast<uint64_t>(c.particles);
  t.spill = static_cast<int64_t>(event_number / per_spill);
  const uint64_t slot = event_number % per_spill;
  Rng rng(seed ^ kSpillStreamSalt, event_number);
  t.time_in_spill_s = (static_cast<double>(slot) + rng.Uniform()) * c.length_s /
                      static_cast<double>(per_spill);
  const double absolute_s = static_cast<double>(t.spill) * (c.length_s + c.gap_s) +
                            t.time_in_spill_s;
  t.time_ns = std::llround(absolute_s * 1e9 / kClockNs) * kClockNs;
  return t;
}

double SpillEfficiencyFactor(const SpillConfig& c, double t) {
  if (!c.enabled() || c.efficiency_loss == 0) return 1.0;
  double g = t / c.length_s;
  if (c.loss_time_s > 0) {
    g = -std::expm1(-t / c.loss_time_s) / -std::expm1(-c.length_s / c.loss_time_s);
  }
  return 1.0 - c.efficiency_loss * g;
}

}  // namespace sdhcal::sim
