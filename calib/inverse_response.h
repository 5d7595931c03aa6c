// The inverse-response objective (docs/CALIBRATION.md §2, "Inverse response"): the least-χ²
// fit predicts E_beam from the hit counts, a regression that pulls the peaks of the ends of
// the energy range towards the middle. This fit instead puts each training energy's
// two-step-Gaussian peak on its beam energy; the per-event χ², with a weight ε, fixes the
// directions that the (typically 8) peaks leave free or determine poorly, and so keeps the
// resolution.
//
// For a fixed window membership S_k (the training events of energy k whose E lies in the
// second Gaussian fit's window) the window mean m_k(p) = p · mean_{i∈S_k} basis_i is linear
// in p, so Ceres minimises the linear problem
//   Σ_k ((m_k(p) − T_k) / σ_{m,k})² + ε Σ_i (E_beam,i − E_i)² / E_beam,i,
// and an outer iteration refits the peaks μ_k, recomputes S_k and moves T_k by E_beam − μ_k
// so that the fitted peaks (not the window means) approach E_beam.
#pragma once

#include <ceres/ceres.h>

#include <Eigen/Dense>
#include <functional>
#include <memory>
#include <span>
#include <vector>

#include "calib/constants.h"
#include "calib/energy_model.h"
#include "fit/two_step_gaussian.h"

namespace sdhcal::calib {

struct InverseResponseConfig {
  /// ε: weight of the per-event χ² (robust loss included) against the peak terms, which are
  /// in units of their standard errors. Measured on the demo's runs (docs): 1e-3 lets the 8
  /// peaks pull the 9–10 parameters into poorly determined directions (R/E 34 % at 10 GeV);
  /// 1e-2 … 3 give the same linearity within its noise, 1 the best resolution.
  double regulariser_weight = 1.0;
  double tolerance = 1e-4;  ///< stop when every constrained peak has |μ_k/E_beam − 1| below it
  /// Peak refits at most. The two-step peak moves by up to about its error with the bin edges,
  /// so on the demo's runs the tolerance is not reached and the best of these steps is kept.
  int max_iterations = 20;
  int min_events = 50;  ///< energies with fewer training events are left to the χ²
};

/// ρ(s) = weight · s on a whole residual block: the event blocks' ε (a Ceres ScaledLoss
/// would do the same but does not expose its weight).
class WeightLoss final : public ceres::LossFunction {
 public:
  explicit WeightLoss(double weight) : weight_(weight) {}
  void Evaluate(double s, double rho[3]) const override {
    rho[0] = weight_ * s;
    rho[1] = weight_;
    rho[2] = 0;
  }
  double weight() const { return weight_; }

 private:
  double weight_;
};

class PeakResidual;
struct CalibConfig;

/// One inverse-response fit over the training rows. Usage (calib/calibrator.cc): attach
/// event_loss() to every per-event residual block, solve that (the regression, scaled by ε),
/// then Run(); compute the covariance of the problem unscaled and PropagateCovariance().
class InverseResponseFit {
 public:
  InverseResponseFit(const InverseResponseConfig& config, EnergyModel model, double n_scale,
                     std::span<const EventFeatures* const> rows, const fit::TwoStepConfig& peaks);
  ~InverseResponseFit();

  ceres::LossFunction* event_loss() { return &event_loss_; }

  /// Adds one peak block per beam energy with ≥ min_events training events to `problem`
  /// (whose blocks so far are the event blocks) and iterates from the current parameters
  /// `*p`: set the peak blocks, `solve()`, refit the peaks, move the targets. Leaves `*p` at
  /// the step with the smallest max |μ_k/E_beam − 1| and returns how it ended.
  InverseResponseRecord Run(ceres::Problem* problem, std::vector<double>* p,
                            const std::function<void()>& solve);

  /// Replaces `out`'s covariance, which must hold (JᵀJ)⁻¹ = M⁻¹ of the final linear problem
  /// (as the calibrator computes it, unscaled), by its propagation of the inputs' noise:
  /// each peak target varies with its peak's error, each event with the fit's own scatter
  /// (χ²/ndf); then sets the errors.
  void PropagateCovariance(ceres::Problem* problem, int64_t ndf, CalibrationConstants* out);

 private:
  struct Energy;  // one beam energy: its rows, target, current peak and block
  // Refits every energy's peak at p; sets the window means and errors; returns the largest
  // |μ_k/E_beam − 1| over the energies with a usable peak.
  double RefitPeaks(const std::vector<double>& p);

  InverseResponseConfig config_;
  fit::TwoStepConfig peak_fit_;
  int np_;
  Eigen::MatrixXd basis_;  ///< rows × parameters, the model basis of each training row
  std::vector<Energy> energies_;
  std::vector<ceres::ResidualBlockId> event_blocks_;
  WeightLoss event_loss_;
};

/// The fit for `config.inverse_response` over the training rows when `config.objective` is
/// kInverseResponse, else nullptr.
std::unique_ptr<InverseResponseFit> MakeInverseResponseFit(
    const CalibConfig& config, std::span<const EventFeatures* const> rows);

}  // namespace sdhcal::calib
