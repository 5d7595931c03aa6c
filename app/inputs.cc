#include "app/inputs.h"

#include <glog/logging.h>

#include <algorithm>
#include <cstdio>

#include "core/event.h"

namespace sdhcal::app {

uint64_t CheapEventTotal(const std::vector<std::string>& inputs, const Geometry& geometry,
                         const HitReaderOptions& options, const Shard& shard) {
  if (inputs.empty() || !std::all_of(inputs.begin(), inputs.end(), IsHdf5HitFile)) return 0;
  uint64_t all = 0;
  for (const uint64_t n : CountEvents(inputs, geometry, options)) all += n;
  const auto [first, last] = shard.Range(all);
  return last - first;
}

void ReportOutOfGeometry(const char* command, const HitReader& reader, OutOfGeometry policy) {
  // Masked hits are a result of the run (stdout, with the summary), not a warning.
  if (reader.masked_hits() > 0) {
    std::printf("sdhcal %s: %s: %llu hits on masked pads or ASICs dropped (--mask)\n", command,
                reader.path().c_str(), static_cast<unsigned long long>(reader.masked_hits()));
  }
  if (reader.dropped_out_of_geometry() == 0 && policy != OutOfGeometry::kDrop) return;
  LOG(WARNING) << "sdhcal " << command << ": " << reader.path() << ": "
               << reader.dropped_out_of_geometry()
               << " hits outside the geometry dropped (--out_of_geometry=drop)";
}

calib::FeatureTable ReadCorrectedFeatures(const std::string& command,
                                          const std::vector<std::string>& files,
                                          const std::string& time_correction,
                                          calib::TimeCorrection* applied) {
  calib::FeatureTable table = calib::ReadFeatureTable(files);
  if (time_correction.empty()) return table;
  const calib::TimeCorrection correction = calib::ReadTimeCorrectionJson(time_correction);
  calib::ApplyTimeCorrection(correction, table);
  LOG(INFO) << "sdhcal " << command << ": N1, N2, N3 corrected for the time in spill ("
            << time_correction << ", pol" << correction.config.degree << ")";
  if (applied) *applied = correction;
  return table;
}

void WarnAboutRowsWithoutBeamEnergy(const std::string& command, const calib::FeatureTable& table,
                                    const calib::EventSelection& selection) {
  for (const auto& c : calib::FindRowsWithoutBeamEnergy(table, selection.min_energy_gev)) {
    LOG(WARNING) << "sdhcal " << command << ": warning: " << c.file << ": " << c.without_energy
                 << " of " << c.rows << " events have energy_gev <= "
                 << FormatDouble(selection.min_energy_gev)
                 << " (no beam energy) and are not used";
  }
}

std::vector<std::string> SplitList(const std::string& text, char sep) {
  std::vector<std::string> out;
  size_t start = 0;
  while (start <= text.size()) {
    size_t end = text.find(sep, start);
    if (end == std::string::npos) end = text.size();
    std::string item = text.substr(start, end - start);
    const auto b = item.find_first_not_of(" \t");
    const auto e = item.find_last_not_of(" \t");
    if (b != std::string::npos) out.push_back(item.substr(b, e - b + 1));
    start = end + 1;
  }
  return out;
}

}  // namespace sdhcal::app
