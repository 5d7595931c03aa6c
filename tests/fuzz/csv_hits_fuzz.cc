// Fuzzes the hits CSV reader: any input either reads or throws InputError. Anything else
// (another exception, a crash, a sanitizer report, a hang) is a bug.
#include <cstdint>

#include "reco/io/hit_io.h"
#include "reco/io/input_error.h"
#include "tests/fuzz/fuzz_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = sdhcal::fuzz::WriteScratch(data, size, ".csv");
  static const sdhcal::Geometry geometry;
  try {
    auto reader = sdhcal::OpenHitReader(path, geometry);
    sdhcal::Event event;
    while (reader->Next(&event)) {
    }
  } catch (const sdhcal::InputError&) {
  }
  return 0;
}
