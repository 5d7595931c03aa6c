// The beam-intensity (time-in-spill) correction (issue 33, part 2; docs/CALIBRATION.md,
// "Time in spill"). The GRPCs lose efficiency as particles accumulate during a spill, so the
// hit counts fall with the time in the spill. The collaboration's recipe, per run: profile N1,
// N2 and N3 against the time in spill, fit a polynomial f_t (pol2 by default; a slope in
// older code), and correct each event N_t → N_t + f_t(0) − f_t(t). Nhit is then N1 + N2 + N3.
// A loss of efficiency takes a fraction of each shower's hits, so the difference, the same
// for every event at a time, also narrows the Nhit distribution by about the mean loss (a
// 10 % loss at the end of a spill: about 5 %); the ratio form N_t → N_t · f_t(0) / f_t(t)
// (--time_form=ratio) scales each event instead and keeps its spread (docs/CALIBRATION.md).
//
// A run is the rows of one (run, beam energy) of the features table; the time in spill is
// the features' `time_in_spill_s` column (reco/spill_clock.h). The corrected counts are
// rounded to whole hits (the features hold integers): a rounding error of at most ½ hit per
// threshold, RMS 0.29, against shower fluctuations of tens of hits.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "calib/feature_table.h"
#include "fit/polynomial_fit.h"

namespace sdhcal::calib {

/// How a fitted curve corrects a count.
enum class TimeCorrectionForm {
  kDifference,  ///< N + f(0) − f(t): the collaboration's recipe
  kRatio,       ///< N · f(0) / f(t): a loss proportional to the count, as efficiency gives
};
/// "difference" or "ratio"; Parse throws std::invalid_argument naming --time_form.
std::string TimeCorrectionFormName(TimeCorrectionForm form);
TimeCorrectionForm ParseTimeCorrectionForm(const std::string& name);

struct TimeCorrectionConfig {
  TimeCorrectionForm form = TimeCorrectionForm::kDifference;  ///< --time_form
  int degree = 2;  ///< polynomial degree, 0 … 6 (--time_degree; 2 = the recipe's pol2)
  int bins = 50;   ///< profile bins over the fit range (--time_bins; the recipe's TProfile: 50)
  /// The fit range in time in spill, s (--time_fit_range=LO:HI): profile bins and fit cover
  /// [fit_min_s, fit_max_s]; fit_max_s = 0 takes the run's largest time in spill. Every
  /// event is corrected, inside the range or not.
  double fit_min_s = 0;
  double fit_max_s = 0;

  /// Throws std::invalid_argument naming the field and its flag: degree 0 … 6, bins 2 … 10^4,
  /// 0 <= fit_min_s, fit_max_s 0 or > fit_min_s, both <= 10^4 s.
  void Validate() const;
};

/// The fitted curves of one run.
struct RunTimeCurves {
  int64_t run = 0;
  double energy_gev = 0;
  std::string particle;
  int64_t events = 0;                  ///< rows of the run (all corrected)
  double fit_min_s = 0, fit_max_s = 0;  ///< the range actually fitted, s
  /// f_t for N1, N2, N3 (index t − 1): coefficients in hits per s^k.
  std::array<fit::PolynomialFit, 3> curves;
  /// The Nhit profile before and after the correction, over the fit range (for the figure and
  /// the closure: flat after within errors).
  std::vector<fit::ProfilePoint> nhit_before, nhit_after;
  /// Straight-line slopes of the Nhit profile, hits/s, with errors: before and after.
  double slope_before = 0, slope_before_error = 0, slope_after = 0, slope_after_error = 0;
  /// χ² and ndf of a constant through the corrected Nhit profile (flatness).
  double flat_chi2 = 0;
  int flat_ndf = 0;

  TimeCorrectionForm form = TimeCorrectionForm::kDifference;
  /// The corrected value of `count` hits of threshold t = 1 … 3 at `time_in_spill_s`
  /// (not rounded): count + f_t(0) − f_t(t), or count · f_t(0) / f_t(t) for the ratio form
  /// (count itself where f_t(t) <= 0).
  double Corrected(int threshold, double count, double time_in_spill_s) const;
};

struct TimeCorrection {
  TimeCorrectionConfig config;
  std::vector<RunTimeCurves> runs;  ///< in order of first appearance in the table
  std::vector<std::string> measured_on;  ///< the features files fitted

  /// The run's curves, or nullptr.
  const RunTimeCurves* Find(int64_t run, double energy_gev) const;
};

/// The index of `time_in_spill_s` in table.extra_columns; throws InputError naming the first
/// file when the table has none (features of inputs without event times).
size_t TimeInSpillColumn(const FeatureTable& table);

/// Fits every run of `table`. Throws std::invalid_argument for a bad config and InputError
/// for a table without the column or a run whose fit fails (fewer filled bins than degree + 1).
TimeCorrection FitTimeCorrection(const FeatureTable& table, const TimeCorrectionConfig& config);

/// Corrects n1, n2, n3 and nhit of every row in place (each N_t at least nht_t and 0, so that
/// N′_t stays a count). Throws InputError naming the run for a row whose run has no curves.
void ApplyTimeCorrection(const TimeCorrection& correction, FeatureTable& table);

/// The correction as JSON text (format "sdhcal-time-correction", version 1, provenance) and
/// the file written atomically.
std::string TimeCorrectionToJsonText(const TimeCorrection& correction);
void WriteTimeCorrectionJson(const std::string& path, const TimeCorrection& correction);
/// Reads what WriteTimeCorrectionJson wrote (curves and settings); InputError
/// "FILE: /pointer: reason" otherwise.
TimeCorrection ReadTimeCorrectionJson(const std::string& path);

}  // namespace sdhcal::calib
