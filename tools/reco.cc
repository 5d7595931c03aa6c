// `sdhcal reco`: Hough-transform reconstruction of hit files into the features CSV and,
// optionally, the tracks CSV (SPEC §3, §7). Parallel over events; output independent of
// --threads.
#include <gflags/gflags.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/features.h"
#include "io/input_error.h"
#include "io/features_csv.h"
#include "io/tracks_csv.h"
#include "reco/track_record.h"
#include "core/parallel.h"
#include "reco/reco_pipeline.h"
#include "tools/command.h"
#include "tools/common_flags.h"
#include "tools/reco_flags.h"

DEFINE_string(tracks, "", "Optional tracks CSV (one row per track, SPEC §7)");
DEFINE_int64(max_event_hits, 0,
             "Skip (do not reconstruct) events with more hits than this; each skipped event is "
             "counted in the summary (0 = no cap)");

namespace sdhcal::tools {
namespace {

// The beam energy of a file's metadata (0 when absent); a value that is not a finite
// number >= 0 is an error naming the file.
double BeamEnergy(const HitReader& reader) {
  double e = 0;
  try {
    e = reader.metadata().energy_gev();
  } catch (const std::exception& error) {
    throw InputError(reader.path() + ": run metadata: " + error.what());
  }
  if (!std::isfinite(e) || e < 0) {
    throw InputError(reader.path() + ": run metadata: energy_gev=" +
                     reader.metadata().Get("energy_gev") + " is not a finite energy >= 0");
  }
  return e;
}

// Events of one input file, for the summary.
struct FileCount {
  std::string path;
  uint64_t read = 0, skipped = 0;
};

constexpr uint64_t kSkipsListed = 10;  // skipped events listed one by one on stderr

int RunReco() {
  RequireFlag("input", FLAGS_input);
  RequireFlag("features", FLAGS_features);
  const std::vector<std::string> inputs = SplitList(FLAGS_input);
  if (inputs.empty()) throw std::invalid_argument("--input lists no file");
  if (FLAGS_batch_events < 1) throw std::invalid_argument("--batch_events must be >= 1");
  if (FLAGS_max_event_hits < 0) throw std::invalid_argument("--max_event_hits must be >= 0");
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
  options.reader = HitReaderOptionsFromFlags();
  options.max_event_hits = static_cast<size_t>(FLAGS_max_event_hits);

  FeaturesWriter features(FLAGS_features);
  std::optional<TracksWriter> tracks;
  if (!FLAGS_tracks.empty()) tracks.emplace(FLAGS_tracks);

  // Per-slot results of one batch, written in order by commit.
  std::vector<EventFeatures> slot_features(options.batch_events);
  std::vector<std::vector<TrackRecord>> slot_tracks(options.batch_events);
  std::string particle;
  double energy_gev = 0;
  uint64_t n_events = 0, n_tracks = 0, n_skipped = 0;
  std::vector<FileCount> files;
  // A file without a single event is refused: it is almost always a truncated transfer.
  const auto check_last_file = [&] {
    if (!files.empty() && files.back().read == 0) {
      throw InputError(files.back().path + ": no events (header only, or a truncated file?)");
    }
  };
  const bool progress = isatty(STDERR_FILENO);
  const auto start = std::chrono::steady_clock::now();
  auto seconds = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };

  RecoPipelineCallbacks callbacks;
  callbacks.on_file = [&](const HitReader& reader) {
    check_last_file();
    files.push_back({reader.path()});
    particle = reader.metadata().particle();
    energy_gev = BeamEnergy(reader);
    if (particle.find_first_of(",\n\r") != std::string::npos) {
      throw InputError(reader.path() + ": run metadata: particle '" + particle +
                       "' contains a separator");
    }
  };
  callbacks.on_file_done = [&](const HitReader& reader) {
    ReportOutOfGeometry("reco", reader);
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
  callbacks.skip = [&](const Event& event, SkipReason) {
    ++files.back().read;
    ++files.back().skipped;
    if (++n_skipped <= kSkipsListed) {
      std::fprintf(stderr, "sdhcal reco: %s: skipped event %llu: %zu hits > --max_event_hits=%lld\n",
                   files.back().path.c_str(), static_cast<unsigned long long>(event.event),
                   event.hits.size(), static_cast<long long>(FLAGS_max_event_hits));
    }
  };
  callbacks.commit = [&](size_t slot, const Event&) {
    ++files.back().read;
    features.Write(slot_features[slot]);
    n_tracks += slot_features[slot].ntracks;
    if (tracks) {
      for (const TrackRecord& r : slot_tracks[slot]) tracks->Write(r);
    }
    if (++n_events % 10000 == 0 && progress) {
      std::fprintf(stderr, "\rsdhcal reco: %llu events, %.0f events/s",
                   static_cast<unsigned long long>(n_events), n_events / seconds());
    }
  };
  n_events = 0;
  const size_t total = RunRecoPipeline(inputs, geometry, config, options, callbacks);
  check_last_file();
  // Every event read is either reconstructed (one features row) or skipped with a reason.
  if (n_events + n_skipped != total) {
    throw std::logic_error("reco lost events: " + std::to_string(total) + " read, " +
                           std::to_string(n_events) + " reconstructed, " +
                           std::to_string(n_skipped) + " skipped");
  }
  features.Close();
  if (tracks) tracks->Close();
  const double elapsed = seconds();
  if (progress) std::fprintf(stderr, "\r\033[K");
  if (n_skipped > kSkipsListed) {
    std::fprintf(stderr, "sdhcal reco: ... %llu more skipped events not listed\n",
                 static_cast<unsigned long long>(n_skipped - kSkipsListed));
  }
  if (files.size() > 1) {
    for (const FileCount& f : files) {
      std::printf("  %s: %llu events read, %llu reconstructed, %llu skipped\n", f.path.c_str(),
                  static_cast<unsigned long long>(f.read),
                  static_cast<unsigned long long>(f.read - f.skipped),
                  static_cast<unsigned long long>(f.skipped));
    }
  }
  const std::string why =
      FLAGS_max_event_hits > 0
          ? " (more than --max_event_hits=" + std::to_string(FLAGS_max_event_hits) + " hits)"
          : "";
  std::printf("sdhcal reco: %zu events read = %llu reconstructed + %llu skipped%s; "
              "%llu tracks (%.3f tracks/event), %.0f events/s (%.2f s, %d threads)\n",
              total, static_cast<unsigned long long>(n_events),
              static_cast<unsigned long long>(n_skipped), why.c_str(),
              static_cast<unsigned long long>(n_tracks),
              n_events ? static_cast<double>(n_tracks) / n_events : 0.0,
              elapsed > 0 ? total / elapsed : 0.0, elapsed, options.threads);
  return 0;
}

}  // namespace

SDHCAL_REGISTER_COMMAND(Command{
    .name = "reco",
    .summary = "Hough-transform track reconstruction: hits -> features (and tracks) CSV",
    .usage = "sdhcal reco --input=F[,F...] --features=OUT.csv [--tracks=OUT.csv] [--threads=N]\n"
             "  [--flagfile=configs/hough_paper.flags]",
    .flags = Flags({{"input", "features", "tracks", "batch_events", "max_event_hits", "threads",
},
                    kHitReaderFlags, kGeometryFlags, RecoFlagNames()}),
    .run = RunReco,
    .order = 30,
});

}  // namespace sdhcal::tools
