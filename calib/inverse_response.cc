#include "calib/inverse_response.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>

#include "calib/calibrator.h"

namespace sdhcal::calib {

// (m_k(p) − T_k) / σ_{m,k} with m_k(p) = p · b̄_k, b̄_k the mean basis over the window: linear
// in p, so the Jacobian is the constant row b̄_k / σ_{m,k}. All zero while the energy has no
// usable peak (its direction is then left to the event χ²).
class PeakResidual final : public ceres::CostFunction {
 public:
  explicit PeakResidual(int np) : row_(Eigen::VectorXd::Zero(np)) {
    set_num_residuals(1);
    mutable_parameter_block_sizes()->push_back(np);
  }
  void SetWindow(const Eigen::VectorXd& mean_basis, double sigma) {
    row_ = mean_basis / sigma;
    inv_sigma_ = 1.0 / sigma;
  }
  void Disable() {
    row_.setZero();
    inv_sigma_ = 0;
  }
  void SetTarget(double target) { target_ = target; }
  const Eigen::VectorXd& row() const { return row_; }
  double inv_sigma() const { return inv_sigma_; }

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const Eigen::Map<const Eigen::VectorXd> p(parameters[0], row_.size());
    residuals[0] = row_.dot(p) - target_ * inv_sigma_;
    if (jacobians && jacobians[0]) Eigen::Map<Eigen::VectorXd>(jacobians[0], row_.size()) = row_;
    return true;
  }

 private:
  Eigen::VectorXd row_;
  double inv_sigma_ = 0;
  double target_ = 0;
};

struct InverseResponseFit::Energy {
  double e_beam = 0;
  std::vector<int> rows;  ///< indices into basis_
  double target = 0;      ///< T_k, GeV
  double peak = 0;        ///< the two-step μ_k at the current parameters
  double peak_error = 0;  ///< its error σ_μ,k
  bool usable = false;    ///< the peak fit worked and its window holds ≥ 2 events
  PeakResidual* block = nullptr;  ///< owned by the problem
};

InverseResponseFit::InverseResponseFit(const InverseResponseConfig& config, EnergyModel model,
                                       double n_scale, std::span<const EventFeatures* const> rows,
                                       const fit::TwoStepConfig& peaks)
    : config_(config),
      peak_fit_(peaks),
      np_(NumParameters(model)),
      basis_(static_cast<Eigen::Index>(rows.size()), np_),
      event_loss_(config.regulariser_weight) {
  std::map<double, std::vector<int>> by_energy;  // ordered: the record ascends in E_beam
  std::vector<double> b(np_);
  for (size_t i = 0; i < rows.size(); ++i) {
    ModelBasis(model, *rows[i], n_scale, b.data());
    for (int k = 0; k < np_; ++k) basis_(static_cast<Eigen::Index>(i), k) = b[k];
    by_energy[rows[i]->energy_gev].push_back(static_cast<int>(i));
  }
  for (auto& [e_beam, indices] : by_energy) {
    if (static_cast<int>(indices.size()) < config_.min_events) continue;
    Energy e;
    e.e_beam = e_beam;
    e.rows = std::move(indices);
    energies_.push_back(std::move(e));
  }
  if (energies_.empty()) {
    throw std::invalid_argument(
        "the inverse-response objective (--objective=inverse_response) needs at least one beam "
        "energy with >= " + std::to_string(config_.min_events) + " training events");
  }
}

InverseResponseFit::~InverseResponseFit() = default;

double InverseResponseFit::RefitPeaks(const std::vector<double>& p) {
  const Eigen::VectorXd e = basis_ * Eigen::Map<const Eigen::VectorXd>(p.data(), np_);
  double max_dev = 0;
  bool any = false;
  std::vector<double> values;
  for (Energy& k : energies_) {
    values.clear();
    for (int i : k.rows) values.push_back(e(i));
    const fit::TwoStepResult r = fit::FitTwoStepGaussian(values, peak_fit_);
    // The second fit's window, as FitTwoStepGaussian draws it from the first fit.
    const double half = peak_fit_.window_sigmas * r.first.sigma;
    Eigen::VectorXd sum_b = Eigen::VectorXd::Zero(np_);
    double sum_e = 0, sum_e2 = 0;
    int n = 0;
    for (int i : k.rows) {
      if (std::abs(e(i) - r.first.mean) > half) continue;
      sum_b += basis_.row(i).transpose();
      sum_e += e(i);
      sum_e2 += e(i) * e(i);
      ++n;
    }
    k.usable = r.ok && r.mean > 0 && half > 0 && n >= 2;
    if (!k.usable) {
      k.block->Disable();
      continue;
    }
    // σ_m: the standard error of the window mean for a fixed membership.
    const double var = std::max((sum_e2 - sum_e * sum_e / n) / (n - 1), 1e-300);
    k.block->SetWindow(sum_b / n, std::sqrt(var / n));
    k.peak = r.mean;
    k.peak_error = r.mean_error;
    max_dev = std::max(max_dev, std::abs(k.peak / k.e_beam - 1));
    any = true;
  }
  return any ? max_dev : std::numeric_limits<double>::infinity();
}

