#include "calib/calibrator.h"

#include <ceres/ceres.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

namespace sdhcal::calib {
namespace {

constexpr int kMaxParams = 10;
constexpr size_t kMaxListedEnergies = 256;  // beam energies listed in the constants

// One residual per event, r_i = (E_beam − Σ p_k b_ik) / √E_beam, for a chunk of events.
// With a robust loss ρ, the block returns r̃_i = sign(r_i) √ρ(r_i²) instead, so that
// ½ Σ r̃_i² = ½ Σ ρ(r_i²) exactly (a per-event loss; a Ceres LossFunction on the block
// would act on the chunk's summed squares), with dr̃/dp = ρ′ r / r̃ · dr/dp.
class EventChunkResidual : public ceres::CostFunction {
 public:
  EventChunkResidual(EnergyModel model, double n_scale, const EventFeatures* const* rows,
                     int count, const ceres::LossFunction* loss)
      : model_(model), n_scale_(n_scale), rows_(rows), count_(count), loss_(loss) {
    set_num_residuals(count);
    mutable_parameter_block_sizes()->push_back(NumParameters(model));
  }

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const int np = NumParameters(model_);
    const double* p = parameters[0];
    double* jac = jacobians ? jacobians[0] : nullptr;
    double basis[kMaxParams];
    for (int i = 0; i < count_; ++i) {
      const EventFeatures& f = *rows_[i];
      ModelBasis(model_, f, n_scale_, basis);
      double e = 0;
      for (int k = 0; k < np; ++k) e += p[k] * basis[k];
      const double w = 1.0 / std::sqrt(f.energy_gev);
      double r = (f.energy_gev - e) * w;
      double dscale = 1.0;  // d r̃ / d r
      if (loss_) {
        double rho[3];
        const double s = r * r;
        loss_->Evaluate(s, rho);
        const double rt = std::copysign(std::sqrt(std::max(rho[0], 0.0)), r);
        dscale = rt != 0 ? rho[1] * r / rt : std::sqrt(rho[1]);  // ρ(s) may round to 0
        r = rt;
      }
      residuals[i] = r;
      if (jac) {
        double* row = jac + static_cast<size_t>(i) * np;
        for (int k = 0; k < np; ++k) row[k] = -basis[k] * w * dscale;
      }
    }
    return true;
  }

 private:
  const EnergyModel model_;
  const double n_scale_;
  const EventFeatures* const* rows_;
  const int count_;
  const ceres::LossFunction* loss_;
};

// A chunk of the linear problem r = W½ (y − A p) stored through the QR factorisation of its
// weighted design matrix: residuals z − R p (np of them) and one constant √(|y|² − |z|²),
// whose squares sum to the chunk's χ² for every p.
class CompressedChunkResidual : public ceres::CostFunction {
 public:
  CompressedChunkResidual(EnergyModel model, double n_scale, const EventFeatures* const* rows,
                          int count)
      : np_(NumParameters(model)) {
    // QR of the augmented matrix [A y]: its R holds R (top-left), z = Qᵀy (last column) and
    // |y − Q z| (the corner), without forming Q.
    Eigen::MatrixXd ay(count, np_ + 1);
    double basis[kMaxParams];
    for (int i = 0; i < count; ++i) {
      const EventFeatures& f = *rows[i];
      ModelBasis(model, f, n_scale, basis);
      const double w = 1.0 / std::sqrt(f.energy_gev);
      for (int k = 0; k < np_; ++k) ay(i, k) = basis[k] * w;
      ay(i, np_) = f.energy_gev * w;
    }
    Eigen::HouseholderQR<Eigen::MatrixXd> qr(ay);
    const int m = std::min(count, np_ + 1);
    Eigen::MatrixXd r_aug = Eigen::MatrixXd::Zero(np_ + 1, np_ + 1);
    r_aug.topRows(m) = qr.matrixQR().topRows(m).triangularView<Eigen::Upper>();
    r_ = r_aug.topLeftCorner(np_, np_);
    z_ = r_aug.col(np_).head(np_);
    rest_ = std::abs(r_aug(np_, np_));
    set_num_residuals(np_ + 1);
    mutable_parameter_block_sizes()->push_back(np_);
  }

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    Eigen::Map<const Eigen::VectorXd> p(parameters[0], np_);
    Eigen::Map<Eigen::VectorXd> res(residuals, np_);
    res = z_ - r_ * p;
    residuals[np_] = rest_;
    if (jacobians && jacobians[0]) {
      Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> j(
          jacobians[0], np_ + 1, np_);
      j.topRows(np_) = -r_;
      j.row(np_).setZero();
    }
    return true;
  }

