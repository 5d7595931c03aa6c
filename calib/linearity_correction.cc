#include "calib/linearity_correction.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>

#include <Eigen/Dense>

namespace sdhcal::calib {

namespace {

// Fewer events than this at one energy give no trustworthy peak; the energy is left out.
constexpr int64_t kMinPeakEvents = 50;

double Polynomial(const std::vector<double>& c, double x) {
  double k = 0;
  for (size_t i = c.size(); i-- > 0;) k = k * x + c[i];
  return k;
}

double PolynomialSlope(const std::vector<double>& c, double x) {
  double d = 0;
  for (size_t i = c.size(); i-- > 1;) d = d * x + static_cast<double>(i) * c[i];
  return d;
}

}  // namespace

double LinearityCorrection::Apply(double e_gev) const {
  if (!enabled() || !(e_gev > 0)) return e_gev;
  const double x = std::log(e_gev / e_ref_gev);
  if (x >= x_min && x <= x_max) return e_gev * Polynomial(coefficients, x);
  // Outside the peaks: along the tangent at the end (no kink inside the end energies'
  // distributions), for at most kTangentReach, then constant (no polynomial extrapolation).
  const double end = x < x_min ? x_min : x_max;
  const double dx = std::clamp(x - end, -kTangentReach, kTangentReach);
  return e_gev * (Polynomial(coefficients, end) + PolynomialSlope(coefficients, end) * dx);
}

LinearityCorrection FitLinearityCorrection(
    std::span<const EventFeatures* const> rows,
    const std::function<double(const EventFeatures&)>& energy, int degree,
    const fit::TwoStepConfig& peak_fit) {
  if (degree < 1) throw std::invalid_argument("linearity correction degree must be >= 1");
  std::map<double, std::vector<double>> by_energy;  // ordered: points ascend in E_beam
  for (const EventFeatures* f : rows) by_energy[f->energy_gev].push_back(energy(*f));

  LinearityCorrection c;
  c.degree = degree;
  for (const auto& [e_beam, values] : by_energy) {
    if (static_cast<int64_t>(values.size()) < kMinPeakEvents) continue;
    const fit::TwoStepResult peak = fit::FitTwoStepGaussian(values, peak_fit);
    if (!peak.ok || !(peak.mean > 0) || !(peak.mean_error > 0)) continue;
    c.points.push_back({e_beam, peak.mean, peak.mean_error, static_cast<int64_t>(values.size())});
  }
  const int n = static_cast<int>(c.points.size());
  if (n < degree + 1) {
    throw std::invalid_argument(
        "the linearity correction of degree " + std::to_string(degree) + " needs at least " +
        std::to_string(degree + 1) + " beam energies with a fitted peak (>= " +
        std::to_string(kMinPeakEvents) + " training events each); got " + std::to_string(n));
  }
  double log_sum = 0;
  for (const LinearityPoint& p : c.points) log_sum += std::log(p.peak_gev);
  c.e_ref_gev = std::exp(log_sum / n);

  // Weighted least squares: y = E_beam/μ, σ_y = E_beam σ_μ / μ²; the x are centred on 0 by
  // e_ref, which keeps the Vandermonde matrix well conditioned.
  Eigen::MatrixXd a(n, degree + 1);
  Eigen::VectorXd y(n);
  c.x_min = c.x_max = std::log(c.points[0].peak_gev / c.e_ref_gev);
  for (int i = 0; i < n; ++i) {
    const LinearityPoint& p = c.points[i];
    const double x = std::log(p.peak_gev / c.e_ref_gev);
    c.x_min = std::min(c.x_min, x);
    c.x_max = std::max(c.x_max, x);
    const double w = p.peak_gev * p.peak_gev / (p.energy_gev * p.peak_error_gev);  // 1/σ_y
    double xi = 1;
    for (int k = 0; k <= degree; ++k, xi *= x) a(i, k) = w * xi;
    y(i) = w * p.energy_gev / p.peak_gev;
  }
  const Eigen::VectorXd k = a.colPivHouseholderQr().solve(y);
  c.coefficients.assign(k.data(), k.data() + k.size());
  return c;
}

}  // namespace sdhcal::calib
