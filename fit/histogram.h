// Fixed-width 1D histograms and the binning rule used for every energy distribution (SPEC §5).
#pragma once

#include <span>
#include <string>
#include <vector>

namespace sdhcal::fit {

/// Equal-width bins over [lo, hi). Bin b (0-based) covers [lo + b·w, lo + (b+1)·w).
/// Values outside [lo, hi) go to the underflow/overflow counters, not to a bin.
struct Histogram {
  double lo = 0, hi = 1;
  std::vector<double> counts;  ///< entries per bin
  double underflow = 0, overflow = 0;

  int bins() const { return static_cast<int>(counts.size()); }
  double width() const { return counts.empty() ? 0.0 : (hi - lo) / counts.size(); }
  /// Centre of bin b.
  double Center(int b) const { return lo + (b + 0.5) * width(); }
  /// Bin index of x, or -1 (x < lo) / bins() (x >= hi).
  int Find(double x) const;
  /// Adds weight w at x.
  void Fill(double x, double w = 1.0);
  /// Sum of the in-range counts.
  double Integral() const;
};

/// Empty histogram of `bins` >= 1 bins over [lo, hi), hi > lo, lo and hi finite, at most
/// kMaxHistogramBins bins.
Histogram MakeHistogram(double lo, double hi, int bins);

/// The most bins of any histogram axis of the toolkit (issue 35): a figure, a CSV and a
/// χ² over more bins than this say nothing more, and their memory would be set by a flag.
inline constexpr int kMaxHistogramBins = 1000000;

/// The one rule for an axis given by a width (issue 35): [0, max) in bins of `width`,
/// rounded to the nearest whole number of bins and at least one. `width` and `max` must be
/// finite and > 0, and the axis must hold at most kMaxHistogramBins bins. `width_setting` and
/// `max_setting` name the settings with their flags ("length_bin_lambda (--compare_length_bin)");
/// the std::invalid_argument names both, the values and the bound.
int AxisBins(double max, double width, const std::string& max_setting,
             const std::string& width_setting);

/// The binning rule for a sample (documented in docs/CALIBRATION.md):
///  - robust width s = IQR / 1.349 (the σ of a Gaussian with that inter-quartile range);
///  - range = [min, max] of the sample, clipped to median ± range_sigmas · s so that a few
///    wild outliers do not stretch the axis; hi is nudged up so that the maximum is inside;
///  - bin width from the Freedman–Diaconis rule h = 2 · IQR · n^(-1/3), the number of bins
///    clamped to [min_bins, max_bins].
struct BinningConfig {
  double range_sigmas = 10.0;  ///< half-range limit in robust σ around the median
  int min_bins = 10;
  int max_bins = 200;
  /// Multiplies the Freedman–Diaconis width (the report's systematics vary it: × 0.5, × 2).
  double width_factor = 1.0;
  /// > 0: this many equal bins over the same range instead of the Freedman–Diaconis rule (a
  /// fixed binning, as a user binning by hand would choose); 0 = the rule.
  int fixed_bins = 0;
};

/// Histogram of `values`, binned with the rule above and filled (clipped outliers go to
/// underflow/overflow). Empty input gives 10 bins over [0, 1);
/// a constant sample gives min_bins bins of width 1 centred on the value.
Histogram HistogramFromSample(std::span<const double> values, const BinningConfig& config = {});

/// Quantile q in [0, 1] of `values` (linear interpolation between order statistics).
/// `values` need not be sorted. Returns 0 for an empty input.
double Quantile(std::span<const double> values, double q);

}  // namespace sdhcal::fit
