// Calibration constants and their JSON file (SPEC §7): the model, the parameters by name
// with errors, the covariance, the N scale, χ²/ndf, the event counts and the selection.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "calib/energy_model.h"
#include "calib/fit_choice.h"
#include "calib/linearity_correction.h"
#include "calib/selection.h"

namespace sdhcal::calib {

/// How the inverse-response iteration ended (recorded in the constants JSON).
struct InverseResponseRecord {
  double regulariser_weight = 0;  ///< ε: weight of the per-event χ² against the peak terms
  int iterations = 0;             ///< peak refits / solves after the starting regression
  bool converged = false;         ///< max |μ_k/E_beam − 1| fell below the tolerance
  double max_peak_deviation = 0;  ///< that maximum at the kept step, training half
};

struct CalibrationConstants {
  EnergyModel model = EnergyModel::kStandard;
  double n_scale = kDefaultNScale;  ///< the quadratics' argument is x = N · n_scale
  std::vector<std::string> names;   ///< ParameterNames(model)
  std::vector<double> values;       ///< GeV per hit
  std::vector<double> errors;       ///< √diag(covariance)
  std::vector<double> covariance;   ///< row-major n × n, in the order of `names`
  /// Covariance = (JᵀJ)⁻¹ · χ²/ndf: the weights 1/E_beam fix the errors only up to a
  /// common factor, so the fit's own scatter sets it.
  bool covariance_scaled = true;
  double chi2 = 0;  ///< Σ (E_beam − E_reco)² / E_beam over the training events, GeV
  int64_t ndf = 0;  ///< training events − parameters
  int64_t events_read = 0;      ///< rows given to the calibrator
  int64_t events_selected = 0;  ///< rows passing the event selection
  int64_t events_training = 0;  ///< selected rows in the training half (used by the fit)
  TrainingSplit train = TrainingSplit::kEven;
  EventSelection selection;
  bool fiducial_applied = false;
  LossKind loss = LossKind::kNone;
  double loss_scale = 1.0;            ///< √GeV, see CalibConfig
  FitObjective objective = FitObjective::kRegression;
  InverseResponseRecord inverse_response;  ///< meaningful for kInverseResponse only
  /// Distinct beam energies of the training set, ascending (left empty when there are more
  /// than 256, i.e. not beam runs).
  std::vector<double> energies_gev;
  std::string solver;                 ///< e.g. "ceres DENSE_QR, 4096-event blocks"
  std::string termination;            ///< Ceres' termination message
  int iterations = 0;
  /// Optional response correction fitted after the model (degree 0 = none).
  LinearityCorrection linearity;

  /// E_reco (GeV) of one event with these constants: the model, then the linearity
  /// correction when there is one.
  double Evaluate(const EventFeatures& f) const {
    return linearity.Apply(EvaluateModel(f));
  }
  /// The model alone (GeV), without the linearity correction.
  double EvaluateModel(const EventFeatures& f) const {
    return EvaluateEnergy(model, values, n_scale, f);
  }
  /// Parameter value by name; throws std::out_of_range.
  double Value(const std::string& name) const;
};

/// Writes the constants JSON atomically. Numbers are written so they read back exactly.
void WriteConstantsJson(const std::string& path, const CalibrationConstants& c);
/// The JSON text itself.
std::string ConstantsToJsonText(const CalibrationConstants& c);

/// Reads a constants JSON. Throws InputError: "file:line: invalid JSON: …" for a syntax error,
/// "file: /json/pointer: reason" for a missing or wrong field.
CalibrationConstants ReadConstantsJson(const std::string& path);
/// Parses JSON text; `path` is used in error messages only.
CalibrationConstants ConstantsFromJsonText(const std::string& text, const std::string& path);

}  // namespace sdhcal::calib
