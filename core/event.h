// Event model: hits, events and run metadata (SPEC §2, §7).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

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
struct Event {
  int64_t run = 0;
  uint64_t event = 0;  ///< event number, strictly increasing within a file
  std::vector<Hit> hits;
};

/// Run metadata as ordered key=value pairs. Order is kept so that files round-trip byte for byte.
/// Well-known keys: run, particle, energy_gev, seed; the simulation adds its settings.
class RunMetadata {
 public:
  /// Sets `key` to `value`, replacing an existing value in place or appending a new key.
  void Set(std::string_view key, std::string_view value);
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
