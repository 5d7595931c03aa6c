// Optional second calibration stage: a smooth response correction fitted to the peak
// positions of the training half (docs/CALIBRATION.md §2). The least-χ² fit of SPEC §5
// predicts E_beam from the hit counts, i.e. it is a regression: it pulls the ends of the
// energy range towards the middle (+3 % at 10 GeV, −3 % at 80 GeV on our simulation). This
// stage maps the model's E to E · k(ln(E / e_ref)), k a polynomial fitted so that each
// training energy's two-step-Gaussian peak lands on its beam energy.
#pragma once

#include <functional>
#include <span>
#include <vector>

#include "calib/energy_model.h"
#include "fit/two_step_gaussian.h"

namespace sdhcal::calib {

struct LinearityPoint {
  double energy_gev = 0;      ///< beam energy
  double peak_gev = 0;        ///< two-step Gaussian mean of the uncorrected E on the training half
  double peak_error_gev = 0;  ///< its error
  int64_t events = 0;         ///< training events at this energy
};

struct LinearityCorrection {
  /// Beyond the fitted peaks k follows its tangent at the end for at most this distance in
  /// x (a factor 1.65 in energy), then stays constant: half of the end energies' own
  /// distributions lies beyond their peaks, and a clamp there would kink them.
  static constexpr double kTangentReach = 0.5;

  int degree = 0;                   ///< polynomial degree; 0 = no correction
  double e_ref_gev = 1;             ///< x = ln(E / e_ref_gev); geometric mean of the peaks
  double x_min = 0, x_max = 0;      ///< x range of the fitted peaks
  std::vector<double> coefficients;  ///< k(x) = Σ_i coefficients[i] x^i, degree + 1 of them
  std::vector<LinearityPoint> points;  ///< the peaks the polynomial was fitted to

  bool enabled() const { return !coefficients.empty(); }
  /// The corrected energy (GeV). E ≤ 0 is returned unchanged.
  double Apply(double e_gev) const;
};

/// Fits the correction of `degree` (≥ 1) to the rows (training events, several beam energies)
/// whose uncorrected energy is `energy(row)`. Per beam energy the two-step Gaussian gives the
/// peak μ ± σ_μ; k is the weighted least-squares polynomial through (ln(μ/e_ref), E_beam/μ).
/// Throws std::invalid_argument when fewer than degree + 1 energies have a usable peak.
LinearityCorrection FitLinearityCorrection(
    std::span<const EventFeatures* const> rows,
    const std::function<double(const EventFeatures&)>& energy, int degree,
    const fit::TwoStepConfig& peak_fit = {});

}  // namespace sdhcal::calib
