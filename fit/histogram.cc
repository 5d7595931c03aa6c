#include "fit/histogram.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace sdhcal::fit {
namespace {
std::string Shortest(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}
}  // namespace

int AxisBins(double max, double width, const std::string& max_setting,
             const std::string& width_setting) {
  if (!(std::isfinite(width) && width > 0)) {
    throw std::invalid_argument(width_setting + " must be a finite number > 0, got " +
                                Shortest(width));
  }
  if (!(std::isfinite(max) && max > 0)) {
    throw std::invalid_argument(max_setting + " must be a finite number > 0, got " + Shortest(max));
  }
  const double bins = std::max(1.0, std::round(max / width));
  if (!(bins <= kMaxHistogramBins)) {
    throw std::invalid_argument(width_setting + " = " + Shortest(width) + " gives " +
                                Shortest(bins) + " bins over [0, " + Shortest(max) + ") (" +
                                max_setting + "), more than " +
                                std::to_string(kMaxHistogramBins) +
                                " (the most bins of any histogram axis)");
  }
  return static_cast<int>(bins);
}

int Histogram::Find(double x) const {
  if (!(x >= lo)) return -1;
  if (x >= hi) return bins();
  const int b = static_cast<int>((x - lo) / width());
  return std::min(b, bins() - 1);
}

void Histogram::Fill(double x, double w) {
  const int b = Find(x);
  if (b < 0) {
    underflow += w;
  } else if (b >= bins()) {
    overflow += w;
  } else {
    counts[b] += w;
  }
}

double Histogram::Integral() const {
  double s = 0;
  for (double c : counts) s += c;
  return s;
}

Histogram MakeHistogram(double lo, double hi, int bins) {
  if (bins < 1 || bins > kMaxHistogramBins || !(hi > lo) || !std::isfinite(lo) ||
      !std::isfinite(hi) || !std::isfinite(hi - lo)) {
    throw std::invalid_argument("histogram axis [" + Shortest(lo) + ", " + Shortest(hi) +
                                ") in " + std::to_string(bins) + " bins: need finite edges, " +
                                "lo < hi and 1 … " + std::to_string(kMaxHistogramBins) + " bins");
  }
  Histogram h;
  h.lo = lo;
  h.hi = hi;
  h.counts.assign(bins, 0.0);
  return h;
}

namespace {
double SortedQuantile(const std::vector<double>& s, double q) {
  if (s.empty()) return 0.0;
  const double pos = q * (s.size() - 1);
  const size_t i = static_cast<size_t>(std::floor(pos));
  if (i + 1 >= s.size()) return s.back();
  return s[i] + (pos - i) * (s[i + 1] - s[i]);
}
}  // namespace

double Quantile(std::span<const double> values, double q) {
  std::vector<double> s(values.begin(), values.end());
  std::sort(s.begin(), s.end());
  return SortedQuantile(s, q);
}

Histogram HistogramFromSample(std::span<const double> values, const BinningConfig& config) {
  if (values.empty()) return MakeHistogram(0.0, 1.0, 10);
  std::vector<double> s(values.begin(), values.end());
  std::sort(s.begin(), s.end());
  const double median = SortedQuantile(s, 0.5);
  const double iqr = SortedQuantile(s, 0.75) - SortedQuantile(s, 0.25);
  if (!(iqr > 0)) {
    // Constant (or nearly) sample: unit-width bins centred on the median.
    const double half = 0.5 * config.min_bins;
    Histogram hist = MakeHistogram(median - half, median + half, config.min_bins);
    for (double v : s) hist.Fill(v);
    return hist;
  }
  const double robust_sigma = iqr / 1.349;
  double lo = std::max(s.front(), median - config.range_sigmas * robust_sigma);
  double hi = std::min(s.back(), median + config.range_sigmas * robust_sigma);
  const double n = static_cast<double>(s.size());
  const double h = config.width_factor * 2.0 * iqr / std::cbrt(n);
  int bins = config.fixed_bins > 0
                 ? config.fixed_bins
                 : std::clamp(static_cast<int>(std::ceil((hi - lo) / h)), config.min_bins,
                              config.max_bins);
  // Nudge hi so that the largest kept value falls inside the last bin.
  hi += (hi - lo) * 1e-9 + 1e-12;
  Histogram hist = MakeHistogram(lo, hi, bins);
  for (double v : s) hist.Fill(v);
  return hist;
}

}  // namespace sdhcal::fit