InverseResponseRecord InverseResponseFit::Run(ceres::Problem* problem, std::vector<double>* p,
                                              const std::function<void()>& solve) {
  problem->GetResidualBlocks(&event_blocks_);
  for (Energy& k : energies_) {
    k.block = new PeakResidual(np_);
    k.target = k.e_beam;
    problem->AddResidualBlock(k.block, nullptr, p->data());
  }
  InverseResponseRecord record;
  record.regulariser_weight = event_loss_.weight();
  // Windows from the starting parameters (the regression), targets at E_beam.
  RefitPeaks(*p);
  std::vector<double> best = *p;
  double best_dev = std::numeric_limits<double>::infinity();
  for (int it = 1; it <= config_.max_iterations; ++it) {
    for (Energy& k : energies_) k.block->SetTarget(k.target);
    solve();
    record.iterations = it;
    const double dev = RefitPeaks(*p);
    if (dev < best_dev) {
      best_dev = dev;
      best = *p;
    }
    if (dev < config_.tolerance) break;
    // Move the window-mean target by the peak's miss: it is the fitted peak, not the window
    // mean, that must land on E_beam; the χ² term's pull is absorbed the same way.
    for (Energy& k : energies_) {
      if (k.usable) k.target += k.e_beam - k.peak;
    }
  }
  // The two-step peak jitters with the binning (docs), so the iteration may end on a worse
  // step than an earlier one: keep the best, and its windows for the covariance.
  if (best != *p) {
    *p = best;
    RefitPeaks(*p);
  }
  record.max_peak_deviation = best_dev;
  record.converged = best_dev < config_.tolerance;
  return record;
}

void InverseResponseFit::PropagateCovariance(ceres::Problem* problem, int64_t ndf,
                                             CalibrationConstants* out) {
  CalibrationConstants& c = *out;
  ceres::Problem::EvaluateOptions options;
  options.residual_blocks = event_blocks_;
  options.num_threads = 1;
  double cost = 0;  // ½ ε Σρ
  if (!problem->Evaluate(options, &cost, nullptr, nullptr, nullptr)) {
    throw std::runtime_error("residual evaluation failed at the inverse-response solution");
  }
  const double eps = event_loss_.weight();
  const double s2 = ndf > 0 ? 2 * cost / eps / static_cast<double>(ndf) : 1.0;  // χ²/ndf
  // p = M⁻¹ Jᵀ y with M = JᵀJ = R + ε H (R from the peak rows r_k, H the events' AᵀWA).
  // The peak targets carry the noise of the peaks, Var(r-residual) = σ_μ²/σ_m²; the event
  // rows that of the events, ε s². So Cov = M⁻¹ (ε² s² H + Σ w_k r_k r_kᵀ) M⁻¹, with
  // ε H = M − R.
  const Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> m_inv(
      c.covariance.data(), np_, np_);
  Eigen::MatrixXd r = Eigen::MatrixXd::Zero(np_, np_), r_w = r;
  for (const Energy& k : energies_) {
    if (!k.usable) continue;
    const Eigen::VectorXd row = k.block->row();
    r += row * row.transpose();
    r_w += (k.peak_error * k.peak_error * k.block->inv_sigma() * k.block->inv_sigma()) * row *
           row.transpose();
  }
  const Eigen::MatrixXd m = m_inv.inverse();
  const Eigen::MatrixXd cov = m_inv * (eps * s2 * (m - r) + r_w) * m_inv;
  Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
      c.covariance.data(), np_, np_) = 0.5 * (cov + cov.transpose());
  for (int k = 0; k < np_; ++k) {
    c.errors[k] = std::sqrt(std::max(c.covariance[static_cast<size_t>(k) * np_ + k], 0.0));
  }
}

std::unique_ptr<InverseResponseFit> MakeInverseResponseFit(
    const CalibConfig& config, std::span<const EventFeatures* const> rows) {
  if (config.objective != FitObjective::kInverseResponse) return nullptr;
  return std::make_unique<InverseResponseFit>(config.inverse_response, config.model,
                                              config.n_scale, rows, config.linearity_peak_fit);
}

}  // namespace sdhcal::calib
