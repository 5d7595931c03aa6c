// The calibration-and-report chain of `sdhcal demo` in one call: calibrate the standard and the
// HT-weighted models on the same features and selection, write both constants files and the
// energy report.
#pragma once

#include <string>

#include "calib/calibrator.h"
#include "calib/feature_table.h"
#include "report/energy_report.h"

namespace sdhcal::report {

struct EnergyChainResult {
  calib::CalibrationResult standard;  ///< constants and Ceres reports of the standard fit
  calib::CalibrationResult ht;        ///< the same for the HT-weighted fit
  EnergyReport report;
};

/// Calibrates both models with `base` (its `model` field is ignored), writes
/// `<output_dir>/constants_standard.json`, `<output_dir>/constants_ht.json` and the report
/// (WriteReport) into `output_dir`. Throws like Calibrate and WriteReport.
EnergyChainResult RunEnergyChain(const calib::FeatureTable& table, const calib::CalibConfig& base,
                                 const ReportConfig& config, const std::string& output_dir);

}  // namespace sdhcal::report
