// The ROC outputs of `sdhcal separation` (analysis/separation_roc.h): every scanned selection
// per energy as CSV, the best selections at the e− rejection targets as CSV and JSON, and one
// ROC figure per energy (π− efficiency against e− rejection) with the paper's point.
#pragma once

#include <string>

#include "analysis/separation.h"
#include "analysis/separation_roc.h"

namespace sdhcal::report {

/// Writes into `output_dir` (which must exist): roc.csv (every point: energy, family,
/// selection, e− rejection and π− efficiency with binomial errors and 68 % Wilson bounds),
/// roc_best.csv and roc.json (the best selection per energy and target: chosen-on and
/// measured figures), roc_<E>gev.svg per energy (E as EnergyTag writes it) and roc.html (the
/// best selections and the figures).
void WriteRocReport(const RocResult& result, const SeparationConfig& separation,
                    const RocConfig& config, const std::string& output_dir);

/// The best selections as terminal text, one line per energy and target.
std::string FormatRocBest(const RocResult& result);

}  // namespace sdhcal::report
