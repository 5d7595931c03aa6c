#include "fit/two_step_gaussian.h"

#include <cmath>

namespace sdhcal::fit {
namespace {

void SetSummary(const GaussianFit& g, TwoStepResult& r) {
  r.mean = g.mean;
  r.mean_error = g.mean_error;
  r.sigma = g.sigma;
  r.sigma_error = g.sigma_error;
  if (g.mean != 0) {
    r.relative = g.sigma / g.mean;
    // Var(σ/μ) = (σ/μ)² (Var σ/σ² + Var μ/μ² − 2 Cov(μ,σ)/(μσ)).
    const double vm = g.covariance[4], vs = g.covariance[8], cms = g.covariance[5];
    double rel2 = 0;
    if (g.sigma > 0) rel2 += vs / (g.sigma * g.sigma) - 2 * cms / (g.mean * g.sigma);
    rel2 += vm / (g.mean * g.mean);
    r.relative_error = std::abs(r.relative) * std::sqrt(std::max(rel2, 0.0));
  }
}

// Quantile q of a histogram's in-range entries, linear within the bin that holds it.
double HistogramQuantile(const Histogram& h, double q) {
  const double target = q * h.Integral();
  double cumulative = 0;
  for (int b = 0; b < h.bins(); ++b) {
    const double next = cumulative + h.counts[b];
    if (next >= target && h.counts[b] > 0) {
      return h.lo + h.width() * (b + (target - cumulative) / h.counts[b]);
    }
    cumulative = next;
  }
  return h.hi;
}

}  // namespace

TwoStepResult FitTwoStepGaussian(const Histogram& histogram, const TwoStepConfig& config) {
  TwoStepResult r;
  r.histogram = histogram;
  r.first = config.first_fit_tail > 0
                ? FitGaussian(r.histogram, HistogramQuantile(r.histogram, config.first_fit_tail),
                              HistogramQuantile(r.histogram, 1 - config.first_fit_tail),
                              config.gaussian)
                : FitGaussian(r.histogram, config.gaussian);
  if (!r.first.ok) {
    SetSummary(r.first, r);
    return r;
  }
  const double half = config.window_sigmas * r.first.sigma;
  r.second = FitGaussian(r.histogram, r.first.mean - half, r.first.mean + half, config.gaussian);
  if (!r.second.ok) {
    SetSummary(r.first, r);
    return r;
  }
  SetSummary(r.second, r);
  r.ok = true;
  return r;
}

TwoStepResult FitTwoStepGaussian(std::span<const double> values, const TwoStepConfig& config) {
  return FitTwoStepGaussian(HistogramFromSample(values, config.binning), config);
}

}  // namespace sdhcal::fit
