// The e/π ROC of `sdhcal separation` (issue 32, part 3): a scan of hadron-tagging
// selections — "≥ k HT tracks", a longitudinal or a density variable alone, and their OR —
// each measured as (e− rejection, π− efficiency) per beam energy with Wilson intervals, and
// the best selection at given e− rejections (the paper §3.3: 99 % at 10 GeV, 97 % at 50 GeV).
// The best selection may be chosen on one sample (a tuning seed) and measured on another, so
// that the reported efficiency is not biased upwards by the choice.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "analysis/compare_stats.h"
#include "analysis/separation.h"
#include "core/features.h"

namespace sdhcal::report {

/// Why these variables: an electron shower of 10–50 GeV starts in the first 1–2 layers (a
/// radiation length is ~1.1 layers) and is dense (many threshold-3 pads), a pion starts
/// after an exponential depth of interaction lengths (one λ_I ≈ 6 layers) and is sparser.
enum class RocVariable {
  kShowerStart,         ///< shower_start (0-based layer; -1 "none" counts as 48): tag if ≥ cut
  kThreshold3Fraction,  ///< n3 / nhit (0 for an empty event): tag if ≤ cut
};

/// The variable's name in the CSV/JSON ("shower_start", "n3_fraction").
std::string RocVariableName(RocVariable v);
/// The variable's value for one event.
double RocVariableValue(RocVariable v, const EventFeatures& f);

/// One condition of a selection: RocVariableValue ≥ cut (shower start) or ≤ cut (n3 fraction).
struct RocCondition {
  RocVariable variable = RocVariable::kShowerStart;
  double cut = 0;
  bool Passes(const EventFeatures& f) const;
};

/// An event is tagged hadronic if it has ≥ min_tracks HT tracks (when min_tracks ≥ 1) OR
/// passes any of the conditions. min_tracks = 0 and no condition tags nothing.
struct RocSelection {
  std::string family;  ///< "tracks", "shower_start", "tracks|shower_start", ...
  int min_tracks = 0;  ///< 0: the track count is not used
  std::vector<RocCondition> conditions;
  bool Tags(const EventFeatures& f) const;
  /// "ntracks>=1 | shower_start>=3 | n3_fraction<=0.0325".
  std::string Describe() const;
};

struct RocPoint {
  RocSelection selection;
  Fraction electron_rejection;  ///< e− events not tagged (Wilson 68 % interval)
  Fraction hadron_efficiency;   ///< π− events tagged
};

struct RocConfig {
  int max_tracks = 3;  ///< k = 1 … max_tracks in the track families (≥ 1)
  /// Cut values scanned for n3_fraction: this many quantiles of the pooled e− and π− sample at
  /// each energy (2 … 1000). shower_start scans every layer 1 … 48.
  int fraction_cuts = 60;
  /// e− rejections at which the best selection is reported (each in (0, 1)).
  std::vector<double> rejection_targets = {0.99, 0.97};
  /// What the events are, for the figures ("the fast simulation, seed 2027"); "" names none.
  std::string sample_label;
  /// Throws std::invalid_argument naming the field and its valid range.
  void Validate() const;
};

/// The scan at one beam energy with both species.
struct RocEnergy {
  double energy_gev = 0;
  int64_t electrons = 0, hadrons = 0;
  std::vector<RocPoint> points;  ///< every scanned selection, in scan order
};

/// The best selection at one energy and e− rejection target.
struct RocBest {
  double energy_gev = 0;
  double rejection_target = 0;
  bool found = false;  ///< false: no scanned selection reaches the target
  RocPoint chosen;     ///< the selection and its figures on the sample it was chosen on
  RocPoint measured;   ///< the same selection on the measured sample (= chosen if no tuning)
};

struct RocResult {
  bool independent_tuning = false;  ///< chosen on a separate sample
  std::vector<RocEnergy> energies;  ///< the measured sample's scan, energies ascending
  std::vector<RocBest> best;        ///< per energy (ascending), per target (config order)
};

/// The selections scanned at one energy, from its pooled events (for the quantile cuts): the
/// families tracks (k = 1 … max_tracks), shower_start, n3_fraction, tracks|shower_start,
/// tracks|n3_fraction (k = 1 … max_tracks each) and tracks|shower_start|n3_fraction (k = 1).
std::vector<RocSelection> RocSelections(const std::vector<const EventFeatures*>& pooled,
                                        const RocConfig& config);

/// The selection on one e− and one π− sample.
RocPoint EvaluateRocSelection(const RocSelection& selection,
                              const std::vector<const EventFeatures*>& electrons,
                              const std::vector<const EventFeatures*>& hadrons);

/// The point with the highest π− efficiency among those with e− rejection ≥ target; ties go
/// to the higher rejection, then to fewer conditions, then to the earlier point. nullptr if
/// none reaches the target.
const RocPoint* BestRocPoint(const std::vector<RocPoint>& points, double rejection_target);

/// The scan of `measured` per energy and the best selections, chosen on `tuning` when it is not
/// empty (at the energies both samples have), else on `measured`. Particles are those of
/// `separation` (electron, hadron). Throws std::invalid_argument on a bad config.
RocResult ComputeRoc(const std::vector<EventFeatures>& measured,
                     const std::vector<EventFeatures>& tuning,
                     const SeparationConfig& separation, const RocConfig& config);

}  // namespace sdhcal::report
