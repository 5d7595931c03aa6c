// `sdhcal report`'s run (app/steps.h): the constants applied to the evaluation half, the
// report computed, written and summarised.
#include <algorithm>
#include <cstdio>

#include "app/inputs.h"
#include "app/progress.h"
#include "app/steps.h"
#include "calib/constants.h"
#include "calib/feature_table.h"
#include "report/energy_report.h"

namespace sdhcal::app {

report::EnergyReport Report(const ReportOptions& o, const ProgressOptions& progress_options) {
  o.config.Validate();  // before reading anything
  calib::CalibrationConstants standard = calib::ReadConstantsJson(o.standard);
  calib::CalibrationConstants ht = calib::ReadConstantsJson(o.ht);
  if (!o.linearity_correction) standard.linearity = ht.linearity = {};
  // In steps (the features read, the fits and their bootstrap, the files written): the
  // loops are inside the report library, which does not report on them.
  Progress progress("sdhcal report", 3, progress_options, "steps");
  calib::FeatureTable table = calib::ReadFeatureTable(o.features);
  calib::FeatureTable uncorrected;  // the rows as read, for the systematics' refits
  report::ReportConfig config = o.config;
  if (!o.time_correction.empty()) {
    uncorrected = table;
    const calib::TimeCorrection correction = calib::ReadTimeCorrectionJson(o.time_correction);
    calib::ApplyTimeCorrection(correction, table);
    calib::TimeCorrectionConfig nominal = correction.config;
    if (nominal.fit_max_s == 0) {  // each run's own range: vary around the longest
      for (const calib::RunTimeCurves& r : correction.runs) {
        nominal.fit_max_s = std::max(nominal.fit_max_s, r.fit_max_s);
      }
    }
    config.time_correction = nominal;
    config.time_uncorrected = &uncorrected;
  }
  progress.Update(1);
  WarnAboutRowsWithoutBeamEnergy("report", table, standard.selection);
  report::EnergyReport r = report::ComputeEnergyReport(table, standard, ht, config);
  progress.Update(2);
  report::WriteReportFiles(r, table, standard, ht, config, o.output_dir);
  progress.Update(3);
  progress.Finish();
  std::printf("%s", report::FormatSummaryTable(r).c_str());
  std::printf("report: %s/index.html (%lld events evaluated, %s event numbers)\n",
              o.output_dir.c_str(), static_cast<long long>(r.events_evaluated),
              r.evaluation_half.c_str());
  return r;
}

}  // namespace sdhcal::app
