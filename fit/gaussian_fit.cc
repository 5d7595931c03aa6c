#include "fit/gaussian_fit.h"

#include <ceres/ceres.h>

#include <cmath>
#include <vector>

namespace sdhcal::fit {
namespace {

// Residual of one bin: (n − f(x)) / √n, parameters p = (amplitude, mean, sigma).
class GaussianBinResidual : public ceres::SizedCostFunction<1, 3> {
 public:
  GaussianBinResidual(double x, double n) : x_(x), n_(n), inv_err_(1.0 / std::sqrt(n)) {}

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const double a = parameters[0][0], m = parameters[0][1], s = parameters[0][2];
    if (s == 0) return false;
    const double u = (x_ - m) / s;
    const double g = std::exp(-0.5 * u * u);
    const double f = a * g;
    residuals[0] = (n_ - f) * inv_err_;
    if (jacobians && jacobians[0]) {
      jacobians[0][0] = -g * inv_err_;
      jacobians[0][1] = -f * u / s * inv_err_;
      jacobians[0][2] = -f * u * u / s * inv_err_;
    }
    return true;
  }

 private:
  const double x_, n_, inv_err_;
};

}  // namespace

double Gaussian(double x, double amplitude, double mean, double sigma) {
  const double u = (x - mean) / sigma;
  return amplitude * std::exp(-0.5 * u * u);
}

namespace {

// Start values (amplitude, mean, σ) from the bins (centre, count) of the fit range: their mean
// and RMS, with the width capped by the half-maximum width around the peak so that a long
// tail does not start the fit on a broad, wrong solution.
void StartValues(const std::vector<std::pair<double, double>>& bins, double bin_width,
                 double sw, double swx, double swxx, double peak, double p[3]) {
  const double mean0 = swx / sw;
  const double rms0 = std::sqrt(std::max(swxx / sw - mean0 * mean0, 0.0));
  size_t peak_index = 0;
  for (size_t i = 0; i < bins.size(); ++i) {
    if (bins[i].second == peak) peak_index = i;
  }
  size_t left = peak_index, right = peak_index;
  while (left > 0 && bins[left - 1].second > 0.5 * peak) --left;
  while (right + 1 < bins.size() && bins[right + 1].second > 0.5 * peak) ++right;
  const double fwhm_sigma = (bins[right].first - bins[left].first + bin_width) / 2.3548;
  const double sigma0 = rms0 > 0 ? std::min(rms0, fwhm_sigma) : bin_width;
  const double start_mean = std::abs(mean0 - bins[peak_index].first) > sigma0
                                ? bins[peak_index].first
                                : mean0;
  p[0] = peak;
  p[1] = start_mean;
  p[2] = sigma0;
}

// The parameters' covariance (dense SVD: robust to rank deficiency) and errors into *out;
// false when it cannot be computed.
bool Errors(ceres::Problem* problem, double p[3], GaussianFit* out) {
  ceres::Covariance::Options cov_options;
  cov_options.algorithm_type = ceres::DENSE_SVD;
  cov_options.num_threads = 1;
  ceres::Covariance covariance(cov_options);
  std::vector<std::pair<const double*, const double*>> blocks = {{p, p}};
  if (!covariance.Compute(blocks, problem) ||
      !covariance.GetCovarianceBlock(p, p, out->covariance.data())) {
    return false;
  }
  out->amplitude_error = std::sqrt(std::max(out->covariance[0], 0.0));
  out->mean_error = std::sqrt(std::max(out->covariance[4], 0.0));
  out->sigma_error = std::sqrt(std::max(out->covariance[8], 0.0));
  if (p[2] < 0) {  // sigma enters squared: flip the sign of its covariance terms
    out->covariance[2] = -out->covariance[2];
    out->covariance[5] = -out->covariance[5];
    out->covariance[6] = -out->covariance[6];
    out->covariance[7] = -out->covariance[7];
  }
  return true;
}

}  // namespace

GaussianFit FitGaussian(const Histogram& h, double range_lo, double range_hi,
                        const GaussianFitConfig& config) {
  GaussianFit out;
  out.range_lo = range_lo;
  out.range_hi = range_hi;
  std::vector<std::pair<double, double>> bins;  // (centre, count)
  double sw = 0, swx = 0, swxx = 0, peak = 0;
  for (int b = 0; b < h.bins(); ++b) {
    const double x = h.Center(b), n = h.counts[b];
    if (x < range_lo || x > range_hi || !(n > 0)) continue;
    bins.emplace_back(x, n);
    sw += n;
    swx += n * x;
    swxx += n * x * x;
    peak = std::max(peak, n);
  }
  out.bins_used = static_cast<int>(bins.size());
  out.ndf = out.bins_used - 3;
  if (out.bins_used < config.min_bins) {
    out.message = "only " + std::to_string(out.bins_used) + " non-empty bins in the fit range";
    return out;
  }
  double p[3];
  StartValues(bins, h.width(), sw, swx, swxx, peak, p);

  ceres::Problem problem;
  for (const auto& [x, n] : bins) {
    problem.AddResidualBlock(new GaussianBinResidual(x, n), nullptr, p);
  }
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_QR;
  options.max_num_iterations = config.max_iterations;
  options.function_tolerance = 1e-12;
  options.gradient_tolerance = 1e-14;
  options.parameter_tolerance = 1e-12;
  options.logging_type = ceres::SILENT;
  options.num_threads = 1;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  if (!summary.IsSolutionUsable()) {
    out.message = "Ceres: " + summary.message;
    return out;
  }
  out.amplitude = p[0];
  out.mean = p[1];
  out.sigma = std::abs(p[2]);
  double chi2 = 0;
  for (const auto& [x, n] : bins) {
    const double r = n - Gaussian(x, p[0], p[1], p[2]);
    chi2 += r * r / n;
  }
  out.chi2 = chi2;

  if (!Errors(&problem, p, &out)) {
    out.message = "covariance is not computable (degenerate fit)";
    return out;
  }
  out.ok = summary.termination_type == ceres::CONVERGENCE && out.sigma > 0 &&
           std::isfinite(out.mean_error) && std::isfinite(out.sigma_error);
  if (!out.ok) out.message = "Ceres did not converge: " + summary.message;
  return out;
}

}  // namespace sdhcal::fit