 private:
  const int np_;
  Eigen::MatrixXd r_;
  Eigen::VectorXd z_;
  double rest_ = 0;
};

// A block with a constant Jacobian: the R factor of a chunk's Jacobian J (rows × np,
// row-major) taken at the solution; residuals R p. Its RᵀR equals JᵀJ.
class FixedJacobianBlock : public ceres::CostFunction {
 public:
  FixedJacobianBlock(const double* jacobian, int rows, int np) : np_(np) {
    Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> j(
        jacobian, rows, np);
    Eigen::HouseholderQR<Eigen::MatrixXd> qr(j);
    const int m = std::min(rows, np);
    r_ = Eigen::MatrixXd::Zero(np, np);
    r_.topRows(m) = qr.matrixQR().topRows(m).triangularView<Eigen::Upper>();
    set_num_residuals(np);
    mutable_parameter_block_sizes()->push_back(np);
  }
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    // Only the Jacobian matters for the covariance; the residual is R p (p₀ folded away).
    Eigen::Map<const Eigen::VectorXd> p(parameters[0], np_);
    Eigen::Map<Eigen::VectorXd>(residuals, np_) = r_ * p;
    if (jacobians && jacobians[0]) {
      Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
          jacobians[0], np_, np_) = r_;
    }
    return true;
  }

 private:
  const int np_;
  Eigen::MatrixXd r_;
};

std::unique_ptr<ceres::LossFunction> MakeLoss(LossKind loss, double scale) {
  switch (loss) {
    case LossKind::kNone: return nullptr;
    case LossKind::kHuber: return std::make_unique<ceres::HuberLoss>(scale);
    case LossKind::kCauchy: return std::make_unique<ceres::CauchyLoss>(scale);
  }
  return nullptr;
}

// The distinct beam energies of the training rows (when few) into c->energies_gev; returns
// the starting parameters: config.start, or alpha0 = beta0 = gamma0 (= c) = Σ E / Σ N.
std::vector<double> StartingValues(const CalibConfig& config,
                                   const std::vector<const EventFeatures*>& rows,
                                   CalibrationConstants* out) {
  const EnergyModel model = config.model;
  const int np = NumParameters(model);
  std::vector<double> energies;  // distinct values, tracked while there are few
  bool few_energies = true;
  double sum_e = 0, sum_n = 0;
  for (const EventFeatures* f : rows) {
    if (few_energies && (energies.empty() || energies.back() != f->energy_gev) &&
        std::find(energies.begin(), energies.end(), f->energy_gev) == energies.end()) {
      energies.push_back(f->energy_gev);
      few_energies = energies.size() <= kMaxListedEnergies;
    }
    sum_e += f->energy_gev;
    sum_n += ModelN(model, *f);
  }
  if (few_energies) {
    std::sort(energies.begin(), energies.end());
    out->energies_gev = std::move(energies);
  }

  std::vector<double> p(np, 0.0);
  if (!config.start.empty()) {
    if (config.start.size() != static_cast<size_t>(np)) {
      throw std::invalid_argument("start has " + std::to_string(config.start.size()) +
                                  " values; the " + ModelName(model) + " model has " +
                                  std::to_string(np));
    }
    p = config.start;
  } else {
    const double w0 = sum_n > 0 ? sum_e / sum_n : 0.0;
    p[0] = p[3] = p[6] = w0;
    if (model == EnergyModel::kHtWeighted) p[9] = w0;
  }
  return p;
}

// One residual block per chunk of events (QR-compressed with loss none). `block_loss` scales
// a whole block (the inverse response's ε weight; nullptr for the regression).
void AddResidualBlocks(const CalibConfig& config, const std::vector<const EventFeatures*>& rows,
                       ceres::LossFunction* loss, bool compress, ceres::LossFunction* block_loss,
                       std::vector<double>* params, ceres::Problem* problem) {
  const EnergyModel model = config.model;
  for (size_t begin = 0; begin < rows.size(); begin += config.chunk_events) {
    const int count =
        static_cast<int>(std::min<size_t>(config.chunk_events, rows.size() - begin));
    ceres::CostFunction* cost =
        compress ? static_cast<ceres::CostFunction*>(
                       new CompressedChunkResidual(model, config.n_scale, &rows[begin], count))
                 : new EventChunkResidual(model, config.n_scale, &rows[begin], count, loss);
    problem->AddResidualBlock(cost, block_loss, params->data());
  }
}

