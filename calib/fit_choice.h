// The calibrator's two named choices, with their names in the flags and the constants JSON:
// the robust loss per event and what the fit makes right (docs/CALIBRATION.md).
#pragma once

#include <string>

namespace sdhcal::calib {

/// Robust loss of the calibration χ² (applied per event).
enum class LossKind { kNone, kHuber, kCauchy };
std::string LossName(LossKind loss);
/// Parses "none" / "huber" / "cauchy"; throws std::invalid_argument otherwise.
LossKind ParseLoss(const std::string& name);

/// What the calibration fit makes right (docs/CALIBRATION.md §2): the regression minimises the
/// per-event χ²; the inverse response puts each training energy's two-step peak on E_beam.
enum class FitObjective { kRegression, kInverseResponse };
std::string ObjectiveName(FitObjective objective);
/// Parses "regression" / "inverse_response"; throws std::invalid_argument naming --objective.
FitObjective ParseObjective(const std::string& name);

}  // namespace sdhcal::calib
