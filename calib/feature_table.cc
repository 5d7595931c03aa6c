#include "calib/feature_table.h"

#include <unordered_map>

#include "io/features_csv.h"
#include "io/input_error.h"

namespace sdhcal::calib {
namespace {

struct EventKey {
  int64_t run;
  uint64_t event;
  bool operator==(const EventKey& o) const { return run == o.run && event == o.event; }
};
struct EventKeyHash {
  size_t operator()(const EventKey& k) const {
    return std::hash<uint64_t>()(k.event * 0x9E3779B97F4A7C15ull ^ static_cast<uint64_t>(k.run));
  }
};

}  // namespace

// An event that appears twice (a file listed under two names is refused earlier, by
// RegisterInput; this catches copies and concatenated files) would be trained on, or
// evaluated, twice: refused, naming both places.
FeatureTable ReadFeatureTable(const std::vector<std::string>& paths) {
  FeatureTable table;
  std::unordered_map<EventKey, size_t, EventKeyHash> seen;  // → index of the file
  for (size_t f = 0; f < paths.size(); ++f) {
    int64_t row_number = 0;
    auto extra = ReadFeatures(paths[f], [&](const EventFeatures& row) {
      ++row_number;
      const auto [it, fresh] = seen.try_emplace(EventKey{row.run, row.event}, f);
      if (!fresh) {
        throw InputError(paths[f] + ": data row " + std::to_string(row_number) +
                         ": duplicate event (run " + std::to_string(row.run) + ", event " +
                         std::to_string(row.event) + "), already in " + paths[it->second]);
      }
      table.rows.push_back(row);
    });
    table.files.push_back(paths[f]);
    table.file_rows.push_back(static_cast<size_t>(row_number));
    if (f == 0) {
      table.extra_columns = std::move(extra);
    } else if (extra != table.extra_columns) {
      throw InputError(paths[f] + ": extra columns differ from those of " + paths[0]);
    }
  }
  return table;
}

std::vector<RowsWithoutBeamEnergy> FindRowsWithoutBeamEnergy(const FeatureTable& table,
                                                             double min_energy_gev) {
  std::vector<RowsWithoutBeamEnergy> out;
  size_t begin = 0;
  for (size_t f = 0; f < table.files.size(); ++f) {
    RowsWithoutBeamEnergy c{table.files[f], table.file_rows[f], 0};
    for (size_t r = begin; r < begin + c.rows; ++r) {
      if (!(table.rows[r].energy_gev > min_energy_gev)) ++c.without_energy;
    }
    begin += c.rows;
    if (c.without_energy > 0) out.push_back(c);
  }
  return out;
}

}  // namespace sdhcal::calib
