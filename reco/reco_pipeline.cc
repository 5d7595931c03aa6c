#include "reco/reco_pipeline.h"

#include <algorithm>
#include <memory>

#include "reco/parallel.h"

namespace sdhcal {

size_t RunRecoPipeline(const std::vector<std::string>& inputs, const Geometry& geometry,
                       const RecoConfig& config, const RecoPipelineOptions& options,
                       const RecoPipelineCallbacks& callbacks) {
  const int threads = std::max(1, options.threads);
  const size_t batch = std::max<size_t>(1, options.batch_events);
  std::vector<RecoScratch> scratch(threads);
  std::vector<EventReco> reco(threads);
  std::vector<Event> events(batch);
  size_t total = 0;
  for (const std::string& path : inputs) {
    std::unique_ptr<HitReader> reader = OpenHitReader(path, geometry, options.reader);
    if (callbacks.on_file) callbacks.on_file(*reader);
    bool more = true;
    while (more) {
      size_t n = 0;
      while (n < batch && (more = reader->Next(&events[n]))) ++n;
      ParallelFor(n, threads, [&](size_t i, int worker) {
        ReconstructEvent(events[i], geometry, config, &scratch[worker], &reco[worker]);
        if (callbacks.analyse) callbacks.analyse(i, events[i], reco[worker]);
      });
      for (size_t i = 0; i < n; ++i) {
        if (callbacks.commit) callbacks.commit(i, events[i]);
      }
      total += n;
    }
  }
  return total;
}

}  // namespace sdhcal
