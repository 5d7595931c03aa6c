// The energy report's tables: summary.csv, summary.json and energies.csv.
#pragma once

#include <string>

#include "calib/constants.h"
#include "calib/feature_table.h"
#include "analysis/energy_report.h"

namespace sdhcal::report {

/// summary.csv: one row per beam energy (columns documented in docs/CALIBRATION.md).
std::string SummaryCsv(const EnergyReport& report);
void WriteSummaryCsv(const std::string& path, const EnergyReport& report);

/// summary.json: the rows, both resolution-curve fits, event counts and the constants' names.
std::string SummaryJson(const EnergyReport& report, const calib::CalibrationConstants& standard,
                        const calib::CalibrationConstants& ht);
void WriteSummaryJson(const std::string& path, const EnergyReport& report,
                      const calib::CalibrationConstants& standard,
                      const calib::CalibrationConstants& ht);

/// energies.csv: run,event,energy_gev,e_std,e_ht for every selected event of the evaluation
/// half (the events behind the summary, EnergyReport::energies), in input order.
void WriteEnergiesCsv(const std::string& path, const EnergyReport& report);

}  // namespace sdhcal::report
