// Resolution-curve fit R/E = a/√E ⊕ b ⊕ c/E (quadrature sum), with Ceres (SPEC §5).
#pragma once

#include <array>
#include <string>
#include <vector>

namespace sdhcal::fit {

/// One measured point: beam energy (GeV), relative resolution R/E and its error.
struct ResolutionPoint {
  double energy_gev = 0;
  double relative = 0;
  double error = 0;  ///< > 0
};

/// R/E at energy e (GeV): sqrt(a²/e + b² + c²/e²). a in √GeV, b dimensionless, c in GeV.
double ResolutionCurve(double a, double b, double c, double e);

struct ResolutionCurveFit {
  bool ok = false;
  std::string message;
  double a = 0, b = 0, c = 0;  ///< >= 0 (the curve depends on squares only)
  double a_error = 0, b_error = 0, c_error = 0;
  std::array<double, 9> covariance{};  ///< row-major 3×3 in (a, b, c)
  std::array<bool, 3> at_bound{};      ///< term fitted to 0; its error is then √σ(a²) etc.
  double chi2 = 0;
  int ndf = 0;
};

/// Least-χ² fit of the points (residual (curve − R/E) / error). Starting values come from a
/// linear weighted fit of (R/E)² in (1/E, 1, 1/E²); Ceres then fits (a², b², c²) >= 0 and
/// finally (a, b, c), whose covariance (ceres::Covariance, DENSE_SVD, pseudo-inverse) gives
/// the errors. Needs at least 3 points.
ResolutionCurveFit FitResolutionCurve(const std::vector<ResolutionPoint>& points);

}  // namespace sdhcal::fit
