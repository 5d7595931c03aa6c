// Truth-segment CSV (SPEC §7): header
// run,event,segment,pdg,energy_gev,x0_cm,y0_cm,z0_cm,x1_cm,y1_cm,z1_cm,first_layer,last_layer
// then one row per segment. Lines starting with '#' are comments.
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "core/truth.h"

namespace sdhcal {

/// The header line of a truth CSV (without the newline).
extern const char* const kTruthCsvHeader;

/// Streams truth rows to `path` through a temporary file (AtomicFile); Close() renames it into
/// place. Destroying an unclosed writer leaves nothing behind. Positions are written rounded
/// to 1e-4 cm and energies to 1e-6 GeV.
class TruthWriter {
 public:
  /// Throws OutputError if the temporary file cannot be created.
  explicit TruthWriter(const std::string& path);
  ~TruthWriter();
  TruthWriter(const TruthWriter&) = delete;
  TruthWriter& operator=(const TruthWriter&) = delete;

  void Write(const TruthSegment& segment);
  /// Flushes and renames into place; throws OutputError on failure.
  void Close();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Reads a truth CSV, calling `fn` for each row in file order (streaming). Throws InputError
/// ("file:line: reason") for a missing file, a wrong header, or a malformed row.
void ReadTruth(const std::string& path, const std::function<void(const TruthSegment&)>& fn);

}  // namespace sdhcal
