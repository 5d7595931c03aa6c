// `sdhcal compare`'s run (app/steps.h).
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/steps.h"
#include "report/compare_report.h"

namespace sdhcal::app {

void Compare(const CompareOptions& o) {
  const std::vector<report::CompareInput> inputs = report::ParseCompareInputs(o.samples);
  const report::CompareResult r = report::ReadCompareSamples(inputs, o.config);
  if (r.energies.empty()) {
    throw std::invalid_argument("compare: no events in the samples" +
                                (o.config.particle.empty()
                                     ? std::string()
                                     : " with particle '" + o.config.particle + "'"));
  }
  report::WriteCompareReport(r, o.output_dir);
  std::printf("sdhcal compare: %zu samples, %zu beam energies (reference: %s)\n%s"
              "report: %s/index.html\n",
              r.labels.size(), r.energies.size(), r.labels[0].c_str(),
              report::FormatCompareTable(r).c_str(), o.output_dir.c_str());
}

}  // namespace sdhcal::app
