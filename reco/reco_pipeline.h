// Streams hit files through ReconstructEvent in batches, in parallel, with results handed
// back in file order: the engine of `sdhcal reco` and `sdhcal evaluate`.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "core/geometry.h"
#include "core/shard.h"
#include "io/hit_io.h"
#include "reco/reco_config.h"
#include "reco/reconstruct_event.h"

namespace sdhcal {

struct RecoPipelineOptions {
  int threads = 1;               ///< worker threads (≥ 1)
  size_t batch_events = 2048;    ///< events read, then reconstructed, per batch (memory bound)
  /// A batch also ends once it holds this many hits (at least one event per batch), so
  /// memory stays bounded when events are large.
  size_t batch_hits = size_t{1} << 21;
  /// Events with more hits than this are not reconstructed but handed to `skip`
  /// (0 = no cap).
  size_t max_event_hits = 0;
  HitReaderOptions reader;
  /// Only this shard's events (core/shard.h): the inputs are counted first (CountEvents),
  /// files outside the shard's range are not opened, and the events before it are read and
  /// passed over.
  Shard shard;
};

/// Why an event was not reconstructed.
enum class SkipReason { kTooManyHits };

/// Callbacks of RunRecoPipeline. `analyse` runs on worker threads and must only write the
/// caller's storage for `slot` (0 … batch_events − 1); `commit` then runs on the calling
/// thread for each event of the batch in file order. So outputs do not depend on threads.
struct RecoPipelineCallbacks {
  std::function<void(const HitReader& reader)> on_file;  ///< each file, after opening
  /// Each file, after its last event was committed (e.g. for dropped_out_of_geometry()).
  std::function<void(const HitReader& reader)> on_file_done;
  std::function<void(size_t slot, const Event& event, const EventReco& reco)> analyse;
  std::function<void(size_t slot, const Event& event)> commit;
  /// Instead of analyse + commit for a skipped event, on the calling thread in file order.
  std::function<void(const Event& event, SkipReason reason)> skip;
};

/// Reads each file of `inputs` in turn (by extension) and reconstructs every event (of the
/// shard). Memory holds one batch of events. Returns the number of events handed to the
/// callbacks (committed plus skipped). Exceptions from the readers (InputError) or callbacks propagate.
size_t RunRecoPipeline(const std::vector<std::string>& inputs, const Geometry& geometry,
                       const RecoConfig& config, const RecoPipelineOptions& options,
                       const RecoPipelineCallbacks& callbacks);

}  // namespace sdhcal
