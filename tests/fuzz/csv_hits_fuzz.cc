// Fuzzes the hits CSV reader: any input either reads or throws InputError. Anything else
// (another exception, a crash, a sanitizer report, a hang) is a bug.
#include <cstdint>

#include "tests/fuzz/fuzz_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = sdhcal::fuzz::WriteScratch(data, size, ".csv");
  sdhcal::fuzz::ReadAllEvents(path);
  return 0;
}
