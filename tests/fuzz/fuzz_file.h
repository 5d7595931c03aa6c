// Helpers of the fuzz harnesses: a per-process scratch file for parsers that read from a
// path, and the read loop every hit-file harness runs.
#pragma once

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <string>

#include "io/hit_io.h"
#include "io/input_error.h"

namespace sdhcal::fuzz {

/// Writes `data` to a fixed per-process file with the given extension; returns its path.
inline std::string WriteScratch(const uint8_t* data, size_t size, const char* extension) {
  static const std::string dir = access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp";
  const std::string path = dir + "/sdhcal_fuzz_" + std::to_string(getpid()) + extension;
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) __builtin_trap();
  if (size > 0) std::fwrite(data, 1, size, f);
  std::fclose(f);
  return path;
}

/// Reads every event of the hit file at `path`. The only accepted failure is InputError; any
/// other exception escapes and fails the harness.
inline void ReadAllEvents(const std::string& path) {
  static const Geometry geometry;
  try {
    auto reader = OpenHitReader(path, geometry);
    Event event;
    while (reader->Next(&event)) {
    }
  } catch (const InputError&) {
  }
}

}  // namespace sdhcal::fuzz
