// The energy report's SVG figures: linearity (paper fig. 8), resolution (fig. 9), evolution of
// the weights with Nhit (fig. 7) and the E_reco distribution with both Gaussian fits per energy.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "calib/constants.h"
#include "calib/feature_table.h"
#include "analysis/energy_report.h"
#include "plot/plot.h"

namespace sdhcal::report {

struct ReportFigures {
  /// (file name, figure) in display order: linearity.svg, resolution.svg, evolution.svg,
  /// then ereco_<E>gev.svg per energy.
  std::vector<std::pair<std::string, plot::Figure>> files;
};

ReportFigures MakeReportFigures(const calib::FeatureTable& table, const EnergyReport& report,
                                const calib::CalibrationConstants& standard,
                                const calib::CalibrationConstants& ht,
                                const ReportConfig& config);

/// Fig. 8: E_reco vs E_beam for both methods, their linearity, and ΔE/E.
plot::Figure LinearityFigure(const EnergyReport& report);
/// Fig. 9: R/E vs E_beam with the fitted curves and the reference points, and ΔR/R.
plot::Figure ResolutionFigure(const EnergyReport& report, const ReportConfig& config);
/// Fig. 7: α′, β′, γ′ (green, blue, red) and c (magenta) of the HT model against N, with the
/// standard model's α, β, γ dashed. N from 0 to nhit_max.
plot::Figure EvolutionFigure(const calib::CalibrationConstants& standard,
                             const calib::CalibrationConstants& ht, double nhit_max);
/// The E_reco histogram of one energy for one method with the first (dashed, full range)
/// and second (solid, ±1.5 σ window) Gaussian fits; two panels: standard, HT.
plot::Figure EnergyDistributionFigure(const EnergyPoint& point);

/// File-name tag of an energy: 10 → "10gev", 12.5 → "12p5gev".
std::string EnergyTag(double energy_gev);

}  // namespace sdhcal::report
