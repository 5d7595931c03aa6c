// Event model: hits, events and run metadata (SPEC §2, §7).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/printable.h"

namespace sdhcal {

/// One fired pad. Indices are 0-based: i (x) and j (y) in 0 … 95, layer k in 0 … 47.
struct Hit {
  uint8_t i = 0;          ///< pad column along x, 0-based
  uint8_t j = 0;          ///< pad row along y, 0-based
  uint8_t k = 0;          ///< layer along the beam (z), 0-based
  uint8_t threshold = 1;  ///< highest threshold crossed: 1, 2 or 3
  int32_t segment = -1;   ///< simulation truth: segment that put most charge in the pad, -1 none

  friend bool operator==(const Hit&, const Hit&) = default;
};

/// One triggered event. `run` is copied from the file's run metadata.
/// Ranges (docs/FORMAT.md, "Run and event numbers"): a run number is any int64_t; an event
/// number is 0 … kMaxEventNumber, so that it is also a valid int64 (pandas, ROOT, --event).
/// Every reader refuses what does not fit instead of clamping or wrapping it.
struct Event {
  int64_t run = 0;
  uint64_t event = 0;  ///< event number, strictly increasing within a file
  std::vector<Hit> hits;
  /// Absolute trigger time, ns from the run's clock origin (the raw DIF's absolute BCID ×
  /// 200 ns plus the event's ticks; the simulation's spill clock); unset when the file carries
  /// none. Every hit format stores it as an optional column (docs/FORMAT.md, "Event time").
  std::optional<int64_t> time_ns;
};

/// Largest event number: 2^63 − 1.
inline constexpr uint64_t kMaxEventNumber = 9223372036854775807ull;
/// "event 18446744073709551615 is outside 0 … 9223372036854775807".
std::string EventOutOfRange(uint64_t event);
/// Throws std::invalid_argument naming `flags` unless first, first + 1, …, first + count − 1
/// are all event numbers (≤ kMaxEventNumber): a range that would wrap or leave it.
void RequireEventRange(uint64_t first, uint64_t count, const std::string& flags);

/// Limits of run metadata, the same in every format (docs/FORMAT.md, "Run metadata"): every
/// writer refuses more, every reader too, so what one writes the other reads back.
inline constexpr size_t kMaxMetadataEntries = 1024;
inline constexpr size_t kMaxMetadataKeyBytes = 256;
inline constexpr size_t kMaxMetadataValueBytes = 16384;
/// Why (key, value) cannot be an entry (an empty or over-long key, an over-long value, a NUL
/// byte: an HDF5 name or fixed string cannot hold one), or "" when it can.
std::string MetadataEntryProblem(std::string_view key, std::string_view value);

/// Run metadata as ordered key=value pairs. Order is kept so that files round-trip byte for byte.
/// Well-known keys: run, particle, energy_gev, seed; the simulation adds its settings.
class RunMetadata {
 public:
  /// Sets `key` to `value`, replacing an existing value in place or appending a new key.
  void Set(std::string_view key, std::string_view value);
  /// Appends an entry read from a file. Returns why it cannot be (MetadataEntryProblem, a
  /// repeated key, more than kMaxMetadataEntries), or "" once appended. Provenance keys
  /// (sdhcal_*, core/provenance.h) are checked like any entry, then skipped.
  std::string AddFromFile(std::string_view key, std::string_view value);
  /// Returns the value of `key`, or nullptr when absent.
  const std::string* Find(std::string_view key) const;
  /// Returns the value of `key`, or `fallback` when absent.
  std::string Get(std::string_view key, std::string_view fallback = "") const;
  /// Typed getters; throw std::runtime_error naming the key when the value does not parse.
  int64_t GetInt(std::string_view key, int64_t fallback) const;
  double GetDouble(std::string_view key, double fallback) const;

  int64_t run() const { return GetInt("run", 0); }
  std::string particle() const { return Get("particle"); }
  double energy_gev() const { return GetDouble("energy_gev", 0.0); }

  const std::vector<std::pair<std::string, std::string>>& entries() const { return entries_; }
  bool operator==(const RunMetadata&) const = default;

 private:
  std::vector<std::pair<std::string, std::string>> entries_;
};

/// Shortest decimal text that reads back to exactly `v` (deterministic across platforms).
std::string FormatDouble(double v);

}  // namespace sdhcal
