// Systematic uncertainties of the energy report (paper §3.2): the two-step recipe is re-run
// under each documented variation of the method (binning, second-fit window, first-fit
// range) and of the event selection; each source contributes its largest shift, and the
// sources add in quadrature. docs/CALIBRATION.md documents the variations and the rule.
#pragma once

#include <string>
#include <vector>

#include "analysis/apply_constants.h"
#include "analysis/energy_report.h"
#include "calib/selection.h"
#include "fit/two_step_gaussian.h"

namespace sdhcal::report {

/// One variation: a changed recipe, or a changed selection with the nominal recipe.
struct Variation {
  std::string source;  ///< e.g. "binning", "selection_fiducial"
  std::string name;    ///< e.g. "width x0.5", "fiducial 15..85 cm"
  fit::TwoStepConfig two_step;
  calib::EventSelection selection;
  bool reselect = false;  ///< the selection differs from the nominal one
};

/// The variations of SystematicsConfig around a nominal recipe and selection. Selection cuts
/// that are off (max_track_hit_fraction >= 1, max_shower_start < 0, no fiducial cut) are not
/// varied; a window that would be <= 0 is skipped.
std::vector<Variation> BuildVariations(const SystematicsConfig& config,
                                       const fit::TwoStepConfig& nominal,
                                       const calib::EventSelection& selection,
                                       bool fiducial_applied);

/// The combination rule at one energy: for each source, the largest |shift| of each quantity
/// among its converged variations; then the quadratic sum over the sources. A quantity no
/// converged variation measured gets 0 from that source.
PointQuantityArray CombineShifts(const std::vector<const VariationRow*>& rows);

/// Runs every variation at every energy of `report.points` (nominal samples in `nominal`,
/// reselected samples from `table`), and fills report.systematics, report.systematic_sources
/// and each point's syst.
void AddSystematics(const calib::FeatureTable& table, const calib::CalibrationConstants& standard,
                    const calib::CalibrationConstants& ht, const ReportConfig& config,
                    const EnergySamples& nominal, EnergyReport& report);

}  // namespace sdhcal::report
