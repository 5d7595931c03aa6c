// `sdhcal effmap`'s run (app/steps.h): crossings measured on the workers, added in file
// order, the maps written and summarised.
#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "app/inputs.h"
#include "app/progress.h"
#include "app/steps.h"
#include "core/event_numbers.h"
#include "core/parallel.h"
#include "io/input_error.h"
#include "reco/layer_efficiency.h"
#include "reco/reco_pipeline.h"
#include "report/efficiency_report.h"

namespace sdhcal::app {
namespace {

void PrintSummary(const EfficiencyMap& map, const EfficiencyRunInfo& info, double seconds,
                  const std::string& output_dir) {
  const uint64_t events = info.events;
  const EfficiencySummary s = Summarize(map);
  const EfficiencyTotals& t = map.totals();
  std::printf("sdhcal effmap: %llu events, %lld HT tracks, %lld of high quality, %.1f s\n",
              static_cast<unsigned long long>(events),
              static_cast<long long>(t.tracks_found), static_cast<long long>(t.tracks_used),
              seconds);
  const std::string why = WhyNothingMeasured(map, info);
  if (why.empty()) {
    std::printf("  mean efficiency %.4f (RMS %.4f), mean multiplicity %.3f (RMS %.3f) over %d "
                "layers with >= %d tracks\n",
                s.mean_efficiency, s.rms_efficiency, s.mean_multiplicity, s.rms_multiplicity,
                s.layers, map.config().min_tracks);
  } else {
    // Said in words: a mean over no layer is no number (it printed "nan" before issue 34).
    std::printf("  no efficiency measured: %s\n", why.c_str());
  }
  std::printf("  crossings not counted: %lld busy, %lld near the edge, %lld dead, %lld where the "
              "track does not stand on both sides\n  report: %s/index.html\n",
              static_cast<long long>(t.vetoed_busy), static_cast<long long>(t.vetoed_edge),
              static_cast<long long>(t.vetoed_dead), static_cast<long long>(t.vetoed_short),
              output_dir.c_str());
}

}  // namespace

void Effmap(const EffmapOptions& o, const ProgressOptions& progress_options) {
  o.geometry.Validate();
  o.reco.Validate(o.geometry);
  o.efficiency.Validate(o.geometry);
  EfficiencyMap map(o.geometry, o.efficiency);
  RecoPipelineOptions options;
  options.threads = ResolveThreads(o.threads);
  options.batch_events = static_cast<size_t>(std::max(1, o.batch_events));
  options.reader = o.reader;
  options.shard = o.shard;
  // Crossings are measured on the workers, per slot, and added in file order.
  std::vector<std::vector<LayerCrossing>> slots(options.batch_events);
  std::vector<std::vector<int>> ids(options.batch_events);
  std::vector<int> layers_fired(options.batch_events);  // per slot, for "why no track"
  Progress progress("sdhcal effmap", CheapEventTotal(o.inputs, o.geometry, o.reader, o.shard),
                    progress_options);
  size_t committed = 0;
  EfficiencyRunInfo info;
  RecoPipelineCallbacks callbacks;
  callbacks.analyse = [&](size_t slot, const Event& event, const EventReco& reco) {
    map.Measure(reco, &ids[slot], &slots[slot]);
    std::vector<int>& seen = ids[slot];  // the scratch is free again after Measure
    seen.clear();
    for (const Hit& h : event.hits) seen.push_back(h.k);
    std::sort(seen.begin(), seen.end());
    layers_fired[slot] = static_cast<int>(std::unique(seen.begin(), seen.end()) - seen.begin());
  };
  // An event read twice (inputs sharing (run, event)) would count its crossings twice: refused
  // as reco refuses it (core/event_numbers.h).
  EventNumbers numbers;
  std::vector<std::string> opened;
  callbacks.on_file = [&](const HitReader& reader) { opened.push_back(reader.path()); };
  callbacks.commit = [&](size_t slot, const Event& event) {
    const int first = numbers.Add(event.run, event.event, static_cast<int>(opened.size()) - 1);
    if (first >= 0) {
      throw InputError(opened.back() + ": event " + std::to_string(event.event) + " of run " +
                       std::to_string(event.run) + " is already in " + opened[first] +
                       " (an event may be read once: its crossings would be counted twice)");
    }
    map.Add(slots[slot]);
    info.max_layers_fired = std::max(info.max_layers_fired, layers_fired[slot]);
    progress.Update(++committed);
  };
  info.inputs = o.inputs;
  info.shard = o.shard;
  info.out_of_geometry_drop = options.reader.out_of_geometry == OutOfGeometry::kDrop;
  callbacks.on_file_done = [&](const HitReader& reader) {
    info.out_of_geometry_dropped += reader.dropped_out_of_geometry();
    ReportOutOfGeometry("effmap", reader, o.reader.out_of_geometry);
  };
  const size_t events = RunRecoPipeline(o.inputs, o.geometry, o.reco, options, callbacks);
  progress.Finish();
  const double seconds = progress.Seconds();
  info.events = events;
  WriteEfficiencyReport(map, info, o.output_dir);
  PrintSummary(map, info, seconds, o.output_dir);
}

}  // namespace sdhcal::app
