// `sdhcal compare`: HT-track observables of several samples (simulation models, data) side
// by side per beam energy, with ratios and relative differences to the first sample
// (paper §4, figs. 11–14).
#include <gflags/gflags.h>

#include <cstdio>
#include <stdexcept>
#include <string>

#include "report/compare_report.h"
#include "tools/command.h"
#include "tools/common_flags.h"

DEFINE_string(samples, "",
              "Samples to compare, the first is the reference. compare: "
              "LABEL=FEATURES.csv:TRACKS.csv,... (a label may repeat, e.g. once per energy); "
              "compare-hits: NAME=HITS_FILE,... (.csv, .h5 or .slcio)");
DEFINE_string(compare_particle, "",
              "Compare: only events of this particle column value (empty: all)");
DEFINE_int32(compare_max_tracks, 40, "Compare: track-count histogram range 0 ... N (last bin: >= N)");
DEFINE_double(compare_length_bin, 0.2, "Compare: track-length bin width, lambda_I");
DEFINE_double(compare_length_max, 10.0, "Compare: track-length axis end, lambda_I");
DEFINE_double(compare_angle_bin_deg, 5.0, "Compare: angle psi bin width, degrees");

namespace sdhcal::tools {
namespace {

int RunCompare() {
  RequireFlag("samples", FLAGS_samples);
  RequireFlag("output_dir", FLAGS_output_dir);
  report::CompareConfig config;
  config.particle = FLAGS_compare_particle;
  config.max_tracks = FLAGS_compare_max_tracks;
  config.length_bin_lambda = FLAGS_compare_length_bin;
  config.length_max_lambda = FLAGS_compare_length_max;
  config.angle_bin_deg = FLAGS_compare_angle_bin_deg;
  const std::vector<report::CompareInput> inputs = report::ParseCompareInputs(FLAGS_samples);
  const report::CompareResult r = report::ReadCompareSamples(inputs, config);
  if (r.energies.empty()) {
    throw std::invalid_argument("compare: no events in the samples" +
                                (config.particle.empty()
                                     ? std::string()
                                     : " with particle '" + config.particle + "'"));
  }
  report::WriteCompareReport(r, FLAGS_output_dir);
  std::printf("sdhcal compare: %zu samples, %zu beam energies (reference: %s)\n%s"
              "report: %s/index.html\n",
              r.labels.size(), r.energies.size(), r.labels[0].c_str(),
              report::FormatCompareTable(r).c_str(), FLAGS_output_dir.c_str());
  return 0;
}

}  // namespace

SDHCAL_REGISTER_COMMAND(Command{
    .name = "compare",
    .summary = "compare HT-track observables of samples: distributions, ratios, means vs energy",
    .usage = "sdhcal compare --samples=LABEL=FEATURES.csv:TRACKS.csv,... --output_dir=DIR\n"
             "  [--compare_particle=pi-] [--compare_max_tracks=40] [--compare_length_bin=0.2]\n"
             "  [--compare_length_max=10] [--compare_angle_bin_deg=5]",
    .flags = {"samples", "output_dir", "compare_particle", "compare_max_tracks",
              "compare_length_bin", "compare_length_max", "compare_angle_bin_deg"},
    .run = RunCompare,
    .order = 70,
});

}  // namespace sdhcal::tools
