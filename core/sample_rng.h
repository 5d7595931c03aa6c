// The random samples of the calibration, fit and report tests and of the calibration
// benchmark (calib/synthetic_features.h): the toolkit's one generator (core/random.h) seeded
// with a raw SplitMix64 state, with the Box–Muller normal and the 1 − U exponential the
// tests' known samples were drawn with (before the generators of fit/ and sim/ became one).
// Keeps those samples, and so the tests' tolerances, exactly as they were. Not for physics:
// the simulation draws from Rng itself.
#pragma once

#include <cmath>
#include <cstdint>

#include "core/random.h"

namespace sdhcal::testing {

class SampleRng {
 public:
  explicit SampleRng(uint64_t seed) : rng_(Rng::FromState(seed)) {}
  double Uniform() { return rng_.Uniform(); }
  uint64_t Below(uint64_t n) { return rng_.Below(n); }
  /// Standard normal, Box–Muller, one value per call.
  double Normal() {
    const double u1 = 1.0 - Uniform();  // (0, 1]
    const double u2 = Uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
  }
  /// Exponential with mean `mean`.
  double Exponential(double mean) { return -mean * std::log(1.0 - Uniform()); }

 private:
  Rng rng_;
};

}  // namespace sdhcal::testing
