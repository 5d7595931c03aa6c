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
#include "core/event.h"
#include "io/input_error.h"
#include "report/separation_report.h"
#include "tools/command.h"
#include "tools/common_flags.h"
#include "app/steps.h"

namespace {
const sdhcal::report::SeparationConfig kSeparation;  // the defaults of the flags below
const sdhcal::report::RocConfig kRoc;

std::string JoinNumbers(const std::vector<double>& v) {
  std::string s;
  for (double x : v) {
    if (!s.empty()) s += ',';
    s += sdhcal::FormatDouble(x);  // appended apart: GCC 12 warns falsely on "," + string
  }
  return s;
}
}  // namespace

DEFINE_int32(min_tracks, kSeparation.min_tracks,
             "Separation: events with at least N HT tracks are tagged hadronic (paper §3.3: 1)");
DEFINE_string(separation_energies, "",
              "Separation: beam energies (GeV) drawn in track_counts.svg, E,... (paper fig. 10: "
              "10,30,50; empty: every energy with both species)");
DEFINE_string(electron_particle, kSeparation.electron.c_str(), "Separation: particle column value of the EM sample");
DEFINE_string(hadron_particle, kSeparation.hadron.c_str(), "Separation: particle column value of the hadron sample");

DEFINE_int32(roc_max_tracks, kRoc.max_tracks,
             "ROC: the track families scan >= k HT tracks for k = 1 … N (1 … 1000)");
DEFINE_int32(roc_fraction_cuts, kRoc.fraction_cuts,
             "ROC: cut values scanned for n3/nhit, as quantiles per energy (2 … 1000)");
DEFINE_string(roc_rejections, JoinNumbers(kRoc.rejection_targets),
              "ROC: e- rejections at which the best selection is reported, each in (0, 1)");
DEFINE_string(roc_tuning_features, "",
              "ROC: features files on which the best selections are chosen (another seed), "
              "F,...; empty: chosen on --features");
DEFINE_string(roc_sample, kRoc.sample_label,
              "ROC: what the events are, in the figures' titles (\"the fast simulation, "
              "seed 2027\"); empty: nothing said");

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
  report::RocConfig& roc = o.roc;
  roc.max_tracks = FLAGS_roc_max_tracks;
  roc.fraction_cuts = FLAGS_roc_fraction_cuts;
  roc.sample_label = FLAGS_roc_sample;
  roc.rejection_targets.clear();
  for (const std::string& t : SplitList(FLAGS_roc_rejections)) {
    roc.rejection_targets.push_back(ParseNumber(t, "--roc_rejections"));
  }
  if (!FLAGS_roc_tuning_features.empty()) {
    o.roc_tuning_features = FileList("roc_tuning_features", FLAGS_roc_tuning_features);
  }
  return o;
}

}  // namespace

SDHCAL_REGISTER_COMMAND(Command{
    .name = "separation",
    .summary = "e/pi separation: >= N HT tracks (fig. 10) and the ROC of track/shower-start/density cuts",
    .usage = "sdhcal separation --features=F[,F...] --output_dir=DIR [--min_tracks=1]\n"
             "  [--separation_energies=10,30,50] [--electron_particle=e-] "
             "[--hadron_particle=pi-]\n"
             "  [--roc_tuning_features=F[,F...]] [--roc_rejections=0.99,0.97] "
             "[--roc_max_tracks=3]\n  [--roc_fraction_cuts=60] [--roc_sample=TEXT]",
    .flags = {"features", "output_dir", "min_tracks", "separation_energies",
              "electron_particle", "hadron_particle", "roc_max_tracks", "roc_fraction_cuts",
              "roc_rejections", "roc_tuning_features", "roc_sample"},
    .run = [] { Separation(SeparationOptionsFromFlags()); return 0; },
    .order = 65,
});

}  // namespace sdhcal::tools
