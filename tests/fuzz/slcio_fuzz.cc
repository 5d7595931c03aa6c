// Fuzzes the LCIO .slcio reader (SIO records, zlib bodies, LCIO headers, CalorimeterHit
// collections, CellIDEncoding): any input either reads or throws InputError. Anything else
// (another exception, a crash, a sanitizer report, a hang, an allocation past -rss_limit_mb)
// is a bug. Seeds in tests/fuzz/corpus/slcio/ are files written by `sdhcal convert`.
#include <cstdint>

#include "tests/fuzz/fuzz_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = sdhcal::fuzz::WriteScratch(data, size, ".slcio");
  sdhcal::fuzz::ReadAllEvents(path);
  return 0;
}
