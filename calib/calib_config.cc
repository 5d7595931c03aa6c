// CalibConfig::Validate: every calibration setting in its valid range, named with its flag.
#include <cmath>
#include <stdexcept>
#include <string>

#include "calib/calibrator.h"
#include "calib/selection.h"

namespace sdhcal::calib {

void CalibConfig::Validate() const {
  const auto require = [](bool ok, const std::string& what) {
    if (!ok) throw std::invalid_argument("calibration settings: " + what);
  };
  require(n_scale > 0 && std::isfinite(n_scale), "n_scale (--n_scale) must be > 0");
  require(loss_scale > 0 && std::isfinite(loss_scale), "loss_scale (--loss_scale) must be > 0");
  require(chunk_events >= 1, "chunk_events (--chunk_events) must be >= 1");
  require(max_iterations >= 1, "max_iterations must be >= 1");
  require(linearity_degree >= 0 && linearity_degree <= 6,
          "linearity_degree (--linearity_degree) must be in 0 … 6");
  require(objective == FitObjective::kRegression || objective == FitObjective::kInverseResponse,
          "objective (--objective) must be regression or inverse_response");
  const InverseResponseConfig& ir = inverse_response;
  require(ir.regulariser_weight > 0 && std::isfinite(ir.regulariser_weight),
          "inverse_response.regulariser_weight must be > 0");
  require(ir.tolerance > 0 && std::isfinite(ir.tolerance),
          "inverse_response.tolerance must be > 0");
  require(ir.max_iterations >= 1, "inverse_response.max_iterations must be >= 1");
  require(ir.min_events >= 2, "inverse_response.min_events must be >= 2");
  ValidateSelection(selection);
}

}  // namespace sdhcal::calib
