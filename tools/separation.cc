// `sdhcal separation`: electron/pion separation with the number of HT tracks (paper §3.3,
// fig. 10): rejection of e− and efficiency for π− of the "≥ N tracks" selection per beam
// energy, with the paper's numbers alongside.
#include <gflags/gflags.h>
#include <glog/logging.h>

#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "calib/feature_table.h"
#include "io/input_error.h"
#include "report/separation_report.h"
#include "tools/command.h"
#include "tools/common_flags.h"
#include "app/steps.h"

namespace {
const sdhcal::report::SeparationConfig kSeparation;  // the defaults of the flags below
}  // namespace

DEFINE_int32(min_tracks, kSeparation.min_tracks,
             "Separation: events with at least N HT tracks are tagged hadronic (paper §3.3: 1)");
DEFINE_string(separation_energies, "",
              "Separation: beam energies (GeV) drawn in track_counts.svg, E,... (paper fig. 10: "
              "10,30,50; empty: every energy with both species)");
DEFINE_string(electron_particle, kSeparation.electron.c_str(), "Separation: particle column value of the EM sample");
DEFINE_string(hadron_particle, kSeparation.hadron.c_str(), "Separation: particle column value of the hadron sample");

namespace sdhcal::tools {
namespace {

SeparationOptions SeparationOptionsFromFlags() {
  RequireFlag("features", FLAGS_features);
  RequireFlag("output_dir", FLAGS_output_dir);
  SeparationOptions o;
  o.features = FileList("features", FLAGS_features);
  o.output_dir = FLAGS_output_dir;
  report::SeparationConfig& config = o.config;
  config.min_tracks = FLAGS_min_tracks;
  config.electron = FLAGS_electron_particle;
  config.hadron = FLAGS_hadron_particle;
  for (const std::string& e : SplitList(FLAGS_separation_energies)) {
    config.figure_energies_gev.push_back(ParseNumber(e, "--separation_energies"));
  }
  return o;
}

}  // namespace

SDHCAL_REGISTER_COMMAND(Command{
    .name = "separation",
    .summary = "e/pi separation by the number of HT tracks: rejection, efficiency, fig. 10",
    .usage = "sdhcal separation --features=F[,F...] --output_dir=DIR [--min_tracks=1]\n"
             "  [--separation_energies=10,30,50] [--electron_particle=e-] "
             "[--hadron_particle=pi-]",
    .flags = {"features", "output_dir", "min_tracks", "separation_energies",
              "electron_particle", "hadron_particle"},
    .run = [] { Separation(SeparationOptionsFromFlags()); return 0; },
    .order = 65,
});

}  // namespace sdhcal::tools
