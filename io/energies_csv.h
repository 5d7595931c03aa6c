// energies.csv: run,event,energy_gev and one column of reconstructed energy (GeV) per
// constants file, one row per evaluated event. `sdhcal report` and `sdhcal energy` both
// write it through this writer, so that the two files of the same events and constants
// compare byte for byte (docs/CALIBRATION.md, "Applying constants to new runs").
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "io/atomic_file.h"

namespace sdhcal {

class EnergiesCsvWriter {
 public:
  /// Opens a temporary file next to `path` (AtomicFile) and writes the header
  /// run,event,energy_gev,<columns>. Throws OutputError if it cannot be created.
  EnergiesCsvWriter(const std::string& path, std::vector<std::string> columns);
  /// One event: its beam energy and one energy per column, GeV. Throws
  /// std::invalid_argument if `energies` does not have one value per column.
  void Add(int64_t run, uint64_t event, double energy_gev, std::span<const double> energies);
  /// Writes what is buffered and renames the file into place. Without it (an exception on
  /// the way) the final path is never touched.
  void Commit();

 private:
  void Flush();

  AtomicFile file_;
  size_t columns_;
  std::string buf_;
};

}  // namespace sdhcal
