// The energy report's files (paper §3.2, SPEC §5): the computation of analysis/energy_report.h
// written as tables (summary.csv, summary.json, energies.csv), SVG figures and a
// self-contained index.html, plus the headline table for terminals.
#pragma once

#include <string>

#include "analysis/energy_report.h"
#include "calib/constants.h"
#include "calib/feature_table.h"

namespace sdhcal::report {

/// Writes a computed report into `output_dir` (created if needed): summary.csv,
/// summary.json, energies.csv, linearity.svg, resolution.svg, evolution.svg,
/// ereco_<E>gev.svg and index.html. `table` is the features the report was computed from
/// (the evolution figure reads them).
void WriteReportFiles(const EnergyReport& report, const calib::FeatureTable& table,
                      const calib::CalibrationConstants& standard,
                      const calib::CalibrationConstants& ht, const ReportConfig& config,
                      const std::string& output_dir);

/// ComputeEnergyReport, then WriteReportFiles. Returns the report; throws like
/// ComputeEnergyReport.
EnergyReport WriteReport(const calib::FeatureTable& table,
                         const calib::CalibrationConstants& standard,
                         const calib::CalibrationConstants& ht, const ReportConfig& config,
                         const std::string& output_dir);

/// The headline table as fixed-width text (one line per energy), for terminals.
std::string FormatSummaryTable(const EnergyReport& report);

}  // namespace sdhcal::report
