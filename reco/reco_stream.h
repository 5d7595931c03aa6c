// Streams events from any mix of hit files through ReconstructEvent on several threads, and
// hands the results back in input order on the calling thread. Memory is bounded by one
// batch of events; results do not depend on the number of threads.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "reco/event.h"
#include "reco/geometry.h"
#include "reco/io/hit_io.h"
#include "reco/reconstruct_event.h"

namespace sdhcal {

/// Settings of the stream (not of the algorithm).
struct RecoStreamConfig {
  int threads = 1;          ///< worker threads (>= 1)
  size_t batch_events = 512;  ///< events read before each parallel step
  /// Events with more hits are skipped and counted (0 = no cap). A cap protects a run from
  /// a single pathological event (hot channels, 10^5-hit noise bursts).
  size_t max_hits_per_event = 0;
  HitReaderOptions reader;  ///< e.g. the LCIO collection name
};

/// What the stream did: read = reconstructed + skipped.
struct RecoStreamStats {
  uint64_t files = 0;
  uint64_t events_read = 0;
  uint64_t events_reconstructed = 0;
  uint64_t events_skipped_too_many_hits = 0;
  uint64_t hits = 0;
  uint64_t tracks = 0;
};

/// One reconstructed event as seen by the consumer.
struct ReconstructedEvent {
  size_t file_index;             ///< index into the input list
  const RunMetadata* metadata;   ///< the file's run metadata
  const Event* event;
  const EventReco* reco;
};

/// Reads `inputs` in order, reconstructs every event with `config`, and calls `consume`
/// for each, in input order, on the calling thread. Skipped events are not passed on.
/// `on_file` (optional) is called when a file is opened, before its first event.
/// Throws InputError from the readers (events consumed before the error stay consumed).
RecoStreamStats ReconstructFiles(
    const std::vector<std::string>& inputs, const Geometry& geometry, const RecoConfig& config,
    const RecoStreamConfig& stream, const std::function<void(const ReconstructedEvent&)>& consume,
    const std::function<void(size_t file_index, const HitReader&)>& on_file = nullptr);

}  // namespace sdhcal
