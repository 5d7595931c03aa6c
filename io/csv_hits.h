// Hits CSV (SPEC §7): "# key=value" metadata lines, a header
// event,i,j,k,threshold[,segment][,time_ns], then one row per hit, events contiguous and in
// increasing event order; time_ns, the event's time, is the same on every row of an event.
#pragma once

#include <memory>
#include <string>

#include "io/hit_io.h"

namespace sdhcal {

/// Streams a hits CSV with strict validation (see docs/FORMAT.md for every rule).
std::unique_ptr<HitReader> OpenCsvHitReader(const std::string& path, const Geometry& geometry,
                                            OutOfGeometry policy = OutOfGeometry::kError);

/// Writes a hits CSV atomically (temporary file renamed on Close()).
std::unique_ptr<HitWriter> CreateCsvHitWriter(const std::string& path,
                                              const RunMetadata& metadata, bool with_segment,
                                              bool with_time = false);

/// Longest accepted CSV line in bytes; longer lines are an error, which bounds memory.
inline constexpr size_t kMaxCsvLineBytes = 64 * 1024;

}  // namespace sdhcal
