// `sdhcal energy`'s run (app/steps.h): constants files applied to features files, each
// selected event's energy per model in a CSV and the counts in a JSON beside it. The events,
// the selection and the energies are those of `sdhcal report` (both call
// report::ApplyConstants, and both write energies.csv with io/energies_csv.h).
#include <glog/logging.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "analysis/apply_constants.h"
#include "app/inputs.h"
#include "app/steps.h"
#include "calib/constants.h"
#include "calib/feature_table.h"
#include "calib/selection.h"
#include "io/atomic_file.h"
#include "io/energies_csv.h"
#include "io/provenance_json.h"

namespace sdhcal::app {
namespace {

struct ConstantsFile {
  std::string path;
  calib::CalibrationConstants constants;
};

// The column of a model's energies, as in the report's energies.csv.
std::string ColumnName(calib::EnergyModel model) {
  return model == calib::EnergyModel::kStandard ? "e_std" : "e_" + calib::ModelName(model);
}

// The counts file beside the CSV: "x.csv" -> "x.counts.json". Not "x.json": constants files
// are JSON too, and a run named like its constants would lose them.
std::string CountsPath(const std::string& output) {
  const std::string stem = output.size() > 4 && output.ends_with(".csv")
                               ? output.substr(0, output.size() - 4)
                               : output;
  return stem + ".counts.json";
}

// Reads the files, ordered by model (so that with both the columns are e_std,e_ht whatever
// the order given), and refuses files that cannot be applied together.
std::vector<ConstantsFile> ReadConstantsFiles(const EnergyOptions& o) {
  std::vector<ConstantsFile> files;
  for (const std::string& path : o.constants) {
    files.push_back({path, calib::ReadConstantsJson(path)});
    if (!o.linearity_correction) files.back().constants.linearity = {};
  }
  std::stable_sort(files.begin(), files.end(), [](const auto& a, const auto& b) {
    return a.constants.model < b.constants.model;
  });
  const ConstantsFile& first = files.front();
  for (size_t k = 1; k < files.size(); ++k) {
    const ConstantsFile& f = files[k];
    if (f.constants.model == files[k - 1].constants.model) {
      throw std::invalid_argument("--constants: " + files[k - 1].path + " and " + f.path +
                                  " are both " + calib::ModelName(f.constants.model) +
                                  "-model files (give at most one per model)");
    }
    // The report refuses these too: the columns must describe the same events.
    if (calib::SelectionToJson(f.constants.selection, false) !=
        calib::SelectionToJson(first.constants.selection, false)) {
      throw std::invalid_argument("--constants: " + first.path + " and " + f.path +
                                  " record different event selections");
    }
    if (o.evaluate == report::EvaluationEvents::kComplement &&
        f.constants.train != first.constants.train) {
      throw std::invalid_argument("--constants: " + first.path + " was trained on " +
                                  calib::SplitName(first.constants.train) + " events and " +
                                  f.path + " on " + calib::SplitName(f.constants.train) +
                                  ": --evaluate=complement needs one training half");
    }
  }
  return files;
}

// An output must not replace an input (it would, atomically and silently).
void CheckNotAnInput(const std::string& output, const EnergyOptions& o) {
  namespace fs = std::filesystem;
  std::error_code out_error;
  const fs::path out = fs::weakly_canonical(output, out_error);
  if (out_error) return;  // not a path the inputs could be; opening it will say why
  for (const auto* list : {&o.constants, &o.features}) {
    for (const std::string& in : *list) {
      std::error_code in_error;
      if (fs::weakly_canonical(in, in_error) == out && !in_error) {
        throw std::invalid_argument("--output: " + output + " is also an input");
      }
    }
  }
}

nlohmann::ordered_json CountsJson(const EnergyOptions& o, const std::vector<ConstantsFile>& files,
                                  const calib::EventSelection& selection,
                                  const std::vector<std::string>& overridden,
                                  const report::AppliedEnergies& a) {
  nlohmann::ordered_json j;
  j["format"] = "sdhcal-energies";
  j["version"] = 1;
  j["energies_csv"] = o.output;
  j["features"] = o.features;
  j["constants"] = nlohmann::ordered_json::array();
  for (const ConstantsFile& f : files) {
    j["constants"].push_back({{"column", ColumnName(f.constants.model)},
                              {"file", f.path},
                              {"model", calib::ModelName(f.constants.model)},
                              {"train", calib::SplitName(f.constants.train)},
                              // 0 under --linearity_correction=false
                              {"linearity_degree_applied", f.constants.linearity.degree}});
  }
  j["evaluate"] = report::EvaluationEventsName(o.evaluate);
  j["evaluated_event_numbers"] = a.evaluated;
  j["selection"] = calib::SelectionToJson(selection, a.fiducial_applied);
  j["selection_flags_given"] = overridden;  // the rest is the constants' recorded selection
  j["events"] = {{"read", a.events_read},
                 {"failing_selection", a.events_failing_selection},
                 {"selected", a.events_selected},
                 {"training_half_skipped", a.events_outside_half},
                 {"evaluated", static_cast<int64_t>(a.rows.size())}};
  AddProvenanceJson(j);
  return j;
}

}  // namespace

void Energy(const EnergyOptions& o) {
  // A device or pipe (/dev/stdout) gets the CSV only: there is no folder for the counts.
  std::error_code ec;
  const bool counts_file = !std::filesystem::exists(o.output, ec) ||
                           std::filesystem::is_regular_file(o.output, ec);
  const std::string counts_path = CountsPath(o.output);
  CheckNotAnInput(o.output, o);
  if (counts_file) CheckNotAnInput(counts_path, o);
  const std::vector<ConstantsFile> files = ReadConstantsFiles(o);
  std::vector<std::string> overridden;
  const calib::EventSelection selection =
      o.selection ? o.selection(files.front().constants.selection, &overridden)
                  : files.front().constants.selection;
  const calib::FeatureTable table =
      ReadCorrectedFeatures("energy", o.features, o.time_correction);
  std::vector<const calib::CalibrationConstants*> constants;
  std::vector<std::string> columns;
  for (const ConstantsFile& f : files) {
    constants.push_back(&f.constants);
    columns.push_back(ColumnName(f.constants.model));
  }
  const report::AppliedEnergies a = report::ApplyConstants(table, constants, selection, o.evaluate);
  if (files.front().constants.fiducial_applied && !a.fiducial_applied) {
    LOG(WARNING) << "sdhcal energy: the constants were calibrated with the fiducial cut, but "
                 << "the features have no columns " << selection.centre_x_column << ","
                 << selection.centre_y_column << ": not applied (--select_fiducial=on "
                 << "requires it)";
  }
  // Both files are complete in their temporary names before either is renamed into place.
  EnergiesCsvWriter csv(o.output, columns);
  std::vector<double> e(constants.size());
  for (size_t i = 0; i < a.rows.size(); ++i) {
    for (size_t m = 0; m < e.size(); ++m) e[m] = a.energies[m][i];
    csv.Add(a.rows[i].run, a.rows[i].event, a.rows[i].energy_gev, e);
  }
  if (counts_file) {
    AtomicFile counts(counts_path);
    counts.Write(CountsJson(o, files, selection, overridden, a).dump(2) + "\n");
    csv.Commit();
    counts.Commit();
  } else {
    csv.Commit();
  }
  std::string half;
  if (a.evaluated != "all") {
    half = "; " + std::to_string(a.events_outside_half) + " selected in the training half skipped";
  }
  std::printf("energy: %lld events read, %lld failing the selection, %zu evaluated (%s event "
              "numbers%s) -> %s%s\n",
              static_cast<long long>(a.events_read),
              static_cast<long long>(a.events_failing_selection), a.rows.size(),
              a.evaluated.c_str(), half.c_str(), o.output.c_str(),
              counts_file ? (", " + counts_path).c_str() : "");
}

}  // namespace sdhcal::app
