#include "reco/reco_stream.h"

#include <algorithm>
#include <memory>

#include "reco/parallel.h"

namespace sdhcal {

RecoStreamStats ReconstructFiles(
    const std::vector<std::string>& inputs, const Geometry& geometry, const RecoConfig& config,
    const RecoStreamConfig& stream, const std::function<void(const ReconstructedEvent&)>& consume,
    const std::function<void(size_t, const HitReader&)>& on_file) {
  ValidateRecoConfig(config, geometry);
  RecoStreamStats stats;
  const int threads = std::max(1, stream.threads);
  const size_t batch = std::max<size_t>(1, stream.batch_events);
  std::vector<RecoScratch> scratch(threads);
  std::vector<Event> events(batch);
  std::vector<EventReco> recos(batch);
  std::vector<uint8_t> skip(batch);
  for (size_t f = 0; f < inputs.size(); ++f) {
    auto reader = OpenHitReader(inputs[f], geometry, stream.reader);
    ++stats.files;
    if (on_file) on_file(f, *reader);
    const RunMetadata& metadata = reader->metadata();
    bool more = true;
    while (more) {
      size_t n = 0;
      while (n < batch && (more = reader->Next(&events[n]))) ++n;
      if (n == 0) break;
      for (size_t e = 0; e < n; ++e) {
        skip[e] = stream.max_hits_per_event > 0 &&
                  events[e].hits.size() > stream.max_hits_per_event;
      }
      ParallelFor(n, threads, [&](size_t e, int worker) {
        if (!skip[e]) ReconstructEvent(events[e], geometry, config, &scratch[worker], &recos[e]);
      });
      for (size_t e = 0; e < n; ++e) {
        ++stats.events_read;
        stats.hits += events[e].hits.size();
        if (skip[e]) {
          ++stats.events_skipped_too_many_hits;
          continue;
        }
        ++stats.events_reconstructed;
        stats.tracks += recos[e].tracks.size();
        consume(ReconstructedEvent{f, &metadata, &events[e], &recos[e]});
      }
    }
  }
  return stats;
}

}  // namespace sdhcal
