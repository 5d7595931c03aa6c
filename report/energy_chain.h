// The calibration-and-report chain of `sdhcal demo` with its files: the computation of
// analysis/energy_chain.h, then both constants files and the energy report.
#pragma once

#include <string>

#include "analysis/energy_chain.h"

namespace sdhcal::report {

/// ComputeEnergyChain, then writes `<output_dir>/constants_standard.json`,
/// `<output_dir>/constants_ht.json` and the report (WriteReportFiles) into `output_dir`.
/// Throws like Calibrate and WriteReport.
EnergyChainResult RunEnergyChain(const calib::FeatureTable& table, const calib::CalibConfig& base,
                                 const ReportConfig& config, const std::string& output_dir);

}  // namespace sdhcal::report
