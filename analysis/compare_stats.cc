#include "analysis/compare_stats.h"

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

void RunningMean::Merge(const RunningMean& other) {
  if (other.n_ == 0) return;
  if (n_ == 0) {
    *this = other;
    return;
  }
  const double na = static_cast<double>(n_), nb = static_cast<double>(other.n_);
  const double d = other.mean_ - mean_;
  n_ += other.n_;
  sum_ += other.sum_;
  mean_ += d * nb / (na + nb);
  m2_ += other.m2_ + d * d * na * nb / (na + nb);
}

void BinnedCounts::Fill(double v) {
  if (counts.empty() || std::isnan(v)) return;
  const double t = (v - lo) / (hi - lo) * bins();
  const int b = t < 0 ? 0 : t >= bins() ? bins() - 1 : static_cast<int>(t);
  ++counts[b];
  ++entries;
}

namespace {

void RequireSameBinning(const BinnedCounts& a, const BinnedCounts& b, const char* what) {
  if (a.lo != b.lo || a.hi != b.hi || a.bins() != b.bins()) {
    throw std::invalid_argument(std::string(what) + ": the two histograms have different binnings");
  }
}

}  // namespace

void BinnedCounts::Merge(const BinnedCounts& other) {
  RequireSameBinning(*this, other, "BinnedCounts::Merge");
  for (int b = 0; b < bins(); ++b) counts[b] += other.counts[b];
  entries += other.entries;
}

Chi2 ShapeChi2(const BinnedCounts& a, const BinnedCounts& reference) {
  RequireSameBinning(a, reference, "ShapeChi2");
  if (a.entries == 0 || reference.entries == 0) return {};
  const double na = static_cast<double>(a.entries), nr = static_cast<double>(reference.entries);
  Chi2 out{0.0, -1};
  for (int b = 0; b < a.bins(); ++b) {
    const double ca = static_cast<double>(a.counts[b]);
    const double cr = static_cast<double>(reference.counts[b]);
    if (ca == 0 && cr == 0) continue;
    const double d = ca / na - cr / nr;
    out.chi2 += d * d / (ca / (na * na) + cr / (nr * nr));
    ++out.ndf;
  }
  out.ndf = std::max(out.ndf, 0);  // one filled bin: identical shapes, nothing to test
  return out;
}

Chi2 PointsChi2(std::span<const Measured> a, std::span<const Measured> reference) {
  if (a.size() != reference.size()) {
    throw std::invalid_argument("PointsChi2: the two series have different lengths");
  }
  Chi2 out{0.0, 0};
  for (size_t i = 0; i < a.size(); ++i) {
    const double var = a[i].error * a[i].error + reference[i].error * reference[i].error;
    if (!std::isfinite(a[i].value) || !std::isfinite(reference[i].value) || !(var > 0)) {
      continue;
    }
    const double d = a[i].value - reference[i].value;
    out.chi2 += d * d / var;
    ++out.ndf;
  }
  if (out.ndf == 0) out.chi2 = kNaN;
  return out;
}

double KolmogorovDistance(const BinnedCounts& a, const BinnedCounts& reference) {
  RequireSameBinning(a, reference, "KolmogorovDistance");
  if (a.entries == 0 || reference.entries == 0) return kNaN;
  int64_t sa = 0, sr = 0;
  double d = 0;
  for (int b = 0; b < a.bins(); ++b) {
    sa += a.counts[b];
    sr += reference.counts[b];
    d = std::max(d, std::abs(static_cast<double>(sa) / a.entries -
                             static_cast<double>(sr) / reference.entries));
  }
  return d;
}

}  // namespace sdhcal::report
