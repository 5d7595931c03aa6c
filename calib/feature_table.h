// The features of one or more files, in memory, with the names of their extra columns.
#pragma once

#include <string>
#include <vector>

#include "core/features.h"

namespace sdhcal::calib {

struct FeatureTable {
  std::vector<std::string> extra_columns;  ///< names of EventFeatures::extra, in order
  std::vector<EventFeatures> rows;
};

/// Reads every row of the files (features CSV, SPEC §7). Files must share their extra
/// columns. Throws InputError on a malformed file.
FeatureTable ReadFeatureTable(const std::vector<std::string>& paths);

}  // namespace sdhcal::calib
