// `sdhcal demo`: the whole chain on simulated runs (app/demo.h). It prints the command line
// of each step before running it, so that the chain can be repeated by hand, and writes an
// index page linking the energy report, the efficiency maps and the other outputs.
#include <gflags/gflags.h>

#include "app/demo.h"
#include "tools/command.h"
#include "tools/common_flags.h"

namespace sdhcal::tools {
namespace {

// The demo's own defaults of the shared --events and --output_dir (Command::defaults), so
// that `sdhcal help demo` shows what the demo does: 4000 pions per energy into demo-output/.
constexpr char kDemoEvents[] = "4000";
constexpr char kDemoOutputDir[] = "demo-output";

int RunDemo() {
  app::DemoOptions o;
  // An explicit --output_dir= (empty) still means the default folder, as it always did.
  o.output_dir = FLAGS_output_dir.empty() ? kDemoOutputDir : FLAGS_output_dir;
  o.events = FLAGS_events;
  o.seed = FLAGS_seed;
  o.threads = FLAGS_threads;
  o.binary = InvokedAs();
  return app::Demo(o);
}

}  // namespace

SDHCAL_REGISTER_COMMAND(Command{
    .name = "demo",
    .summary = "the whole chain on simulated runs: simulate, reconstruct, calibrate, report",
    .usage = "sdhcal demo [--output_dir=DIR] [--events=N] [--seed=S] [--threads=N]",
    .flags = {"output_dir", "events", "seed", "threads"},
    .defaults = {{"events", kDemoEvents}, {"output_dir", kDemoOutputDir}},
    .run = RunDemo,
    .all_or_nothing = false,  // each step is committed on its own: later steps read them
    .order = 5,
});

}  // namespace sdhcal::tools
