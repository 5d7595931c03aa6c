// Features CSV reader and writer (SPEC §7): one row per event, header first.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/features.h"

namespace sdhcal {

/// Streams feature rows to `path` through a temporary file; Close() renames it into place.
/// `extra_columns` are appended after the fixed SPEC columns (values in EventFeatures::extra).
class FeaturesWriter {
 public:
  FeaturesWriter(const std::string& path, std::vector<std::string> extra_columns = {});
  ~FeaturesWriter();
  /// Replaces the extra columns before the first row (the header is written with the rows):
  /// for a writer that learns them from its first input. Throws std::logic_error after a row.
  void SetExtraColumns(std::vector<std::string> extra_columns);
  void Write(const EventFeatures& row);
  void Close();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Reads every row of a features CSV, calling `fn` per row (streaming). Returns the names of
/// the extra columns. Throws InputError ("file:line: reason") on a malformed file.
std::vector<std::string> ReadFeatures(const std::string& path,
                                      const std::function<void(const EventFeatures&)>& fn);

/// Convenience: all rows of one or more files.
std::vector<EventFeatures> ReadAllFeatures(const std::vector<std::string>& paths);

}  // namespace sdhcal
