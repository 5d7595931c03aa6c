// The Ceres calibrator (SPEC §5): minimises χ² = Σ (E_beam − E_reco)² / E_beam over the
// selected training events. Residual blocks each cover a chunk of events and carry an
// analytic Jacobian (the models are linear in their parameters); DENSE_QR; the covariance
// comes from ceres::Covariance (DENSE_SVD).
#pragma once

#include <string>
#include <vector>

#include "calib/constants.h"
#include "calib/fit_choice.h"
#include "calib/energy_model.h"
#include "calib/feature_table.h"
#include "calib/inverse_response.h"
#include "calib/selection.h"
#include "fit/two_step_gaussian.h"

namespace sdhcal::calib {

struct CalibConfig {
  EnergyModel model = EnergyModel::kStandard;
  double n_scale = kDefaultNScale;             ///< x = N · n_scale (SPEC §5: e.g. 1/1000)
  TrainingSplit train = TrainingSplit::kEven;  ///< SPEC §5: even event numbers by default
  EventSelection selection;
  /// Robust loss ρ(s) applied to each event's s = r², r = (E_beam − E_reco)/√E_beam in √GeV.
  /// Default Huber: with the cubic linearity correction it calibrated best on the simulated
  /// beam runs (docs/CALIBRATION.md, "Choosing the defaults"); Paper() has none.
  LossKind loss = LossKind::kHuber;
  double loss_scale = 1.0;  ///< √GeV: r beyond which Huber/Cauchy down-weight (≈ 2–3 σ at 10–80 GeV)
  /// Starting values, NumParameters(model) of them; empty = alpha0 = beta0 = gamma0 (= c) =
  /// Σ E_beam / Σ N over the training events, the rest 0.
  std::vector<double> start;
  int chunk_events = 4096;  ///< events per residual block
  /// With loss none, each block is stored as the R factor of its chunk's weighted design
  /// matrix (QᵀA = R, plus one constant residual carrying |y|² − |Qᵀy|²): the same χ², the
  /// same gradient and JᵀJ, 11 residuals per block instead of chunk_events. false keeps one
  /// residual per event (always the case with a robust loss).
  bool compress_blocks = true;
  int max_iterations = 100;
  /// Degree of the linearity correction fitted to the training peaks after the model
  /// (calib/linearity_correction.h); 0 = none, the paper's calibration as it stands (Paper()).
  int linearity_degree = 3;
  fit::TwoStepConfig linearity_peak_fit;  ///< how those peaks are fitted (also the objective's)
  /// kRegression: least χ² as above. kInverseResponse: each training energy's two-step peak
  /// on E_beam, the χ² (with `loss`) as the regulariser (calib/inverse_response.h).
  FitObjective objective = FitObjective::kRegression;
  InverseResponseConfig inverse_response;  ///< settings of kInverseResponse

  /// The paper's recipe (§3.2, after the SDHCAL technological paper): the plain least χ² of
  /// E_beam against E_reco, no robust loss, no linearity correction; everything else as the
  /// defaults. configs/calib_paper.flags holds the same settings as flags.
  static CalibConfig Paper() {
    CalibConfig c;
    c.objective = FitObjective::kRegression;
    c.loss = LossKind::kNone;
    c.linearity_degree = 0;
    return c;
  }

  /// Throws std::invalid_argument naming the field (and its `sdhcal calibrate` flag) and the
  /// valid range: n_scale, loss_scale > 0; chunk_events, max_iterations >= 1;
  /// linearity_degree in 0 … 6; a known objective; the inverse response's weight and
  /// tolerance > 0, its iterations >= 1, min_events >= 2; a fiducial square with max > min.
  void Validate() const;
};

struct CalibrationResult {
  CalibrationConstants constants;
  std::string brief_report;  ///< ceres::Solver::Summary::BriefReport()
  std::string full_report;   ///< FullReport()
};

/// Calibrates `config.model` on `table`. Throws std::invalid_argument when no event is
/// selected, fewer events than parameters remain, or `start` has the wrong size; throws
/// std::runtime_error when Ceres fails or the covariance is not computable.
CalibrationResult Calibrate(const FeatureTable& table, const CalibConfig& config);

/// The selected training rows of `table` (pointers into it), as Calibrate uses them.
std::vector<const EventFeatures*> SelectTraining(const FeatureTable& table,
                                                 const CalibConfig& config,
                                                 int64_t* n_selected = nullptr,
                                                 bool* fiducial_applied = nullptr);

/// Independent reference: the same weighted least squares solved in closed form with Eigen
/// (normal equations AᵀWA p = AᵀW y, W = 1/E_beam, LDLT). Returns the parameters.
std::vector<double> SolveClosedForm(const std::vector<const EventFeatures*>& rows,
                                    EnergyModel model, double n_scale);

}  // namespace sdhcal::calib
