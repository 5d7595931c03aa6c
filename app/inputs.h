// What the application's runs share about their inputs: the cheap event total of a progress
// display, the note on hits dropped outside the geometry, the rows without a beam energy,
// and the list splitter of every comma-separated setting.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "calib/feature_table.h"
#include "calib/selection.h"
#include "calib/time_correction.h"
#include "core/geometry.h"
#include "core/shard.h"
#include "io/hit_io.h"

namespace sdhcal::app {

/// The number of events of `inputs` (within `shard`) when it is cheap to know: every input
/// an HDF5 file, whose event index holds the count. Otherwise 0 (unknown): counting a CSV or
/// LCIO file means reading it, and a progress total is not worth a second pass.
uint64_t CheapEventTotal(const std::vector<std::string>& inputs, const Geometry& geometry,
                         const HitReaderOptions& options, const Shard& shard);

/// Under --out_of_geometry=drop (`policy`): the count of dropped hits of `path`, printed as
/// "sdhcal COMMAND: PATH: N hits outside the geometry dropped (--out_of_geometry=drop)".
/// Nothing is printed under error. Hits dropped by a mask (--mask) are printed on stdout:
/// "sdhcal COMMAND: PATH: N hits on masked pads or ASICs dropped (--mask)".
void ReportOutOfGeometry(const char* command, const HitReader& reader, OutOfGeometry policy);

/// Warns, per file, about the rows the selection drops for holding no beam energy
/// ("sdhcal COMMAND: warning: f.csv: 500 of 500 events have energy_gev <= 0 ...").
void WarnAboutRowsWithoutBeamEnergy(const std::string& command, const calib::FeatureTable& table,
                                    const calib::EventSelection& selection);

/// The features of `files`, with the time-in-spill correction of `time_correction` (a JSON of
/// `sdhcal timecorrect`, calib/time_correction.h) applied when it is not empty; the
/// correction read is returned in *applied when given. Prints a note on stderr saying so.
calib::FeatureTable ReadCorrectedFeatures(const std::string& command,
                                          const std::vector<std::string>& files,
                                          const std::string& time_correction,
                                          calib::TimeCorrection* applied = nullptr);

/// Splits "a,b,c" into trimmed non-empty items.
std::vector<std::string> SplitList(const std::string& text, char sep = ',');

}  // namespace sdhcal::app
