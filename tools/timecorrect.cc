// `sdhcal timecorrect`: fits the beam-intensity (time-in-spill) curves of N1, N2 and N3 per
// run of features files (calib/time_correction.h) and writes them as JSON, with an SVG figure;
// calibrate, energy and report apply them with --time_correction.
#include <gflags/gflags.h>

#include <string>

#include "app/steps.h"
#include "calib/time_correction.h"
#include "tools/command.h"
#include "tools/common_flags.h"

namespace {
const sdhcal::calib::TimeCorrectionConfig kTime;  // the defaults of every flag below
const std::string kTimeForm = sdhcal::calib::TimeCorrectionFormName(kTime.form);
}  // namespace

DEFINE_string(time_form, kTimeForm.c_str(),
              "How a curve corrects a count: difference, N + f(0) - f(t) (the collaboration's "
              "recipe), or ratio, N * f(0) / f(t) (keeps each event's spread)");
DEFINE_int32(time_degree, kTime.degree,
             "Degree of the polynomial fitted to N1, N2, N3 against the time in spill (0 ... 6; "
             "2 = the collaboration's pol2, 1 = the older code's slope)");
DEFINE_int32(time_bins, kTime.bins, "Profile bins over the fit range (2 ... 10000)");
DEFINE_string(time_fit_range, "0:0",
              "Fit range in time in spill LO:HI, s; HI = 0 takes each run's last event");
DEFINE_string(figure, "", "SVG of the Nhit profiles before and after the correction");
DEFINE_string(label, "",
              "What the figure was measured on, e.g. \"the fast simulation\" (default: the "
              "features files' names)");

namespace sdhcal::tools {
namespace {

TimecorrectOptions TimecorrectOptionsFromFlags() {
  RequireFlag("features", FLAGS_features);
  RequireFlag("output", FLAGS_output);
  TimecorrectOptions o;
  o.features = FileList("features", FLAGS_features);
  o.output = FLAGS_output;
  o.figure = FLAGS_figure;
  o.label = FLAGS_label;
  o.config.form = calib::ParseTimeCorrectionForm(FLAGS_time_form);
  o.config.degree = FLAGS_time_degree;
  o.config.bins = FLAGS_time_bins;
  const std::string& range = FLAGS_time_fit_range;
  const size_t colon = range.find(':');
  if (colon == std::string::npos) {
    throw std::invalid_argument("--time_fit_range must be LO:HI in s, got '" + range + "'");
  }
  o.config.fit_min_s = ParseNumber(range.substr(0, colon), "--time_fit_range LO");
  o.config.fit_max_s = ParseNumber(range.substr(colon + 1), "--time_fit_range HI");
  return o;
}

}  // namespace

SDHCAL_REGISTER_COMMAND(Command{
    .name = "timecorrect",
    .summary = "fit the time-in-spill (beam intensity) curves of N1, N2, N3 per run",
    .usage = "sdhcal timecorrect --features=F[,F...] --output=CURVES.json [--figure=CURVES.svg]\n"
             "         [--time_form=difference|ratio] [--time_degree=2] [--time_bins=50]\n"
             "         [--time_fit_range=LO:HI] [--label=TEXT]",
    .flags = {"features", "output", "figure", "label", "time_form", "time_degree", "time_bins",
              "time_fit_range"},
    .run = [] { Timecorrect(TimecorrectOptionsFromFlags()); return 0; },
    .order = 48,
});

}  // namespace sdhcal::tools
