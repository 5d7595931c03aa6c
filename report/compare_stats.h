// Statistics behind the track-observable figures (paper §3.3, §4): binomial fractions,
// running means, and ratios / relative differences with propagated statistical errors.
// Shared by the e/π separation and the sample comparison.
#pragma once

#include <cstdint>
#include <limits>

namespace sdhcal::report {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// A value with its statistical (1σ) error. NaN marks "undefined" (e.g. a ratio over an
/// empty bin); a NaN point is left out of figures and written as "nan" in CSVs.
struct Measured {
  double value = kNaN;
  double error = kNaN;
};

/// a / b for independent a and b: σ² = (σ_a² + (a/b)² σ_b²) / b², the first-order
/// propagation, written so that it also holds for a = 0 (σ = σ_a / |b|).
/// b = 0 or a NaN input gives {NaN, NaN}.
Measured Ratio(Measured a, Measured b);

/// (a − b) / b = a/b − 1 with the error of the ratio (paper fig. 14b: relative difference to
/// the reference).
Measured RelativeDifference(Measured a, Measured b);

/// k of n events pass a selection.
struct Fraction {
  int64_t pass = 0;
  int64_t total = 0;
  double value = kNaN;  ///< k / n (NaN when n = 0)
  double error = kNaN;  ///< binomial √(p(1 − p)/n): zero at p = 0 or 1, see lower/upper
  double lower = kNaN;  ///< Wilson score interval at ±1σ (z = 1): never outside [0, 1]
  double upper = kNaN;  ///< and not empty at p = 0 or 1
};

/// The fraction k/n with its binomial error and 68 % Wilson interval. Requires
/// 0 ≤ k ≤ n (throws std::invalid_argument otherwise); n = 0 gives NaN values.
Fraction BinomialFraction(int64_t pass, int64_t total);

/// Mean of a stream of values with the standard error σ/√n, σ² the unbiased sample variance
/// (Welford's update, stable for long streams). The mean itself is Σv/n, exact for integer
/// values such as track counts.
class RunningMean {
 public:
  void Add(double v);
  int64_t count() const { return n_; }
  /// NaN when empty.
  double Mean() const { return n_ > 0 ? sum_ / static_cast<double>(n_) : kNaN; }
  /// Sample standard deviation (n − 1); NaN for fewer than 2 values.
  double StdDev() const;
  /// σ/√n; NaN for fewer than 2 values.
  double MeanError() const;
  Measured ToMeasured() const { return {Mean(), MeanError()}; }

 private:
  int64_t n_ = 0;
  double sum_ = 0;
  double mean_ = 0;  // Welford's running mean (for m2_)
  double m2_ = 0;
};

}  // namespace sdhcal::report
