// `sdhcal reco`: Hough-transform reconstruction of hit files into the features CSV and,
// optionally, the tracks CSV (SPEC §3, §7). Parallel over events; output independent of
// --threads.
#include <gflags/gflags.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "reco/features.h"
#include "reco/io/features_csv.h"
#include "reco/io/tracks_csv.h"
#include "reco/parallel.h"
#include "reco/reco_pipeline.h"
#include "tools/command.h"
#include "tools/common_flags.h"
#include "tools/reco_flags.h"

DECLARE_string(input);  // defined in convert.cc
DEFINE_string(features, "", "Features CSV (one row per event, SPEC §7)");
DEFINE_string(tracks, "", "Optional tracks CSV (one row per track, SPEC §7)");
DEFINE_int32(batch_events, 2048, "Events held in memory and reconstructed per batch");

namespace sdhcal::tools {
namespace {

int RunReco() {
  RequireFlag("input", FLAGS_input);
  RequireFlag("features", FLAGS_features);
  const std::vector<std::string> inputs = SplitList(FLAGS_input);
  if (inputs.empty()) throw std::invalid_argument("--input lists no file");
  if (FLAGS_batch_events < 1) throw std::invalid_argument("--batch_events must be >= 1");
  for (const std::string& in : inputs) {
    if (in == FLAGS_features || in == FLAGS_tracks) {
      throw std::invalid_argument("input '" + in + "' is also an output");
    }
  }
  const Geometry geometry = GeometryFromFlags();
  const RecoConfig config = RecoConfigFromFlags();
  ValidateRecoConfig(config, geometry);
  RecoPipelineOptions options;
  options.threads = ResolveThreads(FLAGS_threads);
  options.batch_events = static_cast<size_t>(FLAGS_batch_events);
  options.reader.lcio_collection = FLAGS_lcio_collection;

  FeaturesWriter features(FLAGS_features);
  std::optional<TracksWriter> tracks;
  if (!FLAGS_tracks.empty()) tracks.emplace(FLAGS_tracks);

  // Per-slot results of one batch, written in order by commit.
  std::vector<EventFeatures> slot_features(options.batch_events);
  std::vector<std::vector<TrackRecord>> slot_tracks(options.batch_events);
  std::string particle;
  double energy_gev = 0;
  uint64_t n_events = 0, n_tracks = 0;
  const bool progress = isatty(STDERR_FILENO);
  const auto start = std::chrono::steady_clock::now();
  auto seconds = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };

  RecoPipelineCallbacks callbacks;
  callbacks.on_file = [&](const HitReader& reader) {
    particle = reader.metadata().particle();
    energy_gev = reader.metadata().energy_gev();
  };
  callbacks.analyse = [&](size_t slot, const Event& event, const EventReco& reco) {
    EventFeatures& f = slot_features[slot];
    f = reco.features;
    f.particle = particle;
    f.energy_gev = energy_gev;
    std::vector<TrackRecord>& rows = slot_tracks[slot];
    rows.clear();
    if (!tracks) return;
    for (size_t t = 0; t < reco.tracks.size(); ++t) {
      rows.push_back(MakeTrackRecord(event.run, event.event, static_cast<int>(t), reco.tracks[t]));
    }
  };
  callbacks.commit = [&](size_t slot, const Event&) {
    features.Write(slot_features[slot]);
    n_tracks += slot_features[slot].ntracks;
    if (tracks) {
      for (const TrackRecord& r : slot_tracks[slot]) tracks->Write(r);
    }
    if (progress && ++n_events % 10000 == 0) {
      std::fprintf(stderr, "\rsdhcal reco: %llu events, %.0f events/s",
                   static_cast<unsigned long long>(n_events), n_events / seconds());
    }
  };
  n_events = 0;
  const size_t total = RunRecoPipeline(inputs, geometry, config, options, callbacks);
  features.Close();
  if (tracks) tracks->Close();
  const double elapsed = seconds();
  if (progress) std::fprintf(stderr, "\r\033[K");
  std::printf("sdhcal reco: %zu events, %llu tracks (%.3f tracks/event), %.0f events/s "
              "(%.2f s, %d threads)\n",
              total, static_cast<unsigned long long>(n_tracks),
              total ? static_cast<double>(n_tracks) / total : 0.0,
              elapsed > 0 ? total / elapsed : 0.0, elapsed, options.threads);
  return 0;
}

}  // namespace

SDHCAL_REGISTER_COMMAND(Command{
    .name = "reco",
    .summary = "Hough-transform track reconstruction: hits -> features (and tracks) CSV",
    .usage = "sdhcal reco --input=F[,F...] --features=OUT.csv [--tracks=OUT.csv] [--threads=N]\n"
             "  [--flagfile=configs/hough_paper.flags]",
    .flags = Flags({{"input", "features", "tracks", "batch_events", "threads", "lcio_collection"},
                    kGeometryFlags, RecoFlagNames()}),
    .run = RunReco,
    .order = 30,
});

}  // namespace sdhcal::tools
