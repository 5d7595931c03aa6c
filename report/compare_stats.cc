#include "report/compare_stats.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace sdhcal::report {

Measured Ratio(Measured a, Measured b) {
  if (!(b.value != 0) || std::isnan(a.value) || std::isnan(a.error) || std::isnan(b.error)) {
    return {};
  }
  const double r = a.value / b.value;
  const double err = std::sqrt(a.error * a.error + r * r * b.error * b.error) / std::abs(b.value);
  return {r, err};
}

Measured RelativeDifference(Measured a, Measured b) {
  const Measured r = Ratio(a, b);
  return {r.value - 1.0, r.error};
}

Fraction BinomialFraction(int64_t pass, int64_t total) {
  if (pass < 0 || total < 0 || pass > total) {
    throw std::invalid_argument("BinomialFraction: need 0 <= pass <= total, got " +
                                std::to_string(pass) + " of " + std::to_string(total));
  }
  Fraction f;
  f.pass = pass;
  f.total = total;
  if (total == 0) return f;
  const double n = static_cast<double>(total);
  const double p = pass / n;
  f.value = p;
  f.error = std::sqrt(p * (1 - p) / n);
  // Wilson score interval with z = 1.
  constexpr double z2 = 1.0;
  const double centre = (p + z2 / (2 * n)) / (1 + z2 / n);
  const double half = std::sqrt(p * (1 - p) / n + z2 / (4 * n * n)) / (1 + z2 / n);
  f.lower = std::max(0.0, centre - half);
  f.upper = std::min(1.0, centre + half);
  return f;
}

void RunningMean::Add(double v) {
  ++n_;
  sum_ += v;
  const double d = v - mean_;
  mean_ += d / static_cast<double>(n_);
  m2_ += d * (v - mean_);
}

double RunningMean::StdDev() const {
  return n_ >= 2 ? std::sqrt(m2_ / static_cast<double>(n_ - 1)) : kNaN;
}

double RunningMean::MeanError() const {
  return n_ >= 2 ? StdDev() / std::sqrt(static_cast<double>(n_)) : kNaN;
}

}  // namespace sdhcal::report
