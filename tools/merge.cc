// `sdhcal merge`: joins the outputs of N jobs (shards of one input, `--shard=I/N`, or
// separate runs) into exactly what one job over all of them writes (issue 17).
#include <gflags/gflags.h>

#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "calib/feature_table.h"
#include "core/event_numbers.h"
#include "io/input_error.h"
#include "io/output_transaction.h"
#include "io/table_concat.h"
#include "io/tracks_csv.h"
#include "report/efficiency_counts.h"
#include "tools/command.h"
#include "tools/common_flags.h"
#include "app/progress.h"

DEFINE_string(effmap, "",
              "merge: effmap output folders (each with its counts.csv), comma-separated, in order");
DECLARE_string(tracks);

namespace sdhcal::tools {
namespace {

int RunMerge() {
  const ProgressOptions progress_options = ProgressOptionsFromFlags();
  const int kinds = !FLAGS_features.empty() + !FLAGS_tracks.empty() + !FLAGS_effmap.empty();
  if (kinds != 1) {
    throw std::invalid_argument("give exactly one of --features, --tracks or --effmap");
  }
  if (!FLAGS_effmap.empty()) {
    RequireFlag("output_dir", FLAGS_output_dir);
    const std::vector<std::string> dirs = FileList("effmap", FLAGS_effmap);
    // Steps: each counts.csv read, then the merged report written.
    Progress progress("sdhcal merge", dirs.size() + 1, progress_options, "steps");
    std::vector<EfficiencyCounts> parts;
    std::vector<std::string> names;
    for (const std::string& d : dirs) {
      names.push_back((std::filesystem::path(d) / "counts.csv").string());
      parts.push_back(ReadEfficiencyCounts(names.back()));
      progress.Update(parts.size());
    }
    const EfficiencyCounts merged = MergeEfficiencyCounts(parts, names);
    WriteEfficiencyReport(merged.map, merged.info, FLAGS_output_dir);
    progress.Update(dirs.size() + 1);
    progress.Finish();
    std::printf("sdhcal merge: %zu effmap outputs, %llu events, %lld high-quality tracks -> %s\n",
                parts.size(), static_cast<unsigned long long>(merged.info.events),
                static_cast<long long>(merged.map.tracks_used()), FLAGS_output_dir.c_str());
    return 0;
  }
  RequireFlag("output", FLAGS_output);
  const bool features = !FLAGS_features.empty();
  const std::vector<std::string> parts = features ? FileList("features", FLAGS_features) : FileList("tracks", FLAGS_tracks);
  // Each part is read in full first, so a malformed one is refused before anything is
  // written; features are also checked for an event in two parts (calib::ReadFeatureTable).
  // Steps: each part checked, then all of them joined (one step: io/table_concat.h).
  Progress progress("sdhcal merge", parts.size() + 1, progress_options, "steps");
  size_t rows = 0;
  if (features) {
    rows = calib::ReadFeatureTable(parts).rows.size();
    progress.Update(parts.size());
  } else {
    // An event's tracks are in one part, as reco writes them: an event in two parts (a part
    // given twice, or copied) would have its tracks counted twice (issue 35). Features are
    // checked alike by ReadFeatureTable.
    EventNumbers events;
    for (size_t k = 0; k < parts.size(); ++k) {
      bool any = false;
      int64_t run = 0;
      uint64_t event = 0;
      ReadTracks(parts[k], [&](const TrackRecord& t) {
        ++rows;
        if (any && t.run == run && t.event == event) return;  // the event's next track
        any = true;
        run = t.run;
        event = t.event;
        const int first = events.Add(run, event, static_cast<int>(k));
        if (first >= 0) {
          throw InputError(parts[k] + ": tracks of event " + std::to_string(event) + " of run " +
                           std::to_string(run) + ", which " + parts[first] +
                           " holds already (each event's tracks come from one part)");
        }
      });
      progress.Update(k + 1);
    }
  }
  for (const std::string& p : parts) ForgetInput(p);  // read again, once, to be joined
  ConcatenateCsvTables(parts, FLAGS_output);
  progress.Update(parts.size() + 1);
  progress.Finish();
  std::printf("sdhcal merge: %zu %s files, %zu rows -> %s\n", parts.size(),
              features ? "features" : "tracks", rows, FLAGS_output.c_str());
  return 0;
}

}  // namespace

SDHCAL_REGISTER_COMMAND(Command{
    .name = "merge",
    .summary = "join the outputs of shards or runs: features, tracks or effmap (as one job)",
    .usage = "sdhcal merge --features=F0.csv,F1.csv,... --output=F.csv\n"
             "  sdhcal merge --tracks=T0.csv,T1.csv,... --output=T.csv\n"
             "  sdhcal merge --effmap=DIR0,DIR1,... --output_dir=DIR   (shards 0 … N-1 in order)",
    .flags = Flags({{"features", "tracks", "effmap", "output", "output_dir"}, kProgressFlags}),
    .run = RunMerge,
    .order = 65,
});

}  // namespace sdhcal::tools
