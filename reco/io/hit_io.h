// Streaming hit readers and writers, chosen by file extension (.csv, .h5; SPEC §7).
#pragma once

#include <memory>
#include <string>

#include "reco/event.h"
#include "reco/geometry.h"

namespace sdhcal {

/// A stream of events from one file. Never holds the whole file in memory.
class HitReader {
 public:
  virtual ~HitReader() = default;
  /// Run metadata read from the file header (available right after opening).
  virtual const RunMetadata& metadata() const = 0;
  /// True when the file carries the per-hit truth `segment`.
  virtual bool has_segment() const = 0;
  /// Reads the next event into *event (reusing its storage). Returns false at the end.
  /// Throws InputError naming the file and location on malformed input.
  virtual bool Next(Event* event) = 0;
  const std::string& path() const { return path_; }

 protected:
  explicit HitReader(std::string path) : path_(std::move(path)) {}
  std::string path_;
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
};

/// Opens `path` by extension (.csv, .h5). Validates indices against `geometry`.
/// Throws InputError for a missing file, unknown extension or bad header.
std::unique_ptr<HitReader> OpenHitReader(const std::string& path, const Geometry& geometry,
                                         const HitReaderOptions& options = {});

/// Creates a writer for `path` by extension (.csv, .h5). `with_segment` adds the truth column.
std::unique_ptr<HitWriter> CreateHitWriter(const std::string& path, const RunMetadata& metadata,
                                           bool with_segment);

/// True when `path` has an extension that OpenHitReader understands.
bool IsHitFile(const std::string& path);

}  // namespace sdhcal
