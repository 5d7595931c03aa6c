#include "calib/fit_choice.h"

#include <stdexcept>

namespace sdhcal::calib {

std::string LossName(LossKind loss) {
  switch (loss) {
    case LossKind::kNone: return "none";
    case LossKind::kHuber: return "huber";
    case LossKind::kCauchy: return "cauchy";
  }
  return "?";
}

LossKind ParseLoss(const std::string& name) {
  if (name == "none") return LossKind::kNone;
  if (name == "huber") return LossKind::kHuber;
  if (name == "cauchy") return LossKind::kCauchy;
  throw std::invalid_argument("unknown loss '" + name + "' (expected none, huber or cauchy)");
}

std::string ObjectiveName(FitObjective objective) {
  return objective == FitObjective::kInverseResponse ? "inverse_response" : "regression";
}

FitObjective ParseObjective(const std::string& name) {
  if (name == "regression") return FitObjective::kRegression;
  if (name == "inverse_response") return FitObjective::kInverseResponse;
  throw std::invalid_argument("unknown objective '" + name +
                              "' (--objective: expected regression or inverse_response)");
}

}  // namespace sdhcal::calib
