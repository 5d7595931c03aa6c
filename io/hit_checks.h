// What every hit writer refuses (docs/FORMAT.md, "Round trips"): anything its reader would
// refuse or read back differently. A writer that wrote it would leave a finished-looking file
// that the toolkit itself cannot read.
#pragma once

#include <cstdint>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/event.h"

namespace sdhcal {

/// Throws OutputError "PATH: metadata: reason" for a bad entry (MetadataEntryProblem), more
/// than kMaxMetadataEntries entries, a key in `reserved` (the format's own), or a `run` that is
/// not a 64-bit integer. Returns the run number (0 without a `run` key).
int64_t CheckMetadataForWriting(const std::string& path, const RunMetadata& metadata,
                                std::initializer_list<std::string_view> reserved);

/// Checks each event before it is written.
class WrittenEventChecks {
 public:
  /// `run`: the run every event must carry (formats that store one run per file), or nullopt
  /// (LCIO stores it per event).
  /// `with_time`: the file has the event-time column, so every event must carry a time.
  WrittenEventChecks(std::string path, bool with_segment, std::optional<int64_t> run,
                     bool with_time = false);

  /// Throws OutputError "PATH: event E: reason" for an event number beyond kMaxEventNumber
  /// or not after the previous one, a threshold outside 1 … 3, a segment below -1 (when
  /// segments are written), the same pad twice, another run, or no time (when times are
  /// written).
  void Check(const Event& event);

 private:
  [[noreturn]] void Fail(const Event& event, const std::string& reason) const;

  std::string path_;
  bool with_segment_;
  bool with_time_;
  std::optional<int64_t> run_;
  bool have_previous_ = false;
  uint64_t previous_ = 0;
  std::vector<uint64_t> pads_;  // one bit per (i, j, k) in 0 … 255: a Hit's whole range
};

}  // namespace sdhcal