// Solves the problem (DENSE_QR, near-undamped LM) and records the solver in *c; throws
// std::runtime_error when Ceres fails.
ceres::Solver::Summary Solve(const CalibConfig& config, bool compress, ceres::Problem* problem,
                             CalibrationResult* result) {
  CalibrationConstants& c = result->constants;
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_QR;
  options.max_num_iterations = config.max_iterations;
  // The problem is linear (with loss none): a near-undamped first step is the exact solution.
  // LM damps by diag/radius; the scaled JᵀJ has eigenvalues down to ~1e-7, so the radius must
  // be far above 1e7 for the first step to be exact to 1e-9.
  options.initial_trust_region_radius = 1e16;
  options.max_trust_region_radius = 1e20;
  options.function_tolerance = 1e-15;
  options.parameter_tolerance = 1e-14;
  options.gradient_tolerance = 1e-20;
  // Ill-conditioned optima: "invalid" steps shrink the radius to its minimum = convergence.
  options.max_num_consecutive_invalid_steps = 1000;
  options.num_threads = 1;  // deterministic sums whatever --threads
  options.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(options, problem, &summary);
  result->brief_report = summary.BriefReport();
  result->full_report = summary.FullReport();
  c.termination = summary.message;
  c.iterations = static_cast<int>(summary.iterations.size()) - 1;
  c.solver = std::string("ceres ") + ceres::LinearSolverTypeToString(options.linear_solver_type) +
             ", " + std::to_string(config.chunk_events) + "-event blocks" +
             (compress ? " (QR-compressed)" : " (one residual per event)");
  if (!summary.IsSolutionUsable() || summary.termination_type == ceres::FAILURE) {
    throw std::runtime_error("Ceres failed: " + summary.message);
  }
  return summary;
}

// The covariance (JᵀJ)⁻¹ at the solution `p` of every block of `problem`, times `scale` (the
// fit's χ²/ndf), and the errors.
void ComputeCovariance(bool compress, double scale, ceres::Problem* problem,
                       std::vector<double>& p, CalibrationConstants* out) {
  CalibrationConstants& c = *out;
  const int np = static_cast<int>(p.size());
  // ceres::Covariance, DENSE_SVD. With one residual per event, each block's Jacobian at the
  // solution is first reduced to its R factor (same JᵀJ; the block's loss, a constant weight
  // if any, is kept), so that the SVD works on blocks × np rows instead of events × np.
  std::vector<double> p_cov = p;
  ceres::Problem::Options reduced_options;
  reduced_options.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  ceres::Problem reduced(reduced_options);
  ceres::Problem* cov_problem = problem;
  double* cov_block = p.data();
  if (!compress) {
    std::vector<double> res, jac;
    const double* params[1] = {p.data()};
    std::vector<ceres::ResidualBlockId> ids;
    problem->GetResidualBlocks(&ids);
    for (const ceres::ResidualBlockId id : ids) {
      const ceres::CostFunction* cost = problem->GetCostFunctionForResidualBlock(id);
      auto* block_loss =  // not owned by `reduced`; Ceres only takes it non-const
          const_cast<ceres::LossFunction*>(problem->GetLossFunctionForResidualBlock(id));
      const int m = cost->num_residuals();
      res.resize(m);
      jac.resize(static_cast<size_t>(m) * np);
      double* jacs[1] = {jac.data()};
      if (!cost->Evaluate(params, res.data(), jacs)) {
        throw std::runtime_error("residual evaluation failed at the solution");
      }
      reduced.AddResidualBlock(new FixedJacobianBlock(jac.data(), m, np), block_loss,
                               p_cov.data());
    }
    cov_problem = &reduced;
    cov_block = p_cov.data();
  }
  ceres::Covariance::Options cov_options;
  cov_options.algorithm_type = ceres::DENSE_SVD;
  cov_options.num_threads = 1;
  ceres::Covariance covariance(cov_options);
  std::vector<std::pair<const double*, const double*>> blocks = {{cov_block, cov_block}};
  c.covariance.assign(static_cast<size_t>(np) * np, 0.0);
  if (!covariance.Compute(blocks, cov_problem) ||
      !covariance.GetCovarianceBlock(cov_block, cov_block, c.covariance.data())) {
    throw std::runtime_error(
        "the parameter covariance is not computable (rank-deficient problem: are all "
        "thresholds populated and several beam energies present?)");
  }
  for (double& v : c.covariance) v *= scale;
  c.errors.resize(np);
  for (int k = 0; k < np; ++k) c.errors[k] = std::sqrt(std::max(c.covariance[k * np + k], 0.0));
}

}  // namespace

