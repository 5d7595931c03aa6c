// `sdhcal calibrate`: fits the standard or HT-weighted energy model to features files with
// Ceres and writes the constants JSON (SPEC §5, §7).
#include <gflags/gflags.h>
#include <glog/logging.h>

#include <cstdio>
#include <stdexcept>

#include "calib/calibrator.h"
#include "calib/constants.h"
#include "calib/feature_table.h"
#include "core/event.h"
#include "tools/command.h"
#include "tools/common_flags.h"
#include "tools/selection_flags.h"
#include "app/steps.h"

namespace {
const sdhcal::calib::CalibConfig kCalib;  // the defaults of every flag below
const std::string kMethod = sdhcal::calib::ModelName(kCalib.model);
const std::string kTrain = sdhcal::calib::SplitName(kCalib.train);
const std::string kLoss = sdhcal::calib::LossName(kCalib.loss);
}  // namespace

DEFINE_string(method, kMethod.c_str(),
              "Energy model: standard (9 parameters) or ht (10 parameters)");
DEFINE_string(train, kTrain.c_str(), "Training half by event number: even, odd or all (SPEC §5)");
DEFINE_string(loss, kLoss.c_str(), "Robust loss per event: none, huber or cauchy");
DEFINE_double(loss_scale, kCalib.loss_scale,
              "Residual (E_beam-E)/sqrt(E_beam) in sqrt(GeV) where huber/cauchy start to "
              "down-weight");
DEFINE_string(start, "",
              "Starting values: 'name=value,...' (others 0), or a constants JSON of the same "
              "model; default alpha0=beta0=gamma0(=c)=sum(E)/sum(N)");
DEFINE_double(n_scale, kCalib.n_scale,
              "Scale of N in the quadratics, x = N * n_scale (SPEC §5: 1/1000)");
DEFINE_int32(chunk_events, kCalib.chunk_events, "Events per Ceres residual block");
DEFINE_int32(linearity_degree, kCalib.linearity_degree,
             "Degree of the linearity correction fitted to the training peaks after the model "
             "(docs/CALIBRATION.md); 0 = none, the paper's calibration as it stands");
DEFINE_string(objective, sdhcal::calib::ObjectiveName(kCalib.objective).c_str(),
              "What the fit makes right: regression (least chi2 per event) or inverse_response "
              "(each training energy's two-step peak on E_beam; docs/CALIBRATION.md)");
DEFINE_bool(full_report, false, "Print Ceres' FullReport instead of the BriefReport");

namespace sdhcal::tools {
namespace {

std::vector<double> StartValues(calib::EnergyModel model) {
  if (FLAGS_start.empty()) return {};
  if (FLAGS_start.find('=') == std::string::npos) {
    const calib::CalibrationConstants c = calib::ReadConstantsJson(FLAGS_start);
    if (c.model != model) {
      throw std::invalid_argument("--start file " + FLAGS_start + " is for the " +
                                  calib::ModelName(c.model) + " model");
    }
    return c.values;
  }
  const auto names = calib::ParameterNames(model);
  std::vector<double> values(names.size(), 0.0);
  for (const std::string& item : SplitList(FLAGS_start)) {
    const auto eq = item.find('=');
    if (eq == std::string::npos) throw std::invalid_argument("--start: '" + item + "' is not name=value");
    const std::string name = item.substr(0, eq);
    size_t k = 0;
    while (k < names.size() && names[k] != name) ++k;
    if (k == names.size()) {
      throw std::invalid_argument("--start: no parameter '" + name + "' in the " +
                                  calib::ModelName(model) + " model");
    }
    values[k] = ParseNumber(item.substr(eq + 1), "--start " + name);
  }
  return values;
}

CalibrateOptions CalibrateOptionsFromFlags() {
  RequireFlag("features", FLAGS_features);
  RequireFlag("output", FLAGS_output);
  CalibrateOptions o;
  o.features = FileList("features", FLAGS_features);
  o.time_correction = FLAGS_time_correction;
  o.output = FLAGS_output;
  calib::CalibConfig& config = o.config;
  config.model = calib::ParseModelName(FLAGS_method);
  config.train = calib::ParseSplit(FLAGS_train);
  config.loss = calib::ParseLoss(FLAGS_loss);
  config.loss_scale = FLAGS_loss_scale;
  config.n_scale = FLAGS_n_scale;
  config.chunk_events = FLAGS_chunk_events;
  config.selection = SelectionFromFlags();
  config.linearity_degree = FLAGS_linearity_degree;
  config.objective = calib::ParseObjective(FLAGS_objective);
  config.start = StartValues(config.model);
  o.full_report = FLAGS_full_report;
  return o;
}

}  // namespace

SDHCAL_REGISTER_COMMAND(Command{
    .name = "calibrate",
    .summary = "fit the standard or HT-weighted energy model (Ceres) to features files",
    .usage = "sdhcal calibrate --features=F[,F...] --method=standard|ht --output=CONSTANTS.json\n"
             "         [--train=even|odd|all] [--loss=none|huber|cauchy] [--start=...] "
             "[--linearity_degree=N] [--select_*=...]",
    .flags = Flags({{"time_correction", "features", "output", "method", "train", "loss", "loss_scale", "start",
                     "n_scale", "chunk_events", "linearity_degree", "objective", "full_report"},
                    kSelectionFlags}),
    .recorded_when_given = {"time_correction"},
    .run = [] { Calibrate(CalibrateOptionsFromFlags()); return 0; },
    .order = 50,
});

}  // namespace sdhcal::tools
