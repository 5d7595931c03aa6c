#include "reco/reco_pipeline.h"

#include <algorithm>
#include <cstdint>
#include <memory>
#include <tuple>

#include "core/parallel.h"

namespace sdhcal {

size_t RunRecoPipeline(const std::vector<std::string>& inputs, const Geometry& geometry,
                       const RecoConfig& config, const RecoPipelineOptions& options,
                       const RecoPipelineCallbacks& callbacks) {
  // An event slot that once held a larger event gives its memory back after the batch.
  constexpr size_t kRetainHits = size_t{1} << 14;
  const int threads = std::max(1, options.threads);
  const size_t batch = std::max<size_t>(1, options.batch_events);
  const size_t cap = options.max_event_hits;
  std::vector<RecoScratch> scratch(threads);
  std::vector<EventReco> reco(threads);
  std::vector<Event> events(batch);
  // The shard's range of events over all inputs, [first, last); the whole input by default.
  uint64_t first = 0, last = UINT64_MAX;
  std::vector<uint64_t> counts;
  if (!options.shard.whole()) {
    counts = CountEvents(inputs, geometry, options.reader);
    uint64_t all = 0;
    for (const uint64_t c : counts) all += c;
    std::tie(first, last) = options.shard.Range(all);
  }
  size_t total = 0;
  uint64_t file_start = 0;  // index of the file's first event over all inputs
  for (size_t f = 0; f < inputs.size(); ++f) {
    const std::string& path = inputs[f];
    uint64_t next = file_start;  // index of the next event to read
    if (!counts.empty()) {
      file_start += counts[f];
      if (file_start <= first || next >= last) continue;  // no event of the shard here
    }
    std::unique_ptr<HitReader> reader = OpenHitReader(path, geometry, options.reader);
    if (callbacks.on_file) callbacks.on_file(*reader);
    for (; next < first && reader->Next(&events[0]); ++next) {
    }
    bool more = true;
    while (more) {
      size_t n = 0, hits = 0;
      while (n < batch && hits < options.batch_hits && next < last &&
             (more = reader->Next(&events[n]))) {
        hits += events[n].hits.size();
        ++n;
        ++next;
      }
      if (next >= last) more = false;
      const auto skipped = [&](size_t i) { return cap > 0 && events[i].hits.size() > cap; };
      ParallelFor(n, threads, [&](size_t i, int worker) {
        if (skipped(i)) return;
        ReconstructEvent(events[i], geometry, config, &scratch[worker], &reco[worker]);
        if (callbacks.analyse) callbacks.analyse(i, events[i], reco[worker]);
      });
      for (size_t i = 0; i < n; ++i) {
        if (skipped(i)) {
          if (callbacks.skip) callbacks.skip(events[i], SkipReason::kTooManyHits);
        } else if (callbacks.commit) {
          callbacks.commit(i, events[i]);
        }
        if (events[i].hits.capacity() > kRetainHits) std::vector<Hit>().swap(events[i].hits);
      }
      total += n;
    }
    if (callbacks.on_file_done) callbacks.on_file_done(*reader);
  }
  return total;
}

}  // namespace sdhcal
