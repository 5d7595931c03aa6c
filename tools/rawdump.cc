// `sdhcal rawdump`: what a raw DAQ file holds, the first thing to check on a new run:
// readouts, DIF buffers, frames, hits, unmapped DIFs, built events and their hits.
#include <gflags/gflags.h>

#include <string>

#include "tools/command.h"
#include "tools/common_flags.h"

DEFINE_string(hit_maps, "",
              "rawdump: also write the per-layer hit maps of the built events (hits per pad, "
              "i along x, j along y) to this SVG file");

DEFINE_string(noise_map, "",
              "rawdump: write the pads and ASICs whose hits outside the built events exceed "
              "--noise_pad_hz / --noise_asic_hz to this CSV (a --mask file for reco, effmap, "
              "convert)");
DEFINE_double(noise_pad_hz, sdhcal::raw::NoiseMapConfig{}.pad_hz,
              "Noise map: a pad is noisy above this rate of hits outside events, Hz");
DEFINE_double(noise_asic_hz, sdhcal::raw::NoiseMapConfig{}.asic_hz,
              "Noise map: an ASIC (64 pads) is noisy above this rate of hits outside events, Hz");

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
  o.noise_map = FLAGS_noise_map;
  o.noise.pad_hz = FLAGS_noise_pad_hz;
  o.noise.asic_hz = FLAGS_noise_asic_hz;
  Rawdump(o);
  return 0;
}

}  // namespace

SDHCAL_REGISTER_COMMAND(Command{
    .name = "rawdump",
    .summary = "summarise raw DAQ files: readouts, DIF buffers, frames, hits, built events",
    .usage = "sdhcal rawdump --input=RUN.slcio[,...] --raw_geometry=dif_geometry_X.csv "
             "[--hit_maps=MAPS.svg] [--noise_map=MASK.csv]",
    .flags = Flags({{"input", "hit_maps", "noise_map", "noise_pad_hz", "noise_asic_hz"},
                    kHitReaderFlags, kGeometryFlags}),
    .run = RunRawdump,
    .order = 25,
});

}  // namespace sdhcal::tools
