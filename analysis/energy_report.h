// The energy report's computation (paper §3.2, SPEC §5): evaluates the standard and
// HT-weighted constants on the evaluation half (each event once, kept in the result), runs the
// two-step Gaussian per beam energy, compares the two methods and fits the resolution curves.
// report/energy_report.h writes it as tables, SVG figures and index.html.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "analysis/apply_constants.h"
#include "calib/constants.h"
#include "calib/feature_table.h"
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
};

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
  fit::ResolutionCurveFit curve_std, curve_ht;  ///< R/E = a/√E ⊕ b ⊕ c/E
  int64_t events_read = 0, events_selected = 0, events_evaluated = 0;
  std::string evaluation_half;  ///< "odd", "even" or "all"
  bool fiducial_applied = false;
  /// Every evaluated event in input order (the events behind `points`, energies.csv).
  std::vector<EventEnergy> energies;
};

/// Computes the report. Throws std::invalid_argument if `standard` is not a standard-model
/// file, `ht` not an HT one, or their training halves or selections differ.
EnergyReport ComputeEnergyReport(const calib::FeatureTable& table,
                                 const calib::CalibrationConstants& standard,
                                 const calib::CalibrationConstants& ht,
                                 const ReportConfig& config = {});

}  // namespace sdhcal::report
