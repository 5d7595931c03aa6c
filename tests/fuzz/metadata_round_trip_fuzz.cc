// Fuzzes the promise of docs/FORMAT.md, "Round trips": for any run metadata, each hit writer
// (.csv, .h5, .slcio) either refuses it (OutputError, exactly when a metadata rule or a key
// reserved by the format says so) or writes a file that its reader reads back with the same
// metadata. Anything else (a reader error on a file we wrote, different metadata, another
// exception) is a bug. Input: entries of u8 key length, key, u16 value length, value.
#include <climits>
#include <cstdint>
#include <string>
#include <string_view>

#include "core/provenance.h"
#include "io/hit_io.h"
#include "io/input_error.h"
#include "io/lcio_hits.h"
#include "tests/fuzz/fuzz_file.h"

namespace {

sdhcal::RunMetadata Decode(const uint8_t* data, size_t size) {
  sdhcal::RunMetadata m;
  size_t p = 0;
  while (p < size && m.entries().size() < 64) {
    const size_t key_len = data[p++];
    const std::string key(reinterpret_cast<const char*>(data + p), std::min(key_len, size - p));
    p += key.size();
    size_t value_len = 0;
    if (p + 2 <= size) value_len = size_t{data[p]} << 8 | data[p + 1];
    p = std::min(size, p + 2);
    const std::string value(reinterpret_cast<const char*>(data + p),
                            std::min(value_len, size - p));
    p += value.size();
    m.Set(key, value);
  }
  return m;
}

// Whether a writer for `ext` must refuse `m`.
bool MustRefuse(const sdhcal::RunMetadata& m, std::string_view ext) {
  for (const auto& [k, v] : m.entries()) {
    if (!sdhcal::MetadataEntryProblem(k, v).empty()) return true;
    if (sdhcal::IsProvenanceKey(k)) return true;  // reserved for the provenance
    if (ext == ".h5" && (k == "format" || k == "version")) return true;
    if (ext == ".slcio" && k == sdhcal::kLcioSegmentParameter) return true;
  }
  try {
    const int64_t run = m.run();
    return ext == ".slcio" && (run < INT32_MIN || run > INT32_MAX);  // LCIO's 32-bit field
  } catch (const std::exception&) {
    return true;
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const sdhcal::Geometry geometry;
  const sdhcal::RunMetadata m = Decode(data, size);
  for (const char* ext : {".csv", ".h5", ".slcio"}) {
    const std::string path = sdhcal::fuzz::WriteScratch(nullptr, 0, ext);
    sdhcal::Event event;
    event.run = m.Find("run") && !MustRefuse(m, ext) ? m.run() : 0;
    event.hits.push_back(sdhcal::Hit{1, 2, 3, 1, -1});
    bool refused = false;
    try {
      auto w = sdhcal::CreateHitWriter(path, m, false);
      w->Write(event);
      w->Close();
    } catch (const sdhcal::OutputError&) {
      refused = true;
    }
    if (refused != MustRefuse(m, ext)) __builtin_trap();
    if (refused) continue;
    auto reader = sdhcal::OpenHitReader(path, geometry);  // an InputError here is a bug
    sdhcal::Event back;
    if (!reader->Next(&back) || back.hits != event.hits || back.run != event.run) {
      __builtin_trap();
    }
    if (reader->metadata().entries() != m.entries()) __builtin_trap();
  }
  return 0;
}
