// Binned least-χ² Gaussian fit, as ROOT's default TH1::Fit("gaus"): bin errors √n, empty bins
// skipped, the model evaluated at the bin centre. Solved with Ceres (SPEC §5).
#pragma once

#include <array>
#include <string>

#include "fit/histogram.h"

namespace sdhcal::fit {

/// f(x) = amplitude · exp(−½ ((x − mean) / sigma)²). amplitude is in entries per bin.
double Gaussian(double x, double amplitude, double mean, double sigma);

struct GaussianFitConfig {
  int max_iterations = 200;  ///< Ceres Levenberg–Marquardt iterations
  int min_bins = 4;          ///< fewer non-empty bins in range than this: no fit (ok = false)
};

/// Result of a Gaussian fit. Errors are the square roots of the covariance diagonal,
/// (JᵀJ)⁻¹ from ceres::Covariance, not scaled by χ²/ndf (ROOT's default).
struct GaussianFit {
  bool ok = false;           ///< converged, with an invertible covariance
  std::string message;       ///< why not ok
  double amplitude = 0, mean = 0, sigma = 0;  ///< sigma > 0
  double amplitude_error = 0, mean_error = 0, sigma_error = 0;
  std::array<double, 9> covariance{};  ///< row-major 3×3 in (amplitude, mean, sigma)
  double chi2 = 0;           ///< Σ (n − f)² / n over the used bins
  int ndf = 0;               ///< used bins − 3
  int bins_used = 0;
  double range_lo = 0, range_hi = 0;  ///< fit range (bin centres inside are used)
};

/// Fits bins of `h` whose centre lies in [range_lo, range_hi] and whose count is > 0.
/// Starting values: the maximum count, the mean (or the peak bin when the mean is more than
/// one width away) and min(RMS, FWHM / 2.355) of the bins in range.
GaussianFit FitGaussian(const Histogram& h, double range_lo, double range_hi,
                        const GaussianFitConfig& config = {});

/// Fits the whole histogram.
inline GaussianFit FitGaussian(const Histogram& h, const GaussianFitConfig& config = {}) {
  return FitGaussian(h, h.lo, h.hi, config);
}

}  // namespace sdhcal::fit
