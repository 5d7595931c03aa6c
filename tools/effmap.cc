// `sdhcal effmap`: per-layer and per-ASIC efficiency and multiplicity from high-quality HT
// tracks (paper §3.1, SPEC §4), on any mix of runs.
#include <gflags/gflags.h>

#include <algorithm>
#include <charconv>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/hit_mask.h"
#include "reco/layer_efficiency.h"
#include "core/config_text.h"
#include "tools/command.h"
#include "tools/common_flags.h"
#include "tools/reco_flags.h"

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
DEFINE_int32(eff_min_tracks, kEff.min_tracks,
             "Efficiency: layers and ASICs with fewer counted crossings are masked (hatched in "
             "the maps, flagged in the tables, left out of the averages)");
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
  config.min_tracks = FLAGS_eff_min_tracks;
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
  // A masked ASIC (--mask) is excluded from the maps as a dead one is; its hits are dropped.
  if (!o.reader.mask.empty()) {
    const HitMask mask = HitMask::Load(o.reader.mask, o.geometry);
    for (const auto& asic : mask.asics()) {
      if (std::find(config.dead_asics.begin(), config.dead_asics.end(), asic) ==
          config.dead_asics.end()) {
        config.dead_asics.push_back(asic);
      }
    }
  }
  o.threads = FLAGS_threads;
  o.batch_events = FLAGS_batch_events;
  o.shard = ShardFromFlags();
  return o;
}

}  // namespace

SDHCAL_REGISTER_COMMAND(Command{
    .name = "effmap",
    .summary = "per-layer and per-ASIC efficiency and multiplicity maps from HT tracks",
    .usage = "sdhcal effmap --input=F[,F...] --output_dir=DIR [--dead_asics=K:A,...] "
             "[--dead_layers=K,...]",
    .flags = Flags({{"input", "output_dir", "dead_asics", "dead_layers", "mask", "eff_radius_cm",
                     "eff_edge_margin_cm", "eff_busy_radius_cm", "eff_busy_max_hits",
                     "eff_min_layers_each_side", "eff_min_tracks", "threads",
                     "batch_events", "shard"},
                    kHitReaderFlags, kGeometryFlags, kRecoFlags, kProgressFlags}),
    .run =
        [] {
          const ProgressOptions progress = ProgressOptionsFromFlags();
          Effmap(EffmapOptionsFromFlags(), progress);
          return 0;
        },
    .order = 60,
});

}  // namespace sdhcal::tools
