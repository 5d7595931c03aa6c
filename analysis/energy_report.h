// The energy report's computation (paper §3.2, SPEC §5): evaluates the standard and
// HT-weighted constants on the evaluation half (each event once, kept in the result), runs the
// two-step Gaussian per beam energy, compares the two methods and fits the resolution curves.
// report/energy_report.h writes it as tables, SVG figures and index.html.
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "analysis/apply_constants.h"
#include "analysis/systematics_config.h"
#include "calib/constants.h"
#include "calib/feature_table.h"
#include "calib/time_correction.h"
#include "fit/resolution_curve.h"
#include "fit/two_step_gaussian.h"

namespace sdhcal::report {

struct ReportConfig {
  fit::TwoStepConfig two_step;  ///< the paper's recipe (±1.5 σ) and the binning rule
  /// Bootstrap replicas for the errors of ΔE/E and ΔR/R. Both methods are evaluated on the
  /// same events, so their fluctuations are correlated; resampling events keeps that. The
  /// quoted error is half the 15.9–84.1 % quantile range of the replicas.
  int bootstrap = 200;
  uint64_t seed = 20120601;  ///< bootstrap seed (each energy derives its own stream)
  int threads = 1;           ///< energies are processed in parallel; output does not change
  /// Published points drawn on the resolution figure: (E_beam GeV, R/E), with their legend
  /// label. Default: none. A figure shows only what is measured or sourced, so set them only
  /// with a citable source.
  std::vector<std::pair<double, double>> reference_resolution;
  std::string reference_label;
  double evolution_nhit_max = 0;  ///< fig. 7 N range, hits; 0 = the largest N in the data
  bool per_energy_figures = true;  ///< ereco_<E>gev.svg per beam energy
  /// Which selected events are evaluated: the half not trained on (SPEC §5), or all of them
  /// (runs that were not in the training set, e.g. other beam energies; `--evaluate=all`).
  EvaluationEvents evaluate = EvaluationEvents::kComplement;
  SystematicsConfig systematics;  ///< variations of the recipe and of the selection
  /// The time-in-spill correction that the table's counts carry (calib/time_correction.h;
  /// fit_max_s the end of the range fitted, not 0), or none. Its variations are the
  /// systematic source "time_correction" (SystematicsConfig), each refitted on
  /// `time_uncorrected` (the rows as read, which must then be set) and applied to them.
  std::optional<calib::TimeCorrectionConfig> time_correction;
  const calib::FeatureTable* time_uncorrected = nullptr;

  /// Throws std::invalid_argument naming the field, its flag and the valid range:
  /// window_sigmas (--fit_window_sigmas) in (0, 10], first_fit_tail in [0, 0.25), bootstrap
  /// (--bootstrap) 0 … 100000, evolution_nhit_max >= 0, and the systematics' own ranges.
  void Validate() const;
};

/// The quantities of a point that the systematics follow, in this order (also the column
/// names of summary.csv and systematics.csv).
inline constexpr int kPointQuantities = 11;
inline constexpr std::array<const char*, kPointQuantities> kPointQuantityNames = {
    "e_std", "sigma_std", "rres_std", "linearity_std", "e_ht", "sigma_ht",
    "rres_ht", "linearity_ht", "delta_e", "delta_r", "delta_rres"};
using PointQuantityArray = std::array<double, kPointQuantities>;
/// Indices into a PointQuantityArray, in kPointQuantityNames order.
namespace quantity {
enum : int {
  kEStd, kSigmaStd, kRresStd, kLinearityStd, kEHt, kSigmaHt, kRresHt, kLinearityHt,
  kDeltaE, kDeltaR, kDeltaRres
};
}  // namespace quantity

/// One beam energy. "rres" is the relative resolution R/E_reco.
struct EnergyPoint {
  double energy_gev = 0;
  int64_t events = 0;
  fit::TwoStepResult standard, ht;
  double linearity_std = 0, linearity_std_err = 0;  ///< (E_reco − E_beam)/E_beam
  double linearity_ht = 0, linearity_ht_err = 0;
  double delta_e = 0, delta_e_err = 0;  ///< (E_HT − E_std)/E_std (paper fig. 8b)
  double delta_r = 0, delta_r_err = 0;  ///< (R_HT − R_std)/R_std, R = σ (paper fig. 9b)
  double delta_rres = 0, delta_rres_err = 0;  ///< the same for R/E
  int bootstrap_used = 0;  ///< replicas whose four fits all converged
  /// Systematic uncertainty of each quantity (kPointQuantityNames order): the quadratic sum
  /// over sources of each source's largest |shift|. NaN when not computed.
  PointQuantityArray syst;

