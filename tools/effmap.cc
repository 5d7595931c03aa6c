// `sdhcal effmap`: per-layer and per-ASIC efficiency and multiplicity from high-quality HT
// tracks (paper §3.1, SPEC §4), on any mix of runs.
#include <gflags/gflags.h>

#include <charconv>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "reco/layer_efficiency.h"
#include "core/event_numbers.h"
#include "core/parallel.h"
#include "io/input_error.h"
#include "reco/reco_pipeline.h"
#include "sim/config_text.h"
#include "report/efficiency_report.h"
#include "tools/command.h"
#include "tools/common_flags.h"
#include "tools/progress.h"
#include "tools/reco_flags.h"
#include "tools/steps.h"

namespace {
const sdhcal::EfficiencyConfig kEff;  // the defaults of the flags below
}  // namespace

DEFINE_double(eff_radius_cm, kEff.search_radius_cm,
              "Efficiency: cluster search radius around the intercept, cm (paper §3.1: 2)");
DEFINE_double(eff_edge_margin_cm, kEff.edge_margin_cm,
              "Efficiency: skip intercepts closer than this to the active-area edge, cm");
DEFINE_double(eff_busy_radius_cm, kEff.busy_radius_cm,
              "Efficiency: radius of the busy-region veto around the intercept, cm");
DEFINE_int32(eff_busy_max_hits, kEff.busy_max_hits,
             "Efficiency: a crossing with more foreign hits than this within the busy radius "
             "is not counted (-1: no veto)");
DEFINE_int32(eff_min_layers_each_side, kEff.min_layers_each_side,
             "Efficiency: the track needs clusters in at least N layers on each side of the "
             "tested layer, or in all layers that exist there (1: plain interpolation)");
DEFINE_double(eff_asic_margin_cm, kEff.asic_margin_cm,
              "Efficiency: the ASIC map counts intercepts at least this far inside the ASIC, cm");
DEFINE_string(dead_layers, "", "Layers excluded from the efficiency maps, K,... (0-based)");

namespace sdhcal::tools {
namespace {

EffmapOptions EffmapOptionsFromFlags() {
  RequireFlag("input", FLAGS_input);
  RequireFlag("output_dir", FLAGS_output_dir);
  EffmapOptions o;
  o.inputs = FileList("input", FLAGS_input);
  o.output_dir = FLAGS_output_dir;
  o.geometry = GeometryFromFlags();
  o.reco = RecoConfigFromFlags();
  EfficiencyConfig& config = o.efficiency;
  config.search_radius_cm = FLAGS_eff_radius_cm;
  config.edge_margin_cm = FLAGS_eff_edge_margin_cm;
  config.busy_radius_cm = FLAGS_eff_busy_radius_cm;
  config.busy_max_hits = FLAGS_eff_busy_max_hits;
  config.min_layers_each_side = FLAGS_eff_min_layers_each_side;
  config.asic_margin_cm = FLAGS_eff_asic_margin_cm;
  config.dead_asics = ParseDeadAsics(FLAGS_dead_asics);  // the same syntax as simulate
  for (const std::string& k : SplitList(FLAGS_dead_layers)) {
    int layer = -1;
    const auto [end, ec] = std::from_chars(k.data(), k.data() + k.size(), layer);
    if (ec != std::errc() || end != k.data() + k.size()) {
      throw std::invalid_argument("--dead_layers: bad layer '" + k + "'");
    }
    config.dead_layers.push_back(layer);
  }
  o.reader = HitReaderOptionsFromFlags();
  o.threads = FLAGS_threads;
  o.batch_events = FLAGS_batch_events;
  o.shard = ShardFromFlags();
  return o;
}

void PrintSummary(const EfficiencyMap& map, size_t events, double seconds,
                  const std::string& output_dir) {
  const EfficiencySummary s = Summarize(map);
  std::printf(
      "sdhcal effmap: %zu events, %lld high-quality tracks, %.1f s\n"
      "  mean efficiency %.4f (RMS %.4f), mean multiplicity %.3f (RMS %.3f) over %d layers\n"
      "  crossings not counted: %lld busy, %lld near the edge, %lld dead\n"
      "  report: %s/index.html\n",
      events, static_cast<long long>(map.tracks_used()), seconds, s.mean_efficiency,
      s.rms_efficiency, s.mean_multiplicity, s.rms_multiplicity, s.layers,
      static_cast<long long>(map.vetoed_busy()), static_cast<long long>(map.vetoed_edge()),
      static_cast<long long>(map.vetoed_dead()), output_dir.c_str());
}

// Effmap with the progress display given (the command's flags, or the demo's default).
void EffmapWithProgress(const EffmapOptions& o, const ProgressOptions& progress_options) {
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
  Progress progress("sdhcal effmap", CheapEventTotal(o.inputs, o.geometry, o.reader, o.shard),
                    progress_options);
  size_t committed = 0;
  RecoPipelineCallbacks callbacks;
  callbacks.analyse = [&](size_t slot, const Event&, const EventReco& reco) {
    map.Measure(reco, &ids[slot], &slots[slot]);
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
    progress.Update(++committed);
  };
  EfficiencyRunInfo info;
  info.inputs = o.inputs;
  info.shard = o.shard;
  info.out_of_geometry_drop = options.reader.out_of_geometry == OutOfGeometry::kDrop;
  callbacks.on_file_done = [&](const HitReader& reader) {
    info.out_of_geometry_dropped += reader.dropped_out_of_geometry();
    ReportOutOfGeometry("effmap", reader);
  };
  const size_t events = RunRecoPipeline(o.inputs, o.geometry, o.reco, options, callbacks);
  progress.Finish();
  const double seconds = progress.Seconds();
  info.events = events;
  WriteEfficiencyReport(map, info, o.output_dir);
  PrintSummary(map, events, seconds, o.output_dir);
}

}  // namespace

void Effmap(const EffmapOptions& o) { EffmapWithProgress(o, InPlaceOnTerminal()); }


SDHCAL_REGISTER_COMMAND(Command{
    .name = "effmap",
    .summary = "per-layer and per-ASIC efficiency and multiplicity maps from HT tracks",
    .usage = "sdhcal effmap --input=F[,F...] --output_dir=DIR [--dead_asics=K:A,...] "
             "[--dead_layers=K,...]",
    .flags = Flags({{"input", "output_dir", "dead_asics", "dead_layers", "eff_radius_cm",
                     "eff_edge_margin_cm", "eff_busy_radius_cm", "eff_busy_max_hits", "eff_min_layers_each_side", "eff_asic_margin_cm", "threads",
                     "batch_events", "shard"},
                    kHitReaderFlags, kGeometryFlags, kRecoFlags, kProgressFlags}),
    .run =
        [] {
          const ProgressOptions progress = ProgressOptionsFromFlags();
          EffmapWithProgress(EffmapOptionsFromFlags(), progress);
          return 0;
        },
    .order = 60,
});

}  // namespace sdhcal::tools
