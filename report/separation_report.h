// Output of `sdhcal separation` (paper §3.3, fig. 10): the e/π selection table next to the
// paper's numbers, the track-count figure, CSV/JSON tables and an index.html.
#pragma once

#include <string>
#include <vector>

#include "core/features.h"
#include "analysis/separation.h"

namespace sdhcal::report {

/// Writes into `output_dir` (created if needed): separation.csv and separation.json (the
/// selection per energy, with the paper's numbers alongside), samples.csv (fraction with
/// ≥ N tracks per particle and energy), scan.csv (N = 1 … scan_max_tracks),
/// track_counts.csv and track_counts.svg (the fig. 10 distributions, normalised), and
/// index.html. Returns the computed result.
SeparationResult WriteSeparationReport(const std::vector<EventFeatures>& features,
                                       const SeparationConfig& config,
                                       const std::string& output_dir);

/// The selection table as fixed-width text for terminals, one line per energy.
std::string FormatSeparationTable(const SeparationResult& result, const SeparationConfig& config);

}  // namespace sdhcal::report
