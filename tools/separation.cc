// `sdhcal separation`: electron/pion separation with the number of HT tracks (paper §3.3,
// fig. 10): rejection of e− and efficiency for π− of the "≥ N tracks" selection per beam
// energy, with the paper's numbers alongside.
#include <gflags/gflags.h>

#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/features_csv.h"
#include "report/separation_report.h"
#include "tools/command.h"
#include "tools/common_flags.h"

DEFINE_int32(min_tracks, 1,
             "Separation: events with at least N HT tracks are tagged hadronic (paper §3.3: 1)");
DEFINE_string(separation_energies, "",
              "Separation: beam energies (GeV) drawn in track_counts.svg, E,... (paper fig. 10: "
              "10,30,50; empty: every energy with both species)");
DEFINE_string(electron_particle, "e-", "Separation: particle column value of the EM sample");
DEFINE_string(hadron_particle, "pi-", "Separation: particle column value of the hadron sample");

namespace sdhcal::tools {
namespace {

int RunSeparation() {
  RequireFlag("features", FLAGS_features);
  RequireFlag("output_dir", FLAGS_output_dir);
  if (FLAGS_min_tracks < 1) throw std::invalid_argument("--min_tracks must be >= 1");
  report::SeparationConfig config;
  config.min_tracks = FLAGS_min_tracks;
  config.electron = FLAGS_electron_particle;
  config.hadron = FLAGS_hadron_particle;
  for (const std::string& e : SplitList(FLAGS_separation_energies)) {
    size_t used = 0;
    double v = 0;
    try {
      v = std::stod(e, &used);
    } catch (const std::logic_error&) {
      used = 0;
    }
    if (used != e.size()) {
      throw std::invalid_argument("--separation_energies: bad energy '" + e + "'");
    }
    config.figure_energies_gev.push_back(v);
  }
  const std::vector<std::string> files = SplitList(FLAGS_features);
  if (files.empty()) throw std::invalid_argument("--features lists no file");
  const std::vector<EventFeatures> features = ReadAllFeatures(files);
  const report::SeparationResult r =
      report::WriteSeparationReport(features, config, FLAGS_output_dir);
  if (r.points.empty()) {
    std::fprintf(stderr,
                 "sdhcal separation: warning: no beam energy has both %s and %s events\n",
                 config.electron.c_str(), config.hadron.c_str());
  }
  std::printf("sdhcal separation: %zu events, selection >= %d HT track(s)\n%s"
              "report: %s/index.html\n",
              features.size(), r.min_tracks, report::FormatSeparationTable(r, config).c_str(),
              FLAGS_output_dir.c_str());
  return 0;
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
    .run = RunSeparation,
    .order = 65,
});

}  // namespace sdhcal::tools
