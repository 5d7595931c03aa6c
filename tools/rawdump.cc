// `sdhcal rawdump`: what a raw DAQ file holds, the first thing to check on a new run:
// readouts, DIF buffers, frames, hits, unmapped DIFs, built events and their hits.
#include <gflags/gflags.h>

#include <string>

#include "tools/command.h"
#include "tools/common_flags.h"

DEFINE_string(hit_maps, "",
              "rawdump: also write the per-layer hit maps of the built events (hits per pad, "
              "i along x, j along y) to this SVG file");

namespace sdhcal::tools {
namespace {

int RunRawdump() {
  RequireFlag("input", FLAGS_input);
  RequireFlag("raw_geometry", FLAGS_raw_geometry);
  RawdumpOptions o;
  o.geometry = GeometryFromFlags();
  o.reader = HitReaderOptionsFromFlags();
  o.inputs = FileList("input", FLAGS_input);
  o.hit_maps = FLAGS_hit_maps;
  Rawdump(o);
  return 0;
}

}  // namespace

SDHCAL_REGISTER_COMMAND(Command{
    .name = "rawdump",
    .summary = "summarise raw DAQ files: readouts, DIF buffers, frames, hits, built events",
    .usage = "sdhcal rawdump --input=RUN.slcio[,...] --raw_geometry=dif_geometry_X.csv "
             "[--hit_maps=MAPS.svg]",
    .flags = Flags({{"input", "hit_maps"}, kHitReaderFlags, kGeometryFlags}),
    .run = RunRawdump,
    .order = 25,
});

}  // namespace sdhcal::tools
