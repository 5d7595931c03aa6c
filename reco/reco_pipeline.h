// Streams hit files through ReconstructEvent in batches, in parallel, with results handed
// back in file order: the engine of `sdhcal reco` and `sdhcal evaluate`.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "reco/geometry.h"
#include "reco/io/hit_io.h"
#include "reco/reco_config.h"
#include "reco/reconstruct_event.h"

namespace sdhcal {

struct RecoPipelineOptions {
  int threads = 1;               ///< worker threads (≥ 1)
  size_t batch_events = 2048;    ///< events read, then reconstructed, per batch (memory bound)
  HitReaderOptions reader;
};

/// Callbacks of RunRecoPipeline. `analyse` runs on worker threads and must only write the
/// caller's storage for `slot` (0 … batch_events − 1); `commit` then runs on the calling
/// thread for each event of the batch in file order. So outputs do not depend on threads.
struct RecoPipelineCallbacks {
  std::function<void(const HitReader& reader)> on_file;  ///< each file, after opening
  std::function<void(size_t slot, const Event& event, const EventReco& reco)> analyse;
  std::function<void(size_t slot, const Event& event)> commit;
};

/// Reads each file of `inputs` in turn (by extension) and reconstructs every event.
/// Memory holds one batch of events. Returns the number of events. Exceptions from the
/// readers (InputError) or callbacks propagate.
size_t RunRecoPipeline(const std::vector<std::string>& inputs, const Geometry& geometry,
                       const RecoConfig& config, const RecoPipelineOptions& options,
                       const RecoPipelineCallbacks& callbacks);

}  // namespace sdhcal
