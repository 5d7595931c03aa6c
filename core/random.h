// The toolkit's one random generator: SplitMix64 with hand-written distributions, so that a
// (seed, stream) pair gives the same numbers on every platform: the simulation's events, the
// report's bootstrap, the tests' synthetic samples.
#pragma once

#include <cmath>
#include <cstdint>

namespace sdhcal {

/// SplitMix64 mixing function: a bijective 64-bit hash (Steele, Lea, Flood 2014).
inline uint64_t Mix64(uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

/// A small, fast generator (SplitMix64 stream). Not thread-safe: one per event.
class Rng {
 public:
  /// Seeds the stream of event `stream` of run seed `seed` (events are independent).
  explicit Rng(uint64_t seed, uint64_t stream = 0)
      : state_(Mix64(Mix64(seed) ^ Mix64(stream + 0x632be59bd9b4e019ULL))) {}
  /// A generator whose SplitMix64 state is exactly `state` (no seed mixing): the bootstrap of
  /// the energy report draws from it, so its replicas stay those of earlier versions.
  static Rng FromState(uint64_t state) {
    Rng r(0);
    r.state_ = state;
    return r;
  }

  uint64_t Next() {
    state_ += 0x9e3779b97f4a7c15ULL;
    uint64_t z = state_;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  /// Uniform in [0, 1) with 53 random bits.
  double Uniform() { return static_cast<double>(Next() >> 11) * 0x1.0p-53; }
  /// Uniform in (0, 1]: safe for log().
  double UniformPositive() { return static_cast<double>((Next() >> 11) + 1) * 0x1.0p-53; }
  /// Uniform in [a, b).
  double Uniform(double a, double b) { return a + (b - a) * Uniform(); }
  /// Uniform integer in [0, n), n > 0 (multiply-shift; bias < n / 2^64).
  uint64_t Below(uint64_t n) {
    return static_cast<uint64_t>((static_cast<unsigned __int128>(Next()) * n) >> 64);
  }
  /// Standard normal (Marsaglia polar method; the second value is kept for the next call).
  double Normal();
  /// Exponential with mean 1, or with mean `mean`.
  double Exponential() { return -std::log(UniformPositive()); }
  double Exponential(double mean) { return mean * Exponential(); }
  /// Gamma with shape k > 0 and scale 1 (mean k, variance k); Marsaglia–Tsang.
  double Gamma(double k);
  /// Poisson with mean mu >= 0 (multiplication method below 30, PTRS above).
  int64_t Poisson(double mu);

 private:
  uint64_t state_;
  bool has_spare_ = false;
  double spare_ = 0.0;
};

/// ln Γ(x) for x > 0 (Stirling series after shifting x above 10); about 1e-12 absolute.
double LogGamma(double x);
/// Regularised upper incomplete gamma Q(a, x) = Γ(a, x) / Γ(a), a > 0, x >= 0.
double GammaQ(double a, double x);

}  // namespace sdhcal
