// Hits HDF5 (SPEC §7): columnar, chunked datasets /hits/{i,j,k,threshold} (uint8),
// optional /hits/segment (int32), /events/event (uint64), /events/first_hit (uint64,
// n_events + 1 offsets), optional /events/time_ns (int64, the event time); root attributes
// format="sdhcal-hits", version, run metadata.
#pragma once

#include <memory>
#include <string>

#include "io/hit_io.h"

namespace sdhcal {

/// Reads an sdhcal-hits HDF5 file in event batches of at most kHdf5BatchHits hits (one larger
/// event is read alone), so memory stays bounded whatever the file size.
std::unique_ptr<HitReader> OpenHdf5HitReader(const std::string& path, const Geometry& geometry,
                                             OutOfGeometry policy = OutOfGeometry::kError);

/// Writes an sdhcal-hits HDF5 file atomically (temporary file renamed on Close()).
std::unique_ptr<HitWriter> CreateHdf5HitWriter(const std::string& path,
                                               const RunMetadata& metadata, bool with_segment,
                                               bool with_time = false);

inline constexpr size_t kHdf5BatchHits = 1 << 20;   ///< hits read per batch (upper bound)
inline constexpr size_t kHdf5BatchEvents = 1 << 14; ///< events read per batch (upper bound)
inline constexpr int kHdf5FormatVersion = 1;

}  // namespace sdhcal