CalibrationResult Calibrate(const FeatureTable& table, const CalibConfig& config) {
  const EnergyModel model = config.model;
  const int np = NumParameters(model);
  if (!(config.n_scale > 0)) throw std::invalid_argument("n_scale must be > 0");
  if (config.chunk_events < 1) throw std::invalid_argument("chunk_events must be >= 1");
  CalibrationResult result;
  CalibrationConstants& c = result.constants;
  c.model = model;
  c.n_scale = config.n_scale;
  c.names = ParameterNames(model);
  c.train = config.train;
  c.selection = config.selection;
  c.loss = config.loss;
  c.loss_scale = config.loss_scale;
  c.objective = config.objective;
  c.events_read = static_cast<int64_t>(table.rows.size());
  const std::vector<const EventFeatures*> rows =
      SelectTraining(table, config, &c.events_selected, &c.fiducial_applied);
  c.events_training = static_cast<int64_t>(rows.size());
  if (rows.size() <= static_cast<size_t>(np)) {
    throw std::invalid_argument(
        "only " + std::to_string(rows.size()) + " training events pass the selection (read " +
        std::to_string(c.events_read) + ", selected " + std::to_string(c.events_selected) +
        "); need more than " + std::to_string(np));
  }
  std::vector<double> p = StartingValues(config, rows, &c);
  const std::unique_ptr<ceres::LossFunction> loss = MakeLoss(config.loss, config.loss_scale);
  const bool compress = config.compress_blocks && !loss;
  // The inverse response starts from the regression (ε-weighted: the same solution).
  const std::unique_ptr<InverseResponseFit> ir = MakeInverseResponseFit(config, rows);
  ceres::Problem::Options problem_options;
  problem_options.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  ceres::Problem problem(problem_options);
  AddResidualBlocks(config, rows, loss.get(), compress, ir ? ir->event_loss() : nullptr, &p,
                    &problem);
  const auto solve = [&] { return Solve(config, compress, &problem, &result); };
  ceres::Solver::Summary summary = solve();
  if (ir) c.inverse_response = ir->Run(&problem, &p, [&] { summary = solve(); });
  c.values = p;
  double chi2 = 0;
  for (const EventFeatures* f : rows) {
    const double d = f->energy_gev - EvaluateEnergy(model, p, config.n_scale, *f);
    chi2 += d * d / f->energy_gev;
  }
  c.chi2 = chi2;
  c.ndf = static_cast<int64_t>(rows.size()) - np;
  const double chi2_ndf = c.ndf > 0 ? 2.0 * summary.final_cost / c.ndf : 1.0;  // the fit's scatter
  ComputeCovariance(compress, ir ? 1.0 : chi2_ndf, &problem, p, &c);
  if (ir) ir->PropagateCovariance(&problem, c.ndf, &c);

  if (config.linearity_degree > 0) {
    c.linearity = FitLinearityCorrection(
        rows, [&](const EventFeatures& f) { return c.EvaluateModel(f); }, config.linearity_degree,
        config.linearity_peak_fit);
  }
  return result;
}

std::vector<const EventFeatures*> SelectTraining(const FeatureTable& table,
                                                 const CalibConfig& config, int64_t* n_selected,
                                                 bool* fiducial_applied) {
  SelectionFilter filter(config.selection, table.extra_columns);
  std::vector<const EventFeatures*> rows;
  int64_t selected = 0;
  for (const auto& f : table.rows) {
    if (!filter.Pass(f)) continue;
    ++selected;
    if (InTraining(config.train, f.event)) rows.push_back(&f);
  }
  if (n_selected) *n_selected = selected;
  if (fiducial_applied) *fiducial_applied = filter.fiducial_applied();
  return rows;
}

std::vector<double> SolveClosedForm(const std::vector<const EventFeatures*>& rows,
                                    EnergyModel model, double n_scale) {
  const int np = NumParameters(model);
  Eigen::MatrixXd ata = Eigen::MatrixXd::Zero(np, np);
  Eigen::VectorXd aty = Eigen::VectorXd::Zero(np);
  Eigen::Matrix<double, kMaxParams, 1> b;
  for (const EventFeatures* f : rows) {
    ModelBasis(model, *f, n_scale, b.data());
    const double w = 1.0 / f->energy_gev;
    const auto bv = b.head(np);
    ata.selfadjointView<Eigen::Lower>().rankUpdate(bv, w);
    aty += (w * f->energy_gev) * bv;
  }
  const Eigen::VectorXd p = ata.selfadjointView<Eigen::Lower>().ldlt().solve(aty);
  return std::vector<double>(p.data(), p.data() + np);
}

}  // namespace sdhcal::calib
