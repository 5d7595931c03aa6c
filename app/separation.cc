// `sdhcal separation`'s run (app/steps.h).
#include <glog/logging.h>

#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/steps.h"
#include "calib/feature_table.h"
#include "io/input_error.h"
#include "report/separation_report.h"
#include "report/separation_roc_report.h"

namespace sdhcal::app {

namespace {

// The features of `files`, each row checked with the file and row it came from.
calib::FeatureTable ReadSeparationFeatures(const std::vector<std::string>& files) {
  calib::FeatureTable table = calib::ReadFeatureTable(files);
  size_t row = 0;
  for (size_t f = 0; f < table.files.size(); ++f) {
    for (size_t n = 1; n <= table.file_rows[f]; ++n, ++row) {
      const std::string problem = report::SeparationRowProblem(table.rows[row]);
      if (!problem.empty()) {
        throw InputError(table.files[f] + ": data row " + std::to_string(n) + ": " + problem);
      }
    }
  }
  return table;
}

}  // namespace

void Separation(const SeparationOptions& o) {
  if (o.config.min_tracks < 1) throw std::invalid_argument("--min_tracks must be >= 1");
  if (o.features.empty()) throw std::invalid_argument("--features lists no file");
  o.roc.Validate();
  const calib::FeatureTable table = ReadSeparationFeatures(o.features);
  const calib::FeatureTable tuning = o.roc_tuning_features.empty()
                                         ? calib::FeatureTable{}
                                         : ReadSeparationFeatures(o.roc_tuning_features);
  const std::vector<EventFeatures>& features = table.rows;
  // The ROC first: a bad ROC setting leaves no partial report behind.
  const report::RocResult roc = report::ComputeRoc(features, tuning.rows, o.config, o.roc);
  const report::SeparationResult r =
      report::WriteSeparationReport(features, o.config, o.output_dir);
  report::WriteRocReport(roc, o.config, o.roc, o.output_dir);
  if (r.points.empty()) {
    LOG(WARNING) << "sdhcal separation: warning: no beam energy has both " << o.config.electron
                 << " and " << o.config.hadron << " events";
  }
  std::printf("sdhcal separation: %zu events, selection >= %d HT track(s)\n%s"
              "report: %s/index.html\n",
              features.size(), r.min_tracks, report::FormatSeparationTable(r, o.config).c_str(),
              o.output_dir.c_str());
  std::printf("%s", report::FormatRocBest(roc).c_str());
}

}  // namespace sdhcal::app
