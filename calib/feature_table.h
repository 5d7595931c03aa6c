// The features of one or more files, in memory, with the names of their extra columns.
#pragma once

#include <string>
#include <vector>

#include "core/features.h"

namespace sdhcal::calib {

struct FeatureTable {
  std::vector<std::string> extra_columns;  ///< names of EventFeatures::extra, in order
  std::vector<EventFeatures> rows;
  std::vector<std::string> files;  ///< the files read, in order
  std::vector<size_t> file_rows;   ///< rows read from each of them
};

/// Rows of one file that hold no beam energy.
struct RowsWithoutBeamEnergy {
  std::string file;
  size_t rows = 0;            ///< rows of the file
  size_t without_energy = 0;  ///< of them, rows with energy_gev <= min_energy_gev
};

/// The files with at least one row at or below `min_energy_gev` (the selection drops those
/// rows: a whole file of them, e.g. a sample simulated without --energy, would vanish
/// without a word otherwise), in the order read.
std::vector<RowsWithoutBeamEnergy> FindRowsWithoutBeamEnergy(const FeatureTable& table,
                                                             double min_energy_gev);

/// Reads every row of the files (features CSV, SPEC §7). Files must share their extra
/// columns. Throws InputError on a malformed file.
FeatureTable ReadFeatureTable(const std::vector<std::string>& paths);

}  // namespace sdhcal::calib
