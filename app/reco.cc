// `sdhcal reco`'s run (app/steps.h): the pipeline's callbacks, the writers and the per-slot
// results of a batch committed in file order, the counts and the summary.
#include <glog/logging.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/inputs.h"
#include "app/progress.h"
#include "app/steps.h"
#include "core/event_numbers.h"
#include "core/features.h"
#include "core/parallel.h"
#include "io/features_csv.h"
#include "io/input_error.h"
#include "io/tracks_csv.h"
#include "reco/kernels/simd_level.h"
#include "reco/reco_pipeline.h"
#include "reco/spill_clock.h"
#include "reco/track_record.h"

namespace sdhcal::app {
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

std::vector<std::string> SpillColumns(bool with_time) {
  if (!with_time) return {};
  return {kSpillColumn, kTimeInSpillColumn};
}

// Events of one input file, for the summary.
struct FileCount {
  std::string path;
  uint64_t read = 0, skipped = 0;
};

constexpr uint64_t kSkipsListed = 10;  // skipped events listed one by one on stderr

// One run of the pipeline: the writers, the per-slot results of a batch, the counts.
class RecoRun {
 public:
  // `total`: the events to read when known cheaply, else 0 (CheapEventTotal).
  RecoRun(const RecoOptions& options, uint64_t total, const ProgressOptions& progress)
      : options_(options),
        features_(options.features),
        slot_features_(options.batch_events),
        slot_tracks_(options.batch_events),
        progress_("sdhcal reco", total, progress) {
    if (!options.tracks.empty()) tracks_.emplace(options.tracks);
  }

  // Runs every input; returns the events read.
  size_t Run(const RecoPipelineOptions& pipeline) {
    const size_t total = RunRecoPipeline(options_.inputs, options_.geometry, options_.config,
                                         pipeline, Callbacks());
    CheckLastFile();
    // Every event read is either reconstructed (one features row) or skipped with a reason.
    if (n_events_ + n_skipped_ != total) {
      throw std::logic_error("reco lost events: " + std::to_string(total) + " read, " +
                             std::to_string(n_events_) + " reconstructed, " +
                             std::to_string(n_skipped_) + " skipped");
    }
    features_.Close();
    if (tracks_) tracks_->Close();
    progress_.Finish();
    return total;
  }

  void PrintSummary(size_t total, int threads) const;

 private:
  // A file without a single event is refused: it is almost always a truncated transfer. A
  // shard may hold no event of a file, or none at all (more shards than events): an empty
  // shard is valid and writes header-only outputs (issue 35); the files were counted, and
  // an empty one refused, by CountEvents.
  void CheckLastFile() const {
    if (options_.shard.whole() && !files_.empty() && files_.back().read == 0) {
      throw InputError(files_.back().path + ": no events (header only, or a truncated file?)");
    }
  }
  RecoPipelineCallbacks Callbacks();
  void OnFile(const HitReader& reader);
  void Skip(const Event& event);
  void Commit(size_t slot, const Event& event);
  void CheckUnique(const Event& event);

