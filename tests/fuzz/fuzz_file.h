// A per-process scratch file for fuzz harnesses whose parsers read from a path.
#pragma once

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <string>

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

}  // namespace sdhcal::fuzz
