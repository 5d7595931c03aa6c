#include "analysis/apply_constants.h"

#include <stdexcept>

namespace sdhcal::report {

std::string EvaluationEventsName(EvaluationEvents e) {
  return e == EvaluationEvents::kAll ? "all" : "complement";
}

EvaluationEvents ParseEvaluationEvents(const std::string& name) {
  if (name == "complement") return EvaluationEvents::kComplement;
  if (name == "all") return EvaluationEvents::kAll;
  throw std::invalid_argument("--evaluate: '" + name +
                              "' is not one of complement (the half not trained on), all");
}

AppliedEnergies ApplyConstants(const calib::FeatureTable& table,
                               std::span<const calib::CalibrationConstants* const> constants,
                               const calib::EventSelection& selection, EvaluationEvents which) {
  if (constants.empty()) throw std::invalid_argument("no constants to apply");
  const calib::TrainingSplit train = constants[0]->train;
  for (const calib::CalibrationConstants* c : constants) {
    if (which == EvaluationEvents::kComplement && c->train != train) {
      throw std::invalid_argument("the constants files were trained on different halves (" +
                                  calib::SplitName(train) + " vs " +
                                  calib::SplitName(c->train) + ")");
    }
  }
  // Constants trained on every event leave no complement: evaluating "the half not trained
  // on" would silently evaluate the training events (issue 35). Refused; --evaluate=all
  // evaluates them knowingly.
  if (which == EvaluationEvents::kComplement && train == calib::TrainingSplit::kAll) {
    throw std::invalid_argument(
        "--evaluate=complement: the constants were trained on all events (--train=all), so "
        "no event is outside the training set; give --evaluate=all to evaluate the training "
        "events, or constants trained on the even or odd events");
  }
  // The evaluated event numbers: the complement of the training half, or all of them.
  const calib::TrainingSplit evaluated =
      which == EvaluationEvents::kAll || train == calib::TrainingSplit::kAll
          ? calib::TrainingSplit::kAll
          : (train == calib::TrainingSplit::kEven ? calib::TrainingSplit::kOdd
                                                  : calib::TrainingSplit::kEven);
  AppliedEnergies out;
  out.evaluated = calib::SplitName(evaluated);
  out.energies.resize(constants.size());
  const calib::SelectionFilter filter(selection, table.extra_columns);
  out.fiducial_applied = filter.fiducial_applied();
  out.events_read = static_cast<int64_t>(table.rows.size());
  for (const auto& f : table.rows) {
    if (!filter.Pass(f)) {
      ++out.events_failing_selection;
      continue;
    }
    ++out.events_selected;
    if (evaluated != calib::TrainingSplit::kAll && !calib::InTraining(evaluated, f.event)) {
      ++out.events_outside_half;
      continue;
    }
    out.rows.push_back({f.run, f.event, f.energy_gev});
    for (size_t m = 0; m < constants.size(); ++m) out.energies[m].push_back(constants[m]->Evaluate(f));
  }
  return out;
}

EnergySamples GroupByBeamEnergy(const AppliedEnergies& applied) {
  EnergySamples samples;
  for (size_t i = 0; i < applied.rows.size(); ++i) {
    auto& s = samples[applied.rows[i].energy_gev];
    s.resize(applied.energies.size());
    for (size_t m = 0; m < applied.energies.size(); ++m) s[m].push_back(applied.energies[m][i]);
  }
  return samples;
}

}  // namespace sdhcal::report
