// `sdhcal reco`: Hough-transform reconstruction of hit files into the features CSV and,
// optionally, the tracks CSV (SPEC §3, §7). Parallel over events; output independent of
// --threads.
#include <gflags/gflags.h>

#include <string>

#include "tools/command.h"
#include "tools/common_flags.h"
#include "tools/reco_flags.h"

DEFINE_string(tracks, "", "Optional tracks CSV (one row per track, SPEC §7)");
DEFINE_double(logbook_energy, sdhcal::app::RecoOptions{}.logbook_energy_gev,
              "Beam energy of the run from the logbook, GeV, for inputs whose metadata has none "
              "(a real run's hits); an input that records another energy is refused (0: from the files)");
DEFINE_string(logbook_particle, sdhcal::app::RecoOptions{}.logbook_particle.c_str(),
              "Beam particle of the run from the logbook (e.g. pi-), for inputs whose metadata has "
              "none; an input that records another particle is refused (empty: from the files)");
DEFINE_int64(max_event_hits, sdhcal::app::RecoOptions{}.max_event_hits,
             "Skip (do not reconstruct) events with more hits than this; each skipped event is "
             "counted in the summary (0 = no cap)");
DEFINE_string(simd, sdhcal::app::RecoOptions{}.simd,
              "SIMD level of the reconstruction's kernels: auto (the CPU's best), plain, sse2 or "
              "avx512; every level gives the same outputs");

namespace sdhcal::tools {
namespace {

RecoOptions RecoOptionsFromFlags() {
  RequireFlag("input", FLAGS_input);
  RequireFlag("features", FLAGS_features);
  RecoOptions o;
  o.inputs = FileList("input", FLAGS_input);
  o.features = FLAGS_features;
  o.tracks = FLAGS_tracks;
  o.geometry = GeometryFromFlags();
  o.config = RecoConfigFromFlags();
  o.reader = HitReaderOptionsFromFlags();
  o.threads = FLAGS_threads;
  o.batch_events = FLAGS_batch_events;
  o.max_event_hits = FLAGS_max_event_hits;
  o.shard = ShardFromFlags();
  o.logbook_energy_gev = FLAGS_logbook_energy;
  o.logbook_particle = FLAGS_logbook_particle;
  o.simd = FLAGS_simd;
  return o;
}

}  // namespace

SDHCAL_REGISTER_COMMAND(Command{
    .name = "reco",
    .summary = "Hough-transform track reconstruction: hits -> features (and tracks) CSV",
    .usage = "sdhcal reco --input=F[,F...] --features=OUT.csv [--tracks=OUT.csv] [--threads=N]\n"
             "  [--simd=auto|plain|sse2|avx512]\n"
             "  [--flagfile=configs/hough_paper.flags]",
    .flags = Flags({{"input", "features", "tracks", "mask", "batch_events", "max_event_hits", "threads", "shard",
                     "simd", "logbook_energy", "logbook_particle"},
                    kHitReaderFlags, kGeometryFlags, RecoFlagNames(), kProgressFlags}),
    .run =
        [] {
          const ProgressOptions progress = ProgressOptionsFromFlags();
          Reco(RecoOptionsFromFlags(), progress);
          return 0;
        },
    .order = 30,
});

}  // namespace sdhcal::tools
