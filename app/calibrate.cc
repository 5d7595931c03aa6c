// `sdhcal calibrate`'s run (app/steps.h): the fit, the constants file and the printed summary.
#include <glog/logging.h>

#include <cstdio>

#include "app/inputs.h"
#include "app/steps.h"
#include "calib/calibrator.h"
#include "calib/constants.h"
#include "calib/feature_table.h"

namespace sdhcal::app {
namespace {

void PrintConstants(const calib::CalibrationConstants& c) {
  std::printf("model %s: %lld events read, %lld selected, %lld in the %s training half; "
              "chi2/ndf = %.5g/%lld = %.4g\n",
              calib::ModelName(c.model).c_str(), static_cast<long long>(c.events_read),
              static_cast<long long>(c.events_selected),
              static_cast<long long>(c.events_training), calib::SplitName(c.train).c_str(),
              c.chi2, static_cast<long long>(c.ndf), c.ndf > 0 ? c.chi2 / c.ndf : 0.0);
  for (size_t k = 0; k < c.names.size(); ++k) {
    std::printf("  %-7s = %12.6g +- %.3g GeV/hit\n", c.names[k].c_str(), c.values[k],
                c.errors[k]);
  }
  if (c.linearity.enabled()) {
    std::printf("linearity correction of degree %d fitted to %zu training peaks:", c.linearity.degree,
                c.linearity.points.size());
    for (const calib::LinearityPoint& p : c.linearity.points) {
      std::printf(" %g:%+.2f%%", p.energy_gev, 100 * (p.peak_gev / p.energy_gev - 1));
    }
    std::printf(" before correction\n");
  }
}

}  // namespace

void Calibrate(const CalibrateOptions& options) {
  options.config.Validate();
  const calib::FeatureTable table =
      ReadCorrectedFeatures("calibrate", options.features, options.time_correction);
  WarnAboutRowsWithoutBeamEnergy("calibrate", table, options.config.selection);
  const calib::CalibrationResult result = calib::Calibrate(table, options.config);
  calib::WriteConstantsJson(options.output, result.constants);
  std::printf("%s\n", options.full_report ? result.full_report.c_str()
                                          : result.brief_report.c_str());
  PrintConstants(result.constants);
  // One beam energy fixes only one point of the response: the N dependence of the weights is
  // then an extrapolation. Allowed (a cross-check run), but said.
  const size_t energies = result.constants.energies_gev.size();
  if (energies == 1) {
    LOG(WARNING) << "sdhcal calibrate: warning: the " << result.constants.events_training
                 << " training events hold a single beam energy ("
                 << result.constants.energies_gev[0]
                 << " GeV); the weights' dependence on N is not constrained";
  }
  std::printf("wrote %s\n", options.output.c_str());
}

}  // namespace sdhcal::app
