// Fuzzes the features, tracks and truth CSV readers on the same raw bytes: each reads or
// throws InputError, and every row it delivers is within the documented ranges (event
// numbers <= 2^63 - 1, counts bounded by the largest geometry, tracks <= hits), so that no
// consumer sizes memory from an absurd count. Anything else is a bug.
#include <cstdint>

#include "core/geometry.h"
#include "io/features_csv.h"
#include "io/input_error.h"
#include "io/tracks_csv.h"
#include "io/truth_csv.h"
#include "tests/fuzz/fuzz_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace sdhcal;
  const std::string path = fuzz::WriteScratch(data, size, ".csv");
  try {
    ReadFeatures(path, [](const EventFeatures& f) {
      if (f.event > kMaxEventNumber || f.nhit > kMaxGeometryPads || f.ntracks > f.nhit ||
          f.ntracks < 0 || f.shower_start >= kMaxGeometryLayers) {
        __builtin_trap();
      }
    });
  } catch (const InputError& e) {
    fuzz::RequirePrintableMessage(e);
  }
  try {
    ReadTracks(path, [](const TrackRecord& t) {
      if (t.event > kMaxEventNumber || t.nhits > kMaxGeometryPads || t.nclusters > t.nhits ||
          t.last_layer >= kMaxGeometryLayers) {
        __builtin_trap();
      }
    });
  } catch (const InputError& e) {
    fuzz::RequirePrintableMessage(e);
  }
  try {
    ReadTruth(path, [](const TruthSegment& s) {
      if (s.event > kMaxEventNumber || s.last_layer >= kMaxGeometryLayers) __builtin_trap();
    });
  } catch (const InputError& e) {
    fuzz::RequirePrintableMessage(e);
  }
  return 0;
}
