// A run simulated as beam spills (issue 33, part 2; docs/SIMULATION.md, "Spills"): each event
// gets a trigger time on a spill clock, and the GRPC pad efficiency falls with the time in
// the spill, so that the time-in-spill correction (calib/time_correction.h) can be checked
// against truth.
//
// The model: spill s holds events s·P … s·P + P − 1 (P = particles per spill, event numbers
// as simulated); event m of a spill arrives at t = (m + u)·T/P, u uniform in [0, 1) (its own
// random stream, so the shower is the same with or without spills), T the spill length. The
// trigger time is s·(T + gap) + t, on the DAQ's 200 ns clock. Every avalanche's probability is
// multiplied by 1 − L·g(t), L = efficiency_loss, with g(t) = t/T (loss_time_s = 0) or
// (1 − e^(−t/τ)) / (1 − e^(−T/τ)) for a charge-up that saturates with time constant τ: the
// resistive plates charge up under the beam faster than they drain, so the gas gain and
// with it the efficiency fall during the spill and recover in the gap.
#pragma once

#include <cstdint>

namespace sdhcal::sim {

struct SpillConfig {
  double length_s = 0;  ///< spill length T, s; 0 = no spills (events carry no time)
  int64_t particles = 2000;  ///< triggers per spill P (a spill is P consecutive events)
  /// Beam-off time between spills, s; above the 5 s that separates spills in the recipe.
  double gap_s = 40;
  /// L: relative loss of the pad efficiency at the end of a spill (0 … 0.9). The
  /// collaboration's figures (issue 33): 20 GeV electrons lose about 23 % of their hits 9 s
  /// into a spill, 70 GeV pions about 5 % when the intensity doubles; the closure of
  /// docs/CALIBRATION.md takes 0.10.
  double efficiency_loss = 0.10;
  double loss_time_s = 0;  ///< τ of a saturating loss, s; 0 = linear in the time in spill

  bool enabled() const { return length_s > 0; }
  /// Throws std::invalid_argument naming the field and its flag: length_s 0 … 100,
  /// particles 1 … 10^9, gap_s 5 … 10^5 (> 5 s), efficiency_loss 0 … 0.9, loss_time_s 0 … 1000.
  void Validate() const;
};

/// Where an event falls on the spill clock.
struct SpillTime {
  int64_t spill = 0;          ///< 0-based spill index
  double time_in_spill_s = 0;  ///< since the spill's start, s
  int64_t time_ns = 0;        ///< absolute trigger time, ns (a multiple of 200 ns)
};

/// The spill time of event `event_number` of a run with seed `seed` (deterministic).
SpillTime SpillTimeOf(const SpillConfig& config, uint64_t seed, uint64_t event_number);

/// 1 − L·g(t): the factor on the avalanche probability at `time_in_spill_s`.
double SpillEfficiencyFactor(const SpillConfig& config, double time_in_spill_s);

}  // namespace sdhcal::sim
