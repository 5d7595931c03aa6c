// A weighted least-squares polynomial, and the profile it is usually fitted to (ROOT's
// TProfile + TF1 "polN", the time-in-spill recipe of calib/time_correction.h).
#pragma once

#include <span>
#include <vector>

namespace sdhcal::fit {

/// One measured point: y ± error at x. Points with error <= 0 are not fitted.
struct ProfilePoint {
  double x = 0, y = 0, error = 0;
  int entries = 0;  ///< events behind the point (a profile bin's)
};

/// The mean of y per bin of x: `bins` equal bins over [lo, hi) (a value at hi goes into the
/// last bin, values outside are not used). A bin's point is at its centre with the mean of its
/// y and the error of that mean, RMS/√n; a bin with fewer than 2 entries gets error 0 (it is
/// shown, not fitted). `x` and `y` have the same length.
std::vector<ProfilePoint> Profile(std::span<const double> x, std::span<const double> y, int bins,
                                  double lo, double hi);

struct PolynomialFit {
  bool ok = false;                  ///< enough points (> degree) and a regular problem
  std::vector<double> coefficients;  ///< c_0 … c_degree: f(x) = Σ c_k x^k
  std::vector<double> covariance;    ///< (degree + 1)², row-major
  double chi2 = 0;
  int ndf = 0;  ///< fitted points − (degree + 1)

  /// f(x); 0 for a failed fit.
  double Eval(double x) const;
  /// The error of f(x) from the covariance.
  double EvalError(double x) const;
};

/// Minimises Σ ((y − f(x)) / error)² over the points with error > 0 (the normal equations,
/// solved by a column-pivoted QR of the weighted design matrix, x scaled to [−1, 1] for
/// conditioning). `degree` 0 … 6. Fewer points than degree + 1 give ok = false.
PolynomialFit FitPolynomial(std::span<const ProfilePoint> points, int degree);

}  // namespace sdhcal::fit
