// Applies calibration constants to feature rows: the event selection, the choice of events
// (the complement of the training half, or all), and one energy per constants file per event.
// Shared by the energy report and `sdhcal energy`, so both give the same numbers.
#pragma once

#include <cstdint>
#include <map>
#include <span>
#include <string>
#include <vector>

#include "calib/constants.h"
#include "calib/feature_table.h"
#include "calib/selection.h"

namespace sdhcal::report {

/// Which selected events get energies.
enum class EvaluationEvents {
  kComplement,  ///< the complement of the constants' training half (refused for --train=all)
  kAll,         ///< every selected event (runs that were not in the training set)
};
std::string EvaluationEventsName(EvaluationEvents e);
/// Parses "complement" / "all"; throws std::invalid_argument naming --evaluate otherwise.
EvaluationEvents ParseEvaluationEvents(const std::string& name);

struct AppliedEnergies {
  struct Row {
    int64_t run = 0;
    uint64_t event = 0;
    double energy_gev = 0;  ///< beam energy, GeV
  };
  std::vector<Row> rows;  ///< the evaluated events, in input order
  /// energies[m][i]: GeV, constants file m applied to rows[i] (linearity correction included).
  std::vector<std::vector<double>> energies;
  int64_t events_read = 0;
  int64_t events_failing_selection = 0;
  int64_t events_selected = 0;
  int64_t events_outside_half = 0;  ///< selected but in the training half (kComplement only)
  bool fiducial_applied = false;
  std::string evaluated;  ///< "odd", "even" or "all": the event numbers that were evaluated
};

/// Applies every constants file in `constants` (at least one; their training halves must
/// agree for kComplement) to the rows of `table` that pass `selection`. Throws
/// std::invalid_argument on disagreeing halves.
AppliedEnergies ApplyConstants(const calib::FeatureTable& table,
                               std::span<const calib::CalibrationConstants* const> constants,
                               const calib::EventSelection& selection,
                               EvaluationEvents which = EvaluationEvents::kComplement);

/// The evaluated energies grouped by beam energy: samples[E][m] lists constants file m's
/// energies of the events at beam energy E (GeV), in input order.
using EnergySamples = std::map<double, std::vector<std::vector<double>>>;
EnergySamples GroupByBeamEnergy(const AppliedEnergies& applied);

}  // namespace sdhcal::report
