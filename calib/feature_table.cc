#include "calib/feature_table.h"

#include "io/features_csv.h"
#include "io/input_error.h"

namespace sdhcal::calib {

FeatureTable ReadFeatureTable(const std::vector<std::string>& paths) {
  FeatureTable table;
  for (size_t f = 0; f < paths.size(); ++f) {
    auto extra = ReadFeatures(paths[f], [&](const EventFeatures& row) { table.rows.push_back(row); });
    if (f == 0) {
      table.extra_columns = std::move(extra);
    } else if (extra != table.extra_columns) {
      throw InputError(paths[f] + ": extra columns differ from those of " + paths[0]);
    }
  }
  return table;
}

}  // namespace sdhcal::calib
