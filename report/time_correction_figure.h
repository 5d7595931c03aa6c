// The figure of `sdhcal timecorrect`: per run, the mean Nhit per time-in-spill bin before
// and after the correction, with the fitted curve f_1 + f_2 + f_3 (calib/time_correction.h).
#pragma once

#include <string>

#include "calib/time_correction.h"
#include "plot/plot.h"

namespace sdhcal::report {

/// One panel per run (stacked, shared time axis). `measured_on` completes the title
/// ("... on the fast simulation, 3 runs"): every physics figure says what it was measured on.
plot::Figure TimeCorrectionFigure(const calib::TimeCorrection& correction,
                                  const std::string& measured_on);

}  // namespace sdhcal::report
