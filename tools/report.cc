// `sdhcal report`: evaluates standard and HT-weighted constants on the evaluation half of
// features files and writes the linearity/resolution report (SPEC §5).
#include <gflags/gflags.h>

#include <cstdio>
#include <stdexcept>

#include "calib/constants.h"
#include "calib/feature_table.h"
#include "report/energy_report.h"
#include "tools/command.h"
#include "tools/common_flags.h"
#include "app/progress.h"
#include "tools/selection_flags.h"
#include "app/steps.h"

DEFINE_string(standard, "", "Constants JSON of the standard model (sdhcal calibrate --method=standard)");
DEFINE_string(ht, "", "Constants JSON of the HT-weighted model (sdhcal calibrate --method=ht)");
namespace {
const sdhcal::report::ReportConfig kReport;  // the defaults of the flags below
}  // namespace

DEFINE_int32(bootstrap, kReport.bootstrap,
             "Bootstrap replicas for the errors of dE/E and dR/R (0 = none)");
DEFINE_uint64(bootstrap_seed, kReport.seed, "Seed of the bootstrap resampling");
DEFINE_double(fit_window_sigmas, kReport.two_step.window_sigmas,
              "Half-window of the second Gaussian fit in first-fit sigmas (paper §3.2)");

DEFINE_string(evaluate, sdhcal::report::EvaluationEventsName(kReport.evaluate).c_str(),
              "Events evaluated: complement (the half the constants were not trained on) or all "
              "(runs outside the training set, e.g. other beam energies)");

DEFINE_bool(systematics, kReport.systematics.enabled,
            "Re-run the recipe under the documented variations (binning, fit window, first-fit "
            "range, selection cuts) and quote stat (+) syst (docs/CALIBRATION.md)");

DEFINE_bool(linearity_correction, sdhcal::app::ReportOptions{}.linearity_correction,
            "Apply the linearity correction the constants carry (calibrate --linearity_degree); "
            "false reports the models as they stand");

namespace sdhcal::tools {
namespace {

ReportOptions ReportOptionsFromFlags() {
  RequireFlag("features", FLAGS_features);
  RequireFlag("standard", FLAGS_standard);
  RequireFlag("ht", FLAGS_ht);
  RequireFlag("output_dir", FLAGS_output_dir);
  ReportOptions o;
  o.features = FileList("features", FLAGS_features);
  o.time_correction = FLAGS_time_correction;
  o.standard = FLAGS_standard;
  o.ht = FLAGS_ht;
  o.output_dir = FLAGS_output_dir;
  o.linearity_correction = FLAGS_linearity_correction;
  o.config.bootstrap = FLAGS_bootstrap;
  o.config.seed = FLAGS_bootstrap_seed;
  o.config.threads = FLAGS_threads;
  o.config.two_step.window_sigmas = FLAGS_fit_window_sigmas;
  o.config.evaluate = report::ParseEvaluationEvents(FLAGS_evaluate);
  o.config.systematics.enabled = FLAGS_systematics;
  return o;
}

}  // namespace

SDHCAL_REGISTER_COMMAND(Command{
    .name = "report",
    .summary = "linearity and resolution of the standard and HT-weighted energies (HTML, SVG, CSV)",
    .usage = "sdhcal report --features=F[,F...] --standard=C.json --ht=C.json --output_dir=DIR",
    .flags = Flags({{"time_correction", "features", "standard", "ht", "output_dir", "bootstrap", "bootstrap_seed",
                     "fit_window_sigmas", "evaluate", "systematics", "linearity_correction",
                     "threads"},
                    kProgressFlags}),
    .recorded_when_given = {"time_correction"},
    .run =
        [] {
          const ProgressOptions progress = ProgressOptionsFromFlags();
          Report(ReportOptionsFromFlags(), progress);
          return 0;
        },
    .order = 60,
});

}  // namespace sdhcal::tools
