// Helpers of the fuzz harnesses: a per-process scratch file for parsers that read from a
// path, the read loop every hit-file harness runs, and the check of every error message.
#pragma once

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <exception>
#include <string>

#include "core/printable.h"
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

/// Traps unless `e`'s message is one printable line of bounded length (issue 16, class 8):
/// whatever bytes the input held, what the user reads is safe to print.
inline void RequirePrintableMessage(const std::exception& e) {
  const std::string m = e.what();
  if (m.empty() || m.size() > kMaxMessageBytes + 32) __builtin_trap();
  for (const char c : m) {
    const unsigned char u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7f) __builtin_trap();
  }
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
  } catch (const InputError& e) {
    RequirePrintableMessage(e);
  }
}

}  // namespace sdhcal::fuzz
