// The calibration-and-report computation of `sdhcal demo` in one call: calibrate the standard
// and the HT-weighted models on the same features and selection, then compute the energy
// report from both. report/energy_chain.h writes it (constants files and the report).
#pragma once

#include "analysis/energy_report.h"
#include "calib/calibrator.h"
#include "calib/feature_table.h"

namespace sdhcal::report {

struct EnergyChainResult {
  calib::CalibrationResult standard;  ///< constants and Ceres reports of the standard fit
  calib::CalibrationResult ht;        ///< the same for the HT-weighted fit
  EnergyReport report;
};

/// Calibrates both models with `base` (its `model` field is ignored; a start vector of the
/// wrong size for the HT model is dropped) and computes the report. Throws like Calibrate and
/// ComputeEnergyReport.
EnergyChainResult ComputeEnergyChain(const calib::FeatureTable& table,
                                     const calib::CalibConfig& base, const ReportConfig& config);

}  // namespace sdhcal::report
