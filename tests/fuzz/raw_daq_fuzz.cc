// Fuzzes the raw DAQ decoder (io/raw_daq_decode.h) and the event builder on what it decodes.
// The first byte picks the layout (bit 0: DimDaq) and whether the CRC is checked (bit 1 set:
// not, so that mutated buffers still reach the frames and the builders), the rest is one DIF
// buffer. Any input
// either decodes or throws DifError with a printable message and a byte inside the buffer;
// decoded hits keep their ranges and no hit lands in two events. Anything else (another
// exception, a crash, a sanitizer report) is a bug. Seeds in tests/fuzz/corpus/raw_daq/ are
// small DIF buffers of the three SPS files of ../shared/data/raw-daq/.
#include <algorithm>
#include <cstdint>
#include <vector>

#include "io/raw_daq_decode.h"
#include "io/raw_event_builder.h"
#include "io/trivent_builder.h"
#include "tests/fuzz/fuzz_file.h"

namespace {

void Check(bool ok) {
  if (!ok) __builtin_trap();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace sdhcal::raw;
  if (size == 0) return 0;
  const uint8_t flags = data[0];
  const DaqLayout layout = flags & 1 ? DaqLayout::kDimDaq : DaqLayout::kXdaq;
  ++data;
  --size;
  static DecodedDif dif;
  try {
    DecodeDif(data, size, layout, &dif, (flags & 2) == 0);
  } catch (const DifError& e) {
    sdhcal::fuzz::RequirePrintableMessage(e);
    Check(e.offset() <= size && e.dif() >= -1 && e.dif() < 256);
    return 0;
  }
  Check(dif.hits.size() <= size_t{64} * dif.frames && dif.header.start < size);
  std::vector<RawPadHit> hits;
  for (const ChannelHit& h : dif.hits) {
    Check(h.asic >= 1 && h.asic <= kMaxAsic && h.channel < kChannels);
    Check(h.threshold >= 1 && h.threshold <= 3 && h.time < kBcidModulo && h.byte < size);
    RawPadHit p;
    p.time = h.time;
    p.plate = h.asic;  // a stand-in layer, so that the layer cut has something to count
    p.threshold = h.threshold;
    hits.push_back(p);
  }
  RawEventConfig config;
  config.layer_cut = 2;
  std::vector<bool> used(hits.size(), false);
  uint32_t previous = 0;
  for (const BuiltEvent& e : BuildEvents(hits, config)) {
    Check(e.time >= previous && !e.hits.empty());
    previous = e.time;
    for (const uint32_t h : e.hits) {
      Check(h < hits.size() && !used[h]);
      used[h] = true;
      const int64_t dt = int64_t{hits[h].time} - e.time;
      Check(dt >= -config.time_window && dt <= config.time_window);
    }
  }
  // The Trivent builder on the same hits: the same invariants.
  TriventConfig trivent;
  trivent.layer_cut = 2;
  std::fill(used.begin(), used.end(), false);
  previous = 0;
  for (const BuiltEvent& e : BuildTriventEvents(hits, trivent)) {
    Check(e.time >= previous && !e.hits.empty());
    previous = e.time;
    for (const uint32_t h : e.hits) {
      Check(h < hits.size() && !used[h]);
      used[h] = true;
      const int64_t dt = int64_t{hits[h].time} - e.time;
      Check(dt >= -trivent.time_win && dt <= trivent.time_win);
    }
  }
  return 0;
}
