#include "io/hit_io.h"

#include <stdexcept>

#include "core/provenance.h"
#include "io/hit_mask.h"

#include "io/csv_hits.h"
#include "io/hdf5_hits.h"
#include "io/input_error.h"
#include "io/lcio_hits.h"
#include "io/output_transaction.h"
#include "io/raw_hits.h"

namespace sdhcal {
namespace {

bool EndsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

enum class HitFormat { kCsv, kHdf5, kLcio, kUnknown };

HitFormat FormatOf(const std::string& path) {
  if (EndsWith(path, ".csv")) return HitFormat::kCsv;
  if (EndsWith(path, ".h5") || EndsWith(path, ".hdf5")) return HitFormat::kHdf5;
  if (EndsWith(path, ".slcio")) return HitFormat::kLcio;
  return HitFormat::kUnknown;
}

}  // namespace

bool IsHitFile(const std::string& path) { return FormatOf(path) != HitFormat::kUnknown; }

bool IsHdf5HitFile(const std::string& path) { return FormatOf(path) == HitFormat::kHdf5; }

OutOfGeometry ParseOutOfGeometry(const std::string& text) {
  if (text == "error") return OutOfGeometry::kError;
  if (text == "drop") return OutOfGeometry::kDrop;
  throw std::invalid_argument("--out_of_geometry='" + text + "': expected error or drop");
}

const char* OutOfGeometryName(OutOfGeometry policy) {
  return policy == OutOfGeometry::kDrop ? "drop" : "error";
}

uint64_t CountOutOfGeometry(const std::string& path, const Geometry& geometry,
                            const HitReaderOptions& options) {
  uint64_t dropped = 0;
  {
    const std::unique_ptr<HitReader> reader = OpenHitReader(path, geometry, options);
    Event event;
    while (reader->Next(&event)) {
    }
    dropped = reader->dropped_out_of_geometry();
  }
  // This pass and the caller's read are one input: without this the caller's reader is
  // refused as "given twice" (issue 29: every `convert --out_of_geometry=drop` failed).
  ForgetInput(path);
  return dropped;
}

namespace {

std::unique_ptr<HitReader> OpenByFormat(const std::string& path, const Geometry& geometry,
                                        const HitReaderOptions& options) {
  switch (FormatOf(path)) {
    case HitFormat::kCsv:
      return OpenCsvHitReader(path, geometry, options.out_of_geometry);
    case HitFormat::kHdf5:
      return OpenHdf5HitReader(path, geometry, options.out_of_geometry);
    case HitFormat::kLcio:
      if (!options.raw.geometry.empty()) return OpenRawHitReader(path, geometry, options);
      return OpenLcioHitReader(path, geometry, options.lcio_collection,
                               options.out_of_geometry);
    case HitFormat::kUnknown:
      break;
  }
  throw InputError(path + ": unknown hit file extension (expected .csv, .h5 or .slcio)");
}

}  // namespace

std::unique_ptr<HitReader> OpenHitReader(const std::string& path, const Geometry& geometry,
                                         const HitReaderOptions& options) {
  std::unique_ptr<HitReader> reader = OpenByFormat(path, geometry, options);
  if (options.mask.empty()) return reader;
  return MaskHitReader(std::move(reader),
                       std::make_shared<const HitMask>(HitMask::Load(options.mask, geometry)));
}

std::unique_ptr<HitWriter> CreateHitWriter(const std::string& path,
                                           const RunMetadata& run_metadata, bool with_segment,
                                           bool with_time) {
  // The run's metadata, then how this file was made (core/provenance.h; nothing in library
  // use). Readers skip the provenance keys, so a file read and written again carries the
  // provenance of the command that wrote it last.
  // A run's own key that looks like a provenance key would be dropped by every reader: the
  // round trip of docs/FORMAT.md would lose it, so it is refused here.
  for (const auto& [key, value] : run_metadata.entries()) {
    if (IsProvenanceKey(key)) {
      throw OutputError(path + ": metadata: key '" + key +
                        "' is reserved for how the file was made (keys starting with sdhcal_)");
    }
  }
  RunMetadata metadata = run_metadata;
  for (const auto& [key, value] : ProvenanceEntries(ProcessProvenance())) metadata.Set(key, value);
  switch (FormatOf(path)) {
    case HitFormat::kCsv:
      return CreateCsvHitWriter(path, metadata, with_segment, with_time);
    case HitFormat::kHdf5:
      return CreateHdf5HitWriter(path, metadata, with_segment, with_time);
    case HitFormat::kLcio:
      return CreateLcioHitWriter(path, metadata, with_segment, with_time);
    case HitFormat::kUnknown:
      break;
  }
  throw OutputError(path + ": unknown hit file extension (expected .csv, .h5 or .slcio)");
}

std::vector<uint64_t> CountEvents(const std::vector<std::string>& paths, const Geometry& geometry,
                                  const HitReaderOptions& options) {
  std::vector<uint64_t> counts;
  // Every file stays registered until all are counted, so that the same file given twice is
  // refused here too (issue 35: a sharded run opens only the files of its shard, and
  // `--shard=0/2 --input=a.csv,a.csv` was accepted); then all are forgotten, for the pass
  // that reads them.
  size_t registered = 0;
  const auto forget = [&] {
    for (size_t k = 0; k < registered; ++k) ForgetInput(paths[k]);
    registered = 0;
  };
  try {
    Event event;
    for (const std::string& path : paths) {
      std::unique_ptr<HitReader> reader = OpenHitReader(path, geometry, options);
      ++registered;
      uint64_t n = 0;
      if (const auto known = reader->KnownEventCount()) {
        n = *known;
      } else {
        while (reader->Next(&event)) ++n;
      }
      // A file without a single event is refused, whatever the shard (reco refuses it in a
      // whole run): it is almost always a truncated transfer.
      if (n == 0) throw InputError(path + ": no events (header only, or a truncated file?)");
      counts.push_back(n);
    }
  } catch (...) {
    forget();
    throw;
  }
  forget();
  return counts;
}

}  // namespace sdhcal
