// Output of `sdhcal effmap`: per-layer and per-ASIC tables, the fig. 4 summary, SVG figures
// and an index.html (SPEC §4, paper fig. 4).
#pragma once

#include <string>

#include "core/provenance.h"
#include "core/shard.h"
#include "reco/layer_efficiency.h"

namespace sdhcal {

/// What the run was, for the page header and summary.json.
struct EfficiencyRunInfo {
  std::vector<std::string> inputs;
  uint64_t events = 0;
  bool out_of_geometry_drop = false;   ///< read with --out_of_geometry=drop
  uint64_t out_of_geometry_dropped = 0;  ///< hits dropped then (recorded in summary.json)
  Shard shard;  ///< the share of the inputs measured (recorded in counts.csv only)
  /// The most layers with hits in one event (-1: not known, e.g. after a merge): says why
  /// no track was found when there are fewer than a track needs.
  int max_layers_fired = -1;
  /// What made the counts (core/provenance.h): the running command's by default; a merge
  /// carries its parts' own, so that the merged report is what one job writes.
  Provenance provenance = ProcessProvenance();
};

/// Writes counts.csv (report/efficiency_counts.h), layers.csv, asics.csv, summary.json,
/// efficiency_layers.svg, multiplicity_layers.svg, asics/layer_KK.svg (the ASIC map of layer
/// KK with every ASIC's number of tracks) and index.html (all maps, small) into `output_dir`
/// (created if missing). Each file is written atomically.
void WriteEfficiencyReport(const EfficiencyMap& map, const EfficiencyRunInfo& info,
                           const std::string& output_dir);

/// Why no layer has an efficiency, in one sentence ("" when some layer is measured): no
/// event, no HT track, none of high quality, every crossing vetoed (with the count of each
/// reason), or every layer masked.
std::string WhyNothingMeasured(const EfficiencyMap& map, const EfficiencyRunInfo& info);

}  // namespace sdhcal
