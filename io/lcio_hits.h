// Hits in LCIO .slcio files (SPEC §7, docs/FORMAT.md): CalorimeterHit collections in the SDHCAL
// convention, read and written with our own SIO code (LCIO itself is not needed).
#pragma once

#include <memory>
#include <string>

#include "io/hit_io.h"

namespace sdhcal {

/// Streams the CalorimeterHit collection `collection` of an .slcio file, one event per
/// LCEventHeader + LCEvent record pair. Pads come from the collection's CellIDEncoding
/// (default lcio::kSdhcalCellIdEncoding; I, J, K are 1-based in the file), the threshold from
/// the energy (1, 2 or 3). Run and event numbers come from the event header, metadata from the
/// first run header (run number and its parameters). Other collections and record types are
/// skipped. Errors name the file, the record index and its byte offset.
std::unique_ptr<HitReader> OpenLcioHitReader(const std::string& path, const Geometry& geometry,
                                             const std::string& collection,
                                             OutOfGeometry policy = OutOfGeometry::kError);

/// Writes an .slcio file atomically: an LCRunHeader record (run number, metadata as string
/// parameters), then per event an LCEventHeader and an LCEvent record holding one
/// CalorimeterHit collection named `collection` (zlib-compressed), and at the end the
/// uncompressed LCIOIndex and LCIORandomAccess records. With `with_segment` the truth segment
/// is stored in each hit's type word; with `with_time` the event time in the event header's
/// timeStamp (ns), and kLcioTimeParameter=1 in the run header says so.
std::unique_ptr<HitWriter> CreateLcioHitWriter(const std::string& path,
                                               const RunMetadata& metadata, bool with_segment,
                                               bool with_time = false,
                                               const std::string& collection = "SDHCAL_HIT");

/// LCIO version written in the block headers (2.13: readable by LCIO 2.x old and new).
inline constexpr uint32_t kLcioWriteVersion = 2u << 16 | 13u;
/// Run-header string parameter written by our writer: "1" when each hit's type word holds
/// the truth segment, "0" otherwise. Its presence also marks a file whose string parameters
/// are exactly our run metadata (the reader then adds nothing).
inline constexpr const char* kLcioSegmentParameter = "SDHCAL_SEGMENT_IN_TYPE";
/// Run-header string parameter written by our writer when the event headers' timeStamp holds
/// the event time (Event::time_ns): "1". Absent otherwise (other files' timeStamps are a
/// wall clock, not our trigger time, and are not read as one).
inline constexpr const char* kLcioTimeParameter = "SDHCAL_TIME_IN_TIMESTAMP";

}  // namespace sdhcal
