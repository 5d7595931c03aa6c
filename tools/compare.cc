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
#include "app/steps.h"

DEFINE_string(samples, "",
              "Samples to compare, the first is the reference. compare: "
              "LABEL=FEATURES.csv:TRACKS.csv,... (a label may repeat, e.g. once per energy); "
              "compare-hits: NAME=HITS_FILE,... (.csv, .h5 or .slcio)");
namespace {
const sdhcal::report::CompareConfig kCompare;  // the defaults of the flags below
}  // namespace

DEFINE_string(compare_particle, kCompare.particle.c_str(),
              "Compare: only events of this particle column value (empty: all)");
DEFINE_int64(compare_nhit_above, kCompare.nhit_above,
             "Compare: only events with more hits than this (-1: all; 500 keeps a real run's hadron showers)");
DEFINE_int32(compare_max_tracks, kCompare.max_tracks, "Compare: track-count histogram range 0 ... N (last bin: >= N)");
DEFINE_double(compare_length_bin, kCompare.length_bin_lambda, "Compare: track-length bin width, lambda_I");
DEFINE_double(compare_length_max, kCompare.length_max_lambda, "Compare: track-length axis end, lambda_I");
DEFINE_double(compare_angle_bin_deg, kCompare.angle_bin_deg, "Compare: angle psi bin width, degrees");

namespace sdhcal::tools {
namespace {

CompareOptions CompareOptionsFromFlags() {
  RequireFlag("samples", FLAGS_samples);
  RequireFlag("output_dir", FLAGS_output_dir);
  CompareOptions o;
  o.samples = FLAGS_samples;
  o.output_dir = FLAGS_output_dir;
  o.config.particle = FLAGS_compare_particle;
  if (FLAGS_compare_nhit_above < -1) {
    throw std::invalid_argument("--compare_nhit_above must be >= -1 (-1: all events)");
  }
  o.config.nhit_above = FLAGS_compare_nhit_above;
  o.config.max_tracks = FLAGS_compare_max_tracks;
  o.config.length_bin_lambda = FLAGS_compare_length_bin;
  o.config.length_max_lambda = FLAGS_compare_length_max;
  o.config.angle_bin_deg = FLAGS_compare_angle_bin_deg;
  return o;
}

}  // namespace

SDHCAL_REGISTER_COMMAND(Command{
    .name = "compare",
    .summary = "compare HT-track observables of samples: distributions, ratios, means vs energy",
    .usage = "sdhcal compare --samples=LABEL=FEATURES.csv:TRACKS.csv,... --output_dir=DIR\n"
             "  [--compare_particle=pi-] [--compare_nhit_above=500] [--compare_max_tracks=40]\n"
             "  [--compare_length_bin=0.2]"
             " [--compare_length_max=10] [--compare_angle_bin_deg=5]",
    .flags = {"samples", "output_dir", "compare_particle", "compare_nhit_above", "compare_max_tracks",
              "compare_length_bin", "compare_length_max", "compare_angle_bin_deg"},
    .run = [] { Compare(CompareOptionsFromFlags()); return 0; },
    .order = 70,
});

}  // namespace sdhcal::tools
