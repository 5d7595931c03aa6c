// The front page of a results folder (issue 34 part 1): one page skeleton for `sdhcal demo`
// and for every campaign (`sdhcal dashboard`, workflow/Snakefile's rule index). It is made
// from what the folder holds, so the demo and a campaign cannot drift apart:
//   - the headline table of the energy report (report/summary.json): per beam energy the
//     linearity and R/E of the standard and HT-weighted estimates and ΔR/R, each ± stat ⊕
//     syst when the report has systematics (± stat otherwise, and the table says so), and the
//     resolution-curve fits;
//   - thumbnails of the key figures that exist: linearity, resolution and ΔR/R, efficiency per
//     layer (every effmap folder), e/π separation, the fidelity comparisons (compare-hits);
//   - the efficiency maps' summaries (tracks, mean ε, or why nothing was measured);
//   - the run list (every features CSV: run, particle, energy, events) and the energy
//     report's selection (events read, selected, evaluated, and the cuts);
//   - the version and settings of the report and of the page;
//   - a link to every page (.html) below the folder, the event displays (.svg) at its top, and
//     the JSON results (constants/, evaluate/). Folders logs/ and shards/ are left out.
// The page holds no time, host or absolute path: a campaign's is byte-identical however it ran.
#pragma once

#include <string>

#include "core/provenance.h"

namespace sdhcal::report {

struct DashboardConfig {
  std::string title = "sdhcal results";  ///< <h1> and <title>
  std::string description;               ///< one paragraph under the title (plain text)
};

/// Writes `output_dir`/index.html (atomically) from the folder's contents. Throws
/// std::invalid_argument if `output_dir` is not a folder, InputError naming the file for a
/// summary.json that does not parse.
void WriteDashboard(const std::string& output_dir, const DashboardConfig& config,
                    const Provenance& provenance = ProcessProvenance());

}  // namespace sdhcal::report
