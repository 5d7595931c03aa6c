// counts.csv of `sdhcal effmap`: the integer counts behind every ratio, with the settings and
// the run, so that the outputs of N jobs (shards of one input, or different runs) merge into
// exactly what one job over all of them writes (`sdhcal merge --effmap`, issue 17).
//
//   # format=sdhcal-effmap-counts          then, one per line: version (2), shard (I/N), events,
//   # input.0=run1.h5 …                    out_of_geometry_drop, out_of_geometry_dropped,
//   # geometry.* and eff.* settings        tracks_found, tracks_used, vetoed_busy, vetoed_edge,
//                                          vetoed_dead, vetoed_short
//   layer,asic,tracks,efficient,sum_mult,sum_mult2,dead,dead_crossings
//   0,-1,…                                 asic -1: the layer's own row, then its ASICs
#pragma once

#include <string>
#include <vector>

#include "report/efficiency_report.h"

namespace sdhcal {

struct EfficiencyCounts {
  EfficiencyMap map;
  EfficiencyRunInfo info;
};

/// Writes counts.csv atomically. Throws OutputError for an input path that a line cannot
/// hold (a control byte) or a failed write.
void WriteEfficiencyCounts(const EfficiencyMap& map, const EfficiencyRunInfo& info,
                           const std::string& path);

/// Reads a counts.csv back. Throws InputError naming the file and line.
EfficiencyCounts ReadEfficiencyCounts(const std::string& path);

/// Merges parts, in order, into the counts of one job over all their events. Parts must
/// share geometry and efficiency settings. Consecutive parts that are shards of the same
/// inputs must be all N of them, in order 0 … N−1 (their inputs count once); other parts
/// are whole runs whose inputs are listed one after the other. Throws InputError naming
/// the part (`names[i]`) that does not fit.
EfficiencyCounts MergeEfficiencyCounts(const std::vector<EfficiencyCounts>& parts,
                                       const std::vector<std::string>& names);

}  // namespace sdhcal
