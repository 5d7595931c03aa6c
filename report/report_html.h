// The energy report's index.html: tables and inline SVG figures in one self-contained page
// (no scripts, no network).
#pragma once

#include <string>

#include "calib/constants.h"
#include "analysis/energy_report.h"
#include "report/report_figures.h"

namespace sdhcal::report {

std::string IndexHtml(const EnergyReport& report, const calib::CalibrationConstants& standard,
                      const calib::CalibrationConstants& ht, const ReportConfig& config,
                      const ReportFigures& figures);
void WriteIndexHtml(const std::string& path, const EnergyReport& report,
                    const calib::CalibrationConstants& standard,
                    const calib::CalibrationConstants& ht, const ReportConfig& config,
                    const ReportFigures& figures);

}  // namespace sdhcal::report
