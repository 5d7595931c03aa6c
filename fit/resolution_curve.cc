#include "fit/resolution_curve.h"

#include <ceres/ceres.h>

#include <Eigen/Dense>
#include <cmath>

namespace sdhcal::fit {
namespace {

// (sqrt(a²/E + b² + c²/E²) − y) / err, parameters (a, b, c).
class ResolutionResidual : public ceres::SizedCostFunction<1, 3> {
 public:
  ResolutionResidual(double e, double y, double err) : e_(e), y_(y), inv_err_(1.0 / err) {}
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const double a = parameters[0][0], b = parameters[0][1], c = parameters[0][2];
    const double f = ResolutionCurve(a, b, c, e_);
    residuals[0] = (f - y_) * inv_err_;
    if (jacobians && jacobians[0]) {
      const double g = f > 0 ? inv_err_ / f : 0.0;
      jacobians[0][0] = a / e_ * g;
      jacobians[0][1] = b * g;
      jacobians[0][2] = c / (e_ * e_) * g;
    }
    return true;
  }

 private:
  const double e_, y_, inv_err_;
};

// (sqrt(A/E + B + C/E²) − y) / err, parameters (A, B, C) = (a², b², c²).
class SquaredResolutionResidual : public ceres::SizedCostFunction<1, 3> {
 public:
  SquaredResolutionResidual(double e, double y, double err)
      : e_(e), y_(y), inv_err_(1.0 / err) {}
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const double s = parameters[0][0] / e_ + parameters[0][1] + parameters[0][2] / (e_ * e_);
    const double f = std::sqrt(std::max(s, 0.0));
    residuals[0] = (f - y_) * inv_err_;
    if (jacobians && jacobians[0]) {
      const double g = f > 0 ? 0.5 * inv_err_ / f : 0.0;
      jacobians[0][0] = g / e_;
      jacobians[0][1] = g;
      jacobians[0][2] = g / (e_ * e_);
    }
    return true;
  }

 private:
  const double e_, y_, inv_err_;
};

// Start: y² = A/E + B + C/E², linear in (A, B, C), error of y² ≈ 2 y err.
Eigen::Vector3d LinearStart(const std::vector<ResolutionPoint>& points) {
  Eigen::MatrixXd m(points.size(), 3);
  Eigen::VectorXd v(points.size());
  for (size_t i = 0; i < points.size(); ++i) {
    const auto& p = points[i];
    const double w = 1.0 / (2 * std::max(std::abs(p.relative), 1e-6) * p.error);
    m.row(i) << w / p.energy_gev, w, w / (p.energy_gev * p.energy_gev);
    v(i) = w * p.relative * p.relative;
  }
  return m.colPivHouseholderQr().solve(v);
}

ceres::Solver::Options SolverOptions() {
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_QR;
  options.max_num_iterations = 500;
  options.function_tolerance = 1e-12;
  options.gradient_tolerance = 1e-14;
  options.parameter_tolerance = 1e-12;
  options.logging_type = ceres::SILENT;
  return options;
}

// Stage 1 of the fit: (A, B, C) ≥ 0 from the start in sq, with their covariance; false when
// Ceres gives no usable solution (then *summary says why).
bool FitSquaredTerms(const std::vector<ResolutionPoint>& points,
                     const ceres::Solver::Options& options,
                     const ceres::Covariance::Options& cov_options, double sq[3],
                     std::array<double, 9>* sq_cov, ceres::Solver::Summary* summary) {
  ceres::Problem squared;
  for (const auto& p : points) {
    squared.AddResidualBlock(new SquaredResolutionResidual(p.energy_gev, p.relative, p.error),
                             nullptr, sq);
  }
  for (int i = 0; i < 3; ++i) squared.SetParameterLowerBound(sq, i, 0.0);
  ceres::Solve(options, &squared, summary);
  if (!summary->IsSolutionUsable()) return false;
  ceres::Covariance covariance(cov_options);
  std::vector<std::pair<const double*, const double*>> blocks = {{sq, sq}};
  if (covariance.Compute(blocks, &squared)) covariance.GetCovarianceBlock(sq, sq, sq_cov->data());
  return true;
}

}  // namespace

