// Streaming hit readers and writers, chosen by file extension (.csv, .h5; SPEC §7).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/event.h"
#include "core/geometry.h"
#include "io/raw_options.h"

namespace sdhcal {

/// What a reader does with a hit on a pad outside the geometry (i, j, k beyond the pad
/// matrix or the layers), e.g. the slightly wider simulated layers of some Geant4 files.
enum class OutOfGeometry {
  kError,  ///< the file is refused with an error naming the hit and the flag
  kDrop,   ///< the hit is skipped and counted (HitReader::dropped_out_of_geometry)
};

/// Parses "error" or "drop"; throws std::invalid_argument naming --out_of_geometry otherwise.
OutOfGeometry ParseOutOfGeometry(const std::string& text);
/// "error" or "drop".
const char* OutOfGeometryName(OutOfGeometry policy);

/// A stream of events from one file. Never holds the whole file in memory.
class HitReader {
 public:
  virtual ~HitReader() = default;
  /// Run metadata read from the file header (available right after opening).
  virtual const RunMetadata& metadata() const = 0;
  /// True when the file carries the per-hit truth `segment`.
  virtual bool has_segment() const = 0;
  /// True when the file carries the per-event absolute time (Event::time_ns); every event
  /// read then has it set.
  virtual bool has_time() const { return false; }
  /// Reads the next event into *event (reusing its storage). Returns false at the end.
  /// Throws InputError naming the file and location on malformed input.
  virtual bool Next(Event* event) = 0;
  /// The number of events in the file when the format records it (HDF5's event index), so
  /// that counting needs no reading; otherwise nullopt.
  virtual std::optional<uint64_t> KnownEventCount() const { return std::nullopt; }
  const std::string& path() const { return path_; }
  /// Hits skipped so far because their pad lies outside the geometry (OutOfGeometry::kDrop).
  uint64_t dropped_out_of_geometry() const { return dropped_; }
  /// The reader of the file itself (this one, or the one a mask wraps), e.g. for the counts
  /// of a RawHitReader.
  virtual const HitReader& source() const { return *this; }
  /// Hits dropped so far because their pad or ASIC is masked (HitReaderOptions::mask).
  uint64_t masked_hits() const { return masked_; }

 protected:
  HitReader(std::string path, OutOfGeometry policy)
      : path_(std::move(path)), out_of_geometry_(policy) {}
  /// For a hit outside the geometry: under kDrop counts it and returns true (skip it);
  /// under kError returns false, and the reader throws its error with kOutOfGeometryHint.
  bool DropOutOfGeometry() {
    if (out_of_geometry_ != OutOfGeometry::kDrop) return false;
    ++dropped_;
    return true;
  }
  /// Appended to a reader's out-of-geometry error, so the message names the way out.
  static constexpr const char* kOutOfGeometryHint =
      " (--out_of_geometry=drop skips and counts such hits)";
  std::string path_;
  OutOfGeometry out_of_geometry_;
  uint64_t dropped_ = 0;
  uint64_t masked_ = 0;
};

/// Writes events to a temporary file; Close() renames it into place. Destroying a writer
/// that was not closed deletes the temporary file, so failures leave nothing behind.
class HitWriter {
 public:
  virtual ~HitWriter() = default;
  /// Appends one event. Event numbers must increase. Throws OutputError on I/O failure.
  virtual void Write(const Event& event) = 0;
  /// Finishes the file and renames it onto its final path.
  virtual void Close() = 0;
};

/// Options shared by the readers.
struct HitReaderOptions {
  std::string lcio_collection = "SDHCAL_HIT";  ///< collection read from .slcio files
  OutOfGeometry out_of_geometry = OutOfGeometry::kError;  ///< hits on pads outside the geometry
  RawOptions raw;  ///< raw DAQ readouts: .slcio inputs are read as such when raw.geometry is set
  /// Mask CSV (--mask, io/hit_mask.h): hits on its pads and ASICs are dropped and counted;
  /// "" = none.
  std::string mask;
};

/// Reads every event of `path` once and returns the number of hits outside the geometry
/// (0 under kError, which throws at the first one instead). Lets a command record the count
/// in an output header that is written before the events. The file is forgotten as an input
/// afterwards (ForgetInput), so the caller may open it again to read it.
uint64_t CountOutOfGeometry(const std::string& path, const Geometry& geometry,
                            const HitReaderOptions& options);

/// Opens `path` by extension (.csv, .h5, .slcio; an .slcio file is read as raw DAQ readouts
/// when options.raw.geometry is set, io/raw_hits.h). Validates indices against `geometry`.
/// Throws InputError for a missing file, unknown extension or bad header.
std::unique_ptr<HitReader> OpenHitReader(const std::string& path, const Geometry& geometry,
                                         const HitReaderOptions& options = {});

/// The number of events of each file (HDF5 from its index, the other formats by reading
/// them, which also checks them). Throws InputError for a file without events and, through
/// the command's transaction, for a file given twice. Each file is closed again and, once all
/// are counted, forgotten as an input (ForgetInput), so the pass that then reads it registers
/// it as usual.
std::vector<uint64_t> CountEvents(const std::vector<std::string>& paths, const Geometry& geometry,
                                  const HitReaderOptions& options = {});

/// Creates a writer for `path` by extension (.csv, .h5, .slcio). `with_segment` adds the truth
/// column; `with_time` the per-event time (docs/FORMAT.md, "Event time"), which every event
/// written must then carry (OutputError otherwise); without it an event's time is not written.
/// The process's provenance (core/provenance.h), when set, is added to the metadata.
std::unique_ptr<HitWriter> CreateHitWriter(const std::string& path, const RunMetadata& metadata,
                                           bool with_segment, bool with_time = false);

/// True when `path` has an extension that OpenHitReader understands.
bool IsHitFile(const std::string& path);
/// True for an HDF5 hit file (.h5, .hdf5): its event index gives the event count without
/// reading the events (HitReader::KnownEventCount).
bool IsHdf5HitFile(const std::string& path);

}  // namespace sdhcal