  EnergyPoint() { syst.fill(std::numeric_limits<double>::quiet_NaN()); }
  /// The quantities and their statistical errors, in kPointQuantityNames order.
  PointQuantityArray Values() const;
  PointQuantityArray StatErrors() const;
  /// √(stat² + syst²) (stat alone when syst is NaN).
  PointQuantityArray TotalErrors() const;
};

/// One variation of the systematics at one energy (a row of systematics.csv).
struct VariationRow {
  std::string source, variation;
  double energy_gev = 0;
  int64_t events = 0;
  bool ok = false;  ///< both methods' recipes converged (otherwise not used)
  PointQuantityArray value{}, shift{};  ///< varied value and varied − nominal
};

/// Whether the HT-weighted resolution gain ΔR/R is significant with stat ⊕ syst errors.
struct HtGainSignificance {
  std::vector<double> energy_gev, delta_r, total_error, significance;  ///< per energy
  /// Weighted mean of ΔR/R over the energies (weights 1/total²), its error and mean/error.
  /// Treats energies as independent; the systematics are partly correlated between them.
  double mean = 0, mean_error = 0, mean_significance = 0;
  int energies_beyond_2sigma = 0;  ///< energies with |ΔR/R| > 2 total errors
};

/// One evaluated event: a selected event of the evaluation half with both energies.
struct EventEnergy {
  int64_t run = 0;
  uint64_t event = 0;
  double energy_gev = 0;  ///< beam energy, GeV
  double e_std = 0;       ///< standard estimate, GeV
  double e_ht = 0;        ///< HT-weighted estimate, GeV
};

struct EnergyReport {
  std::vector<EnergyPoint> points;  ///< ascending beam energy
  /// R/E = a/√E ⊕ b ⊕ c/E fitted with stat ⊕ syst errors (stat alone without systematics),
  /// and with the statistical errors alone.
  fit::ResolutionCurveFit curve_std, curve_ht, curve_std_stat, curve_ht_stat;
  std::vector<VariationRow> systematics;  ///< every variation at every energy
  std::vector<std::string> systematic_sources;  ///< in the order they were run
  HtGainSignificance ht_gain;
  int64_t events_read = 0, events_selected = 0, events_evaluated = 0;
  std::string evaluation_half;  ///< "odd", "even" or "all"
  bool fiducial_applied = false;
  /// Every evaluated event in input order (the events behind `points`, energies.csv).
  std::vector<EventEnergy> energies;
};

/// Fits both methods' samples at one beam energy with the two-step recipe (no bootstrap).
EnergyPoint FitEnergyPoint(double energy_gev, std::span<const double> e_std,
                           std::span<const double> e_ht, const fit::TwoStepConfig& two_step);

/// Computes the report. Throws std::invalid_argument if `standard` is not a standard-model
/// file, `ht` not an HT one, or their training halves or selections differ.
EnergyReport ComputeEnergyReport(const calib::FeatureTable& table,
                                 const calib::CalibrationConstants& standard,
                                 const calib::CalibrationConstants& ht,
                                 const ReportConfig& config = {});

}  // namespace sdhcal::report
