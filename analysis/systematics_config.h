// The variations behind the energy report's systematic uncertainties (paper §3.2: the errors
// include "the method used to estimate the energy resolution" and "the hadronic events
// selection criteria"). docs/CALIBRATION.md lists them and the combination rule.
#pragma once

#include <vector>

namespace sdhcal::report {

struct SystematicsConfig {
  bool enabled = true;
  /// Source "binning": the Freedman–Diaconis width × each factor, and `fixed_bins` equal bins
  /// over the same range (0 = no fixed-bins variation).
  std::vector<double> bin_width_factors = {0.5, 2.0};
  int fixed_bins = 40;
  /// Source "fit_window": the second fit's half-window, nominal ± this (in first-fit σ).
  double window_step_sigmas = 0.25;
  /// Source "first_fit_range": the first fit drops the tails beyond these quantiles.
  std::vector<double> first_fit_tails = {0.01, 0.05};
  /// Selection sources, each cut moved both ways where it is on (the constants stay fixed;
  /// only the evaluated sample changes):
  int min_tracks_step = 1;            ///< "selection_min_tracks": min_tracks ± 1 (never < 0)
  double track_fraction_step = 0.1;   ///< "selection_track_fraction": max N_HT/Nhit ± 0.1
  double fiducial_step_cm = 5.0;      ///< "selection_fiducial": the square ± 5 cm per side
  int shower_start_step = 3;          ///< "selection_shower_start": max_shower_start ± 3 layers
  /// Source "time_correction" (when the report's counts are corrected for the time in spill,
  /// ReportConfig::time_correction): the fit degree ± this (within 1 … 6), and the fit range
  /// without its first `time_range_trim` or its last 2 × `time_range_trim` (a fraction of it).
  int time_degree_step = 1;
  double time_range_trim = 0.1;

  /// Throws std::invalid_argument naming the field and its valid range.
  void Validate() const;
};

}  // namespace sdhcal::report