  const RecoOptions& options_;
  // The features file has the spill columns when the inputs carry event times: known when
  // the first input is open (an input is read once: it may be a pipe), before any row.
  FeaturesWriter features_;
  bool first_file_ = true;
  bool with_time_ = false;
  SpillClock clock_;  // of the current file
  std::optional<TracksWriter> tracks_;
  std::vector<EventFeatures> slot_features_;
  std::vector<std::vector<TrackRecord>> slot_tracks_;
  std::string particle_;
  double energy_gev_ = 0;
  uint64_t n_events_ = 0, n_tracks_ = 0, n_skipped_ = 0;
  std::vector<FileCount> files_;
  EventNumbers numbers_;
  Progress progress_;
};

void RecoRun::CheckUnique(const Event& event) {
  const int file = static_cast<int>(files_.size()) - 1;
  const int first = numbers_.Add(event.run, event.event, file);
  if (first >= 0) {
    throw InputError(files_.back().path + ": event " + std::to_string(event.event) + " of run " +
                     std::to_string(event.run) + " is already in " + files_[first].path +
                     " (an event may be read once: its features would be counted twice)");
  }
}

void RecoRun::OnFile(const HitReader& reader) {
  CheckLastFile();
  VLOG(1) << "sdhcal reco: reading " << reader.path();
  files_.push_back({reader.path()});
  clock_.Reset();  // spills are counted from 0 in each file
  if (first_file_) {
    first_file_ = false;
    with_time_ = reader.has_time();
    features_.SetExtraColumns(SpillColumns(with_time_));
    if (with_time_ && !options_.shard.whole()) {
      LOG(WARNING) << "sdhcal reco: --shard=" << options_.shard.ToString()
                   << ": the spill in progress at the shard's first event is timed from that "
                      "event (time_in_spill_s of a whole run needs the spill's first event)";
    }
  } else if (reader.has_time() != with_time_) {
    throw InputError(reader.path() + ": " + (with_time_ ? "carries no" : "carries") +
                     " event times, the first input " + (with_time_ ? "does" : "does not") +
                     ": the features file has the spill columns for all inputs or none");
  }
  particle_ = reader.metadata().particle();
  energy_gev_ = BeamEnergy(reader);
  // The logbook fills in what the file does not record, and must agree with what it does.
  if (options_.logbook_energy_gev > 0) {
    if (energy_gev_ > 0 && energy_gev_ != options_.logbook_energy_gev) {
      throw InputError(reader.path() + ": run metadata: energy_gev=" + FormatDouble(energy_gev_) +
                       " differs from --logbook_energy=" +
                       FormatDouble(options_.logbook_energy_gev));
    }
    energy_gev_ = options_.logbook_energy_gev;
  }
  if (!options_.logbook_particle.empty()) {
    if (!particle_.empty() && particle_ != options_.logbook_particle) {
      throw InputError(reader.path() + ": run metadata: particle=" + particle_ +
                       " differs from --logbook_particle=" + options_.logbook_particle);
    }
    particle_ = options_.logbook_particle;
  }
  if (particle_.find_first_of(",\n\r") != std::string::npos) {
    throw InputError(reader.path() + ": run metadata: particle '" + particle_ +
                     "' contains a separator");
  }
}

void RecoRun::Skip(const Event& event) {
  CheckUnique(event);
  ++files_.back().read;
  ++files_.back().skipped;
  progress_.Update(n_events_ + ++n_skipped_);
  if (n_skipped_ <= kSkipsListed) {
    LOG(WARNING) << "sdhcal reco: " << files_.back().path << ": skipped event " << event.event
                 << ": " << event.hits.size()
                 << " hits > --max_event_hits=" << options_.max_event_hits;
  }
}

void RecoRun::Commit(size_t slot, const Event& event) {
  ++files_.back().read;
  if (with_time_) {  // in event order: a spill is known from the events before
    const SpillPosition p = clock_.Next(*event.time_ns);
    slot_features_[slot].extra = {static_cast<double>(p.spill), p.time_in_spill_s};
  }
  features_.Write(slot_features_[slot]);
  n_tracks_ += slot_features_[slot].ntracks;
  if (tracks_) {
    for (const TrackRecord& r : slot_tracks_[slot]) tracks_->Write(r);
  }
  progress_.Update(++n_events_ + n_skipped_);
}

RecoPipelineCallbacks RecoRun::Callbacks() {
  RecoPipelineCallbacks callbacks;
  callbacks.on_file = [this](const HitReader& reader) { OnFile(reader); };
  callbacks.on_file_done = [this](const HitReader& reader) {
    ReportOutOfGeometry("reco", reader, options_.reader.out_of_geometry);
  };
  callbacks.analyse = [this](size_t slot, const Event& event, const EventReco& reco) {
    EventFeatures& f = slot_features_[slot];
    f = reco.features;
    f.particle = particle_;
    f.energy_gev = energy_gev_;
    std::vector<TrackRecord>& rows = slot_tracks_[slot];
    rows.clear();
    if (!tracks_) return;
    for (size_t t = 0; t < reco.tracks.size(); ++t) {
      rows.push_back(MakeTrackRecord(event.run, event.event, static_cast<int>(t), reco.tracks[t]));
    }
  };
  callbacks.skip = [this](const Event& event, SkipReason) { Skip(event); };
  callbacks.commit = [this](size_t slot, const Event& event) {
    CheckUnique(event);
    Commit(slot, event);
  };
  return callbacks;
}

void RecoRun::PrintSummary(size_t total, int threads) const {
  const double elapsed = progress_.Seconds();
  if (n_skipped_ > kSkipsListed) {
    LOG(WARNING) << "sdhcal reco: ... " << n_skipped_ - kSkipsListed
                 << " more skipped events not listed";
  }
  if (files_.size() > 1) {
    for (const FileCount& f : files_) {
      std::printf("  %s: %llu events read, %llu reconstructed, %llu skipped\n", f.path.c_str(),
                  static_cast<unsigned long long>(f.read),
                  static_cast<unsigned long long>(f.read - f.skipped),
                  static_cast<unsigned long long>(f.skipped));
    }
  }
  const std::string why =
      options_.max_event_hits > 0
          ? " (more than --max_event_hits=" + std::to_string(options_.max_event_hits) + " hits)"
          : "";
  std::printf("sdhcal reco: %zu events read = %llu reconstructed + %llu skipped%s; "
              "%llu tracks (%.3f tracks/event), %.0f events/s (%.2f s, %d threads)\n",
              total, static_cast<unsigned long long>(n_events_),
              static_cast<unsigned long long>(n_skipped_), why.c_str(),
              static_cast<unsigned long long>(n_tracks_),
              n_events_ ? static_cast<double>(n_tracks_) / n_events_ : 0.0,
              elapsed > 0 ? total / elapsed : 0.0, elapsed, threads);
}

}  // namespace

