// `sdhcal energy`: applies constants files (sdhcal calibrate) to features files, typically
// runs that were not in the calibration, and writes each selected event's energy per model.
// The events, the selection and the energies are those of `sdhcal report` (both call
// report::ApplyConstants, and both write energies.csv with io/energies_csv.h).
#include <gflags/gflags.h>

#include <stdexcept>
#include <string>

#include "analysis/apply_constants.h"
#include "tools/command.h"
#include "tools/common_flags.h"
#include "tools/selection_flags.h"

// Shared with `report` (defined in tools/report.cc): one flag, one meaning. `energy`'s
// default for --evaluate is "all" (Command::defaults below): its inputs are new runs.
DECLARE_string(evaluate);
DECLARE_bool(linearity_correction);

DEFINE_string(constants, "",
              "Constants JSON files (sdhcal calibrate), comma-separated, at most one per model: "
              "the standard-model file gives the column e_std, the ht-model file e_ht");

namespace sdhcal::tools {
namespace {

EnergyOptions EnergyOptionsFromFlags() {
  RequireFlag("constants", FLAGS_constants);
  RequireFlag("features", FLAGS_features);
  RequireFlag("output", FLAGS_output);
  EnergyOptions o;
  o.constants = FileList("constants", FLAGS_constants);
  o.features = FileList("features", FLAGS_features);
  o.time_correction = FLAGS_time_correction;
  if (o.constants.empty()) throw std::invalid_argument("--constants names no file");
  if (o.features.empty()) throw std::invalid_argument("--features names no file");
  o.output = FLAGS_output;
  o.evaluate = report::ParseEvaluationEvents(FLAGS_evaluate);
  o.linearity_correction = FLAGS_linearity_correction;
  o.selection = OverrideSelectionFromFlags;
  return o;
}

}  // namespace

SDHCAL_REGISTER_COMMAND(Command{
    .name = "energy",
    .summary = "apply constants files to features files: each selected event's energy (CSV)",
    .usage = "sdhcal energy --constants=C.json[,C2.json] --features=F[,F...] --output=E.csv\n"
             "         [--evaluate=all|complement] [--linearity_correction=false] "
             "[--select_*=... (replace the constants' recorded selection)]",
    .flags = Flags({{"time_correction", "constants", "features", "output", "evaluate", "linearity_correction"},
                    kSelectionFlags}),
    .defaults = {{"evaluate", "all"}},
    .recorded_when_given = {"time_correction"},
    .run = [] { Energy(EnergyOptionsFromFlags()); return 0; },
    .order = 62,
});

}  // namespace sdhcal::tools
