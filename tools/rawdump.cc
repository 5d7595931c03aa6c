// `sdhcal rawdump`: what a raw DAQ file holds, the first thing to check on a new run:
// readouts, DIF buffers, frames, hits, unmapped DIFs, built events and their hits.
#include <gflags/gflags.h>

#include <cstdio>
#include <map>
#include <set>

#include "io/raw_hits.h"
#include "tools/command.h"
#include "tools/common_flags.h"

namespace sdhcal::tools {
namespace {

// Events listed per file; the counts cover all of them.
constexpr uint64_t kListedEvents = 20;

std::string ByThreshold(const std::array<uint64_t, 3>& n) {
  return "threshold 1: " + std::to_string(n[0]) + ", 2: " + std::to_string(n[1]) +
         ", 3: " + std::to_string(n[2]);
}

void Dump(const std::string& path, const Geometry& geometry, HitReaderOptions options) {
  // Every hit is counted, so pads outside the geometry are counted, not refused.
  options.out_of_geometry = OutOfGeometry::kDrop;
  const std::unique_ptr<RawHitReader> reader = OpenRawHitReader(path, geometry, options);
  std::string listed;
  std::map<int, uint64_t> per_layer;
  Event event;
  while (reader->Next(&event)) {
    std::set<int> layers;
    for (const Hit& h : event.hits) {
      layers.insert(h.k);
      ++per_layer[h.k];
    }
    if (reader->counts().events <= kListedEvents) {
      listed += "    event " + std::to_string(event.event) + " (readout event " +
                std::to_string(event.event / kRawEventsPerReadout) + ", tick " +
                std::to_string(event.event % kRawEventsPerReadout) +
                "): " + std::to_string(event.hits.size()) + " hits on " +
                std::to_string(layers.size()) + " layers\n";
    }
  }
  const RawCounts& c = reader->counts();
  const raw::RawEventConfig& e = options.raw.events;
  std::string unmapped;
  for (int d = 0; d < 256; ++d) {
    if (c.unmapped_difs.test(d)) unmapped += (unmapped.empty() ? "" : " ") + std::to_string(d);
  }
  std::string layers;
  for (const auto& [k, n] : per_layer) {
    layers += (layers.empty() ? "" : " ") + std::to_string(k) + ":" + std::to_string(n);
  }
  std::printf("%s\n", path.c_str());
  std::printf("  run %s, layout %s, geometry %s\n", reader->metadata().Get("run").c_str(),
              raw::DaqLayoutName(reader->layout()), options.raw.geometry.c_str());
  std::printf("  readouts             %llu\n", static_cast<unsigned long long>(c.readouts));
  std::printf("  DIF buffers          %llu\n", static_cast<unsigned long long>(c.dif_buffers));
  std::printf("  corrupt, skipped     %llu%s%s\n",
              static_cast<unsigned long long>(c.corrupt_buffers),
              reader->first_corrupt().empty() ? "" : "; first: ", reader->first_corrupt().c_str());
  std::printf("  frames               %llu\n", static_cast<unsigned long long>(c.frames));
  std::printf("  hits                 %llu (%s)\n", static_cast<unsigned long long>(c.hits),
              ByThreshold(c.hits_by_threshold).c_str());
  std::printf("  unmapped DIFs        %llu buffers, %llu hits (DIF %s)\n",
              static_cast<unsigned long long>(c.unmapped_buffers),
              static_cast<unsigned long long>(c.unmapped_hits),
              unmapped.empty() ? "none" : unmapped.c_str());
  std::printf("  events built         %llu (time window %d, noise cut %d, layer cut %d)\n",
              static_cast<unsigned long long>(c.events), e.time_window, e.noise_cut, e.layer_cut);
  std::printf("  hits in events       %llu (%s)\n",
              static_cast<unsigned long long>(c.hits_in_events),
              ByThreshold(c.event_hits_by_threshold).c_str());
  std::printf("  pads twice, merged   %llu\n", static_cast<unsigned long long>(c.duplicate_pads));
  std::printf("  outside the geometry %llu hits (%d layers, --raw_layer_offset=%d)\n",
              static_cast<unsigned long long>(reader->dropped_out_of_geometry()), geometry.n_layers,
              options.raw.layer_offset);
  std::printf("  hits per layer k     %s\n", layers.empty() ? "none" : layers.c_str());
  std::printf("%s", listed.c_str());
  if (c.events > kListedEvents) {
    std::printf("    ... %llu more events\n",
                static_cast<unsigned long long>(c.events - kListedEvents));
  }
}

int RunRawdump() {
  RequireFlag("input", FLAGS_input);
  RequireFlag("raw_geometry", FLAGS_raw_geometry);
  const Geometry geometry = GeometryFromFlags();
  const HitReaderOptions options = HitReaderOptionsFromFlags();
  for (const std::string& path : SplitList(FLAGS_input)) Dump(path, geometry, options);
  return 0;
}

}  // namespace

SDHCAL_REGISTER_COMMAND(Command{
    .name = "rawdump",
    .summary = "summarise raw DAQ files: readouts, DIF buffers, frames, hits, built events",
    .usage = "sdhcal rawdump --input=RUN.slcio[,...] --raw_geometry=dif_geometry_X.csv",
    .flags = Flags({{"input"}, kHitReaderFlags, kGeometryFlags}),
    .run = RunRawdump,
    .order = 25,
});

}  // namespace sdhcal::tools
