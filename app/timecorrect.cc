// `sdhcal timecorrect`'s run (app/steps.h): the time-in-spill curves of every run fitted,
// written as JSON (and their figure as SVG), and a line per run on stdout.
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "app/steps.h"
#include "calib/feature_table.h"
#include "calib/time_correction.h"
#include "report/figure_file.h"
#include "report/time_correction_figure.h"

namespace sdhcal::app {
namespace {

// What the figure was measured on: the simulation when the rows say so, else the files.
std::string MeasuredOn(const calib::FeatureTable& table, const calib::TimeCorrection& tc,
                       const std::string& label) {
  if (!label.empty()) return label;
  std::string files;
  for (const std::string& f : table.files) {
    files += (files.empty() ? "" : ", ") + std::filesystem::path(f).filename().string();
  }
  return files + " (" + std::to_string(tc.runs.size()) + (tc.runs.size() == 1 ? " run)" : " runs)");
}

}  // namespace

void Timecorrect(const TimecorrectOptions& o) {
  o.config.Validate();
  if (o.output.empty()) throw std::invalid_argument("--output (the curves JSON) is required");
  if (!o.figure.empty() && o.figure == o.output) {
    throw std::invalid_argument("--figure and --output are the same file");
  }
  const calib::FeatureTable table = calib::ReadFeatureTable(o.features);
  const calib::TimeCorrection tc = calib::FitTimeCorrection(table, o.config);
  calib::WriteTimeCorrectionJson(o.output, tc);
  if (!o.figure.empty()) {
    report::SaveFigure(report::TimeCorrectionFigure(tc, MeasuredOn(table, tc, o.label)), o.figure);
  }
  std::printf("%-8s %-9s %7s %-12s %-24s %-24s %s\n", "run", "E [GeV]", "events", "range [s]",
              "Nhit slope before [1/s]", "Nhit slope after [1/s]", "flat chi2/ndf");
  for (const calib::RunTimeCurves& r : tc.runs) {
    char range[32], before[40], after[40];
    std::snprintf(range, sizeof range, "%.2f-%.2f", r.fit_min_s, r.fit_max_s);
    std::snprintf(before, sizeof before, "%.2f ± %.2f", r.slope_before, r.slope_before_error);
    std::snprintf(after, sizeof after, "%.2f ± %.2f", r.slope_after, r.slope_after_error);
    std::printf("%-8lld %-9g %7lld %-12s %-24s %-24s %.1f/%d\n", static_cast<long long>(r.run),
                r.energy_gev, static_cast<long long>(r.events), range, before, after, r.flat_chi2,
                r.flat_ndf);
  }
  std::printf("timecorrect: pol%d curves of %zu runs -> %s%s\n", o.config.degree, tc.runs.size(),
              o.output.c_str(), o.figure.empty() ? "" : (", " + o.figure).c_str());
}

}  // namespace sdhcal::app
