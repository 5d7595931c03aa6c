// Systematic uncertainties of the energy report (paper §3.2): the two-step recipe is re-run
// under each documented variation of the method (binning, second-fit window, first-fit
// range) and of the event selection; each source contributes its largest shift, and the
// sources add in quadrature. docs/CALIBRATION.md documents the variations and the rule.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "analysis/apply_constants.h"
#include "analysis/energy_report.h"
#include "calib/selection.h"
#include "calib/time_correction.h"
#include "fit/two_step_gaussian.h"

namespace sdhcal::report {

/// One variation: a changed recipe, or a changed selection with the nominal recipe.
struct Variation {
  std::string source;  ///< e.g. "binning", "selection_fiducial"
  std::string name;    ///< e.g. "width x0.5", "fiducial 15..85 cm"
  fit::TwoStepConfig two_step;
  calib::EventSelection selection;
  bool reselect = false;  ///< the selection differs from the nominal one
  /// A refitted time-in-spill correction (source "time_correction"), or none.
  std::optional<calib::TimeCorrectionConfig> time_correction;
};

/// The variations of SystematicsConfig around a nominal recipe and selection. Selection cuts
/// that are off (max_track_hit_fraction >= 1, max_shower_start < 0, no fiducial cut) are not
/// varied; a window that would be <= 0 is skipped.
std::vector<Variation> BuildVariations(const SystematicsConfig& config,
                                       const fit::TwoStepConfig& nominal,
                                       const calib::EventSelection& selection,
                                       bool fiducial_applied);

/// The variations of source "time_correction" around the nominal correction `nominal`
/// (fit_max_s set): degree ± time_degree_step within 1 … 6, the range without its first
/// time_range_trim and without its last 2 × time_range_trim. Each has the nominal recipe and
/// selection and is reselected (its table refitted and corrected).
std::vector<Variation> BuildTimeCorrectionVariations(const SystematicsConfig& config,
                                                     const calib::TimeCorrectionConfig& nominal,
                                                     const fit::TwoStepConfig& recipe,
                                                     const calib::EventSelection& selection);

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
