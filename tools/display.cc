// `sdhcal display`: event display of one event (paper figs. 2, 3, 5, 6): three projections
// with the HT-track hits in red and their fitted lines, and the (θ, ρ) accumulator; with
// --events=N, the event browser of N events as one HTML page.
#include <gflags/gflags.h>

#include <string>

#include "tools/command.h"
#include "tools/common_flags.h"
#include "tools/reco_flags.h"

DEFINE_int64(event, -1, "Display: event number to draw (-1: the first event of the file)");
DEFINE_string(format, "",
              "Display: svg, png (needs rsvg-convert, Debian package librsvg2-bin) or html (the "
              "event browser); empty: from the --output extension");

namespace sdhcal::tools {
namespace {

DisplayOptions DisplayOptionsFromFlags() {
  RequireFlag("input", FLAGS_input);
  RequireFlag("output", FLAGS_output);
  DisplayOptions o;
  o.input = FLAGS_input;
  o.output = FLAGS_output;
  o.event = FLAGS_event;
  o.events = FLAGS_events;  // shared with simulate; display's default (0: one event) below
  o.format = FLAGS_format;
  o.geometry = GeometryFromFlags();
  o.reco = RecoConfigFromFlags();
  o.reader = HitReaderOptionsFromFlags();
  return o;
}

}  // namespace

SDHCAL_REGISTER_COMMAND(Command{
    .name = "display",
    .summary = "event display: projections with HT-track hits in red, (theta, rho) accumulator",
    .usage = "sdhcal display --input=F --event=N --output=EVENT.svg [--format=svg|png]\n"
             "  sdhcal display --input=F [--event=FIRST] --events=N --output=EVENTS.html",
    .flags = Flags({{"input", "output", "event", "events", "format"}, kHitReaderFlags, kGeometryFlags,
                    kRecoFlags}),
    .defaults = {{"events", "0"}},
    .run = [] { Display(DisplayOptionsFromFlags()); return 0; },
    .order = 80,
});

}  // namespace sdhcal::tools