void Reco(const RecoOptions& options, const ProgressOptions& progress) {
  if (options.inputs.empty()) throw std::invalid_argument("--input lists no file");
  if (options.batch_events < 1) throw std::invalid_argument("--batch_events must be >= 1");
  if (options.max_event_hits < 0) throw std::invalid_argument("--max_event_hits must be >= 0");
  if (!(options.logbook_energy_gev >= 0 && options.logbook_energy_gev <= 10000)) {
    throw std::invalid_argument("--logbook_energy must be in [0, 10000] GeV (0: from the files), got " +
                                FormatDouble(options.logbook_energy_gev));
  }
  if (options.logbook_particle.find_first_of(",\n\r") != std::string::npos) {
    throw std::invalid_argument("--logbook_particle must not contain a separator");
  }
  for (const std::string& in : options.inputs) {
    if (in == options.features || in == options.tracks) {
      throw std::invalid_argument("input '" + in + "' is also an output");
    }
  }
  options.geometry.Validate();
  options.config.Validate(options.geometry);
  SelectSimdLevel(ParseSimdLevel(options.simd));
  RecoPipelineOptions pipeline;
  pipeline.threads = ResolveThreads(options.threads);
  pipeline.batch_events = static_cast<size_t>(options.batch_events);
  pipeline.reader = options.reader;
  pipeline.max_event_hits = static_cast<size_t>(options.max_event_hits);
  pipeline.shard = options.shard;
  RecoRun run(options,
              CheapEventTotal(options.inputs, options.geometry, options.reader, options.shard),
              progress);
  const size_t total = run.Run(pipeline);
  run.PrintSummary(total, pipeline.threads);
}

}  // namespace sdhcal::app
