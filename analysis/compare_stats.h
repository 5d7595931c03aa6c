// Statistics behind the comparison figures (paper §3.3, §4): binomial fractions, running
// means, binned counts, ratios / relative differences with propagated statistical errors, and
// the χ² and Kolmogorov distances between two samples. Shared by the e/π separation, the
// track-observable comparison and the hit-level comparison.
#pragma once

#include <cstdint>
#include <limits>
#include <span>
#include <vector>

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
  /// Adds the values of `other` as if they had been Add()ed here after this stream's
  /// (Chan et al.'s pairwise update; the mean stays Σv/n).
  void Merge(const RunningMean& other);

 private:
  int64_t n_ = 0;
  double sum_ = 0;
  double mean_ = 0;  // Welford's running mean (for m2_)
  double m2_ = 0;
};

/// Equal bins over [lo, hi); values ≥ hi go to the last bin and values < lo to the first,
/// so every entry is counted.
struct BinnedCounts {
  double lo = 0, hi = 1;
  std::vector<int64_t> counts;
  int64_t entries = 0;
  BinnedCounts() = default;
  BinnedCounts(double lo_, double hi_, int bins) : lo(lo_), hi(hi_), counts(bins, 0) {}
  int bins() const { return static_cast<int>(counts.size()); }
  double BinLo(int b) const { return lo + (hi - lo) * b / bins(); }
  double BinHi(int b) const { return lo + (hi - lo) * (b + 1) / bins(); }
  void Fill(double v);
  /// Adds the counts of `other`; throws std::invalid_argument when the binnings differ.
  void Merge(const BinnedCounts& other);
};

/// A χ² between two samples with its number of degrees of freedom. NaN / 0 when no bin
/// can be compared.
struct Chi2 {
  double chi2 = kNaN;
  int ndf = 0;
  /// χ²/ndf; NaN when ndf = 0.
  double PerNdf() const { return ndf > 0 ? chi2 / ndf : kNaN; }
};

/// Shape χ² of two histograms with the same binning, each normalised to unit area with
/// Poisson errors: Σ_b (a_b/A − r_b/R)² / (a_b/A² + r_b/R²) over the bins where either has
/// entries, ndf = (those bins) − 1. Zero for identical shapes (also for A ≠ R). An empty
/// histogram gives {NaN, 0}. Throws std::invalid_argument when the binnings differ.
Chi2 ShapeChi2(const BinnedCounts& a, const BinnedCounts& reference);

/// χ² of two series of independent measurements, point by point:
/// Σ (a_i − r_i)² / (σ_a,i² + σ_r,i²) over the points where both values are finite and
/// the summed variance is positive; ndf = those points. Throws std::invalid_argument when
/// the sizes differ.
Chi2 PointsChi2(std::span<const Measured> a, std::span<const Measured> reference);

/// Kolmogorov distance of two histograms with the same binning: the largest difference of
/// their normalised cumulative sums at the bin edges, in [0, 1] (exact for integer values in
/// unit bins; else a lower bound of the unbinned distance). NaN when either is empty. Throws
/// std::invalid_argument when the binnings differ.
double KolmogorovDistance(const BinnedCounts& a, const BinnedCounts& reference);

}  // namespace sdhcal::report