double ResolutionCurve(double a, double b, double c, double e) {
  return std::sqrt(a * a / e + b * b + c * c / (e * e));
}

ResolutionCurveFit FitResolutionCurve(const std::vector<ResolutionPoint>& points) {
  ResolutionCurveFit out;
  out.ndf = static_cast<int>(points.size()) - 3;
  if (points.size() < 3) {
    out.message = "need at least 3 points";
    return out;
  }
  for (const auto& p : points) {
    if (!(p.energy_gev > 0) || !(p.error > 0) || !std::isfinite(p.relative)) {
      out.message = "points need E > 0, error > 0 and a finite R/E";
      return out;
    }
  }
  const Eigen::Vector3d abc2 = LinearStart(points);
  const ceres::Solver::Options options = SolverOptions();
  ceres::Covariance::Options cov_options;
  cov_options.algorithm_type = ceres::DENSE_SVD;
  cov_options.null_space_rank = -1;  // pseudo-inverse if a term is unconstrained

  // Stage 1: the squared terms (A, B, C) = (a², b², c²) with A, B, C >= 0. The curve is smooth
  // there, so a term that wants to vanish converges onto its bound instead of creeping to 0.
  double sq[3] = {std::max(abc2(0), 0.0), std::max(abc2(1), 0.0), std::max(abc2(2), 0.0)};
  std::array<double, 9> sq_cov{};
  ceres::Solver::Summary summary;
  if (!FitSquaredTerms(points, options, cov_options, sq, &sq_cov, &summary)) {
    out.message = "Ceres: " + summary.message;
    return out;
  }

  // Stage 2: (a, b, c) from the square roots, for the errors of a, b and c themselves.
  double x[3] = {std::sqrt(sq[0]), std::sqrt(sq[1]), std::sqrt(sq[2])};
  ceres::Problem problem;
  for (const auto& p : points) {
    problem.AddResidualBlock(new ResolutionResidual(p.energy_gev, p.relative, p.error),
                             nullptr, x);
  }
  ceres::Solve(options, &problem, &summary);
  if (!summary.IsSolutionUsable()) {
    out.message = "Ceres: " + summary.message;
    return out;
  }
  out.chi2 = 2 * summary.final_cost;
  ceres::Covariance covariance(cov_options);
  std::vector<std::pair<const double*, const double*>> blocks = {{x, x}};
  if (!covariance.Compute(blocks, &problem) ||
      !covariance.GetCovarianceBlock(x, x, out.covariance.data())) {
    out.message = "covariance is not computable";
    return out;
  }
  // The curve depends on squares: report |a|, |b|, |c| and flip covariance signs to match.
  const double sign[3] = {x[0] < 0 ? -1.0 : 1.0, x[1] < 0 ? -1.0 : 1.0, x[2] < 0 ? -1.0 : 1.0};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) out.covariance[3 * i + j] *= sign[i] * sign[j];
  }
  out.a = std::abs(x[0]);
  out.b = std::abs(x[1]);
  out.c = std::abs(x[2]);
  double* errors[3] = {&out.a_error, &out.b_error, &out.c_error};
  for (int i = 0; i < 3; ++i) {
    *errors[i] = std::sqrt(std::max(out.covariance[4 * i], 0.0));
    // A term on its bound has no curvature in (a, b, c): quote √σ(a²) instead.
    if (std::abs(x[i]) < 1e-6 * (1 + out.a + out.b + out.c)) {
      *errors[i] = std::sqrt(std::sqrt(std::max(sq_cov[4 * i], 0.0)));
      out.at_bound[i] = true;
    }
  }
  out.ok = summary.termination_type == ceres::CONVERGENCE;
  if (!out.ok) out.message = "Ceres did not converge: " + summary.message;
  return out;
}

}  // namespace sdhcal::fit
