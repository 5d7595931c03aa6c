// `sdhcal compare-hits`: hit-level observables of several hit files (data, reference
// simulation, `sdhcal simulate`) side by side, with ratios, χ²/ndf and Kolmogorov distances
// to the first sample (issue 13; report/hit_observables.h defines every observable).
#include <gflags/gflags.h>

#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "report/hit_comparison_report.h"
#include "tools/command.h"
#include "tools/common_flags.h"

namespace {
const sdhcal::report::HitComparisonConfig kDefaults;
}  // namespace

DECLARE_string(samples);  // defined in compare.cc (one flag, two commands)
DEFINE_int64(compare_hits_nhit_above, kDefaults.nhit_above,
             "Compare-hits: only events with more hits than this (-1: all; 500 keeps a real run's "
             "hadron showers)");
DEFINE_int32(compare_hits_nhit_bin, kDefaults.observables.nhit_bin,
             "Compare-hits: Nhit histogram bin width, hits");
DEFINE_int32(compare_hits_nhit_max, kDefaults.observables.nhit_max,
             "Compare-hits: Nhit axis end (the last bin holds the overflow)");
DEFINE_double(compare_hits_radial_max_cm, kDefaults.observables.radial_max_cm,
              "Compare-hits: radial profile range 0 ... R cm, in bins of one pad pitch");
DEFINE_double(compare_hits_per_fired_layer_bin, kDefaults.observables.per_fired_layer_bin,
              "Compare-hits: hits-per-fired-layer bin width");
DEFINE_double(compare_hits_per_fired_layer_max, kDefaults.observables.per_fired_layer_max,
              "Compare-hits: hits-per-fired-layer axis end (the last bin holds the overflow)");

namespace sdhcal::tools {
namespace {

int RunCompareHits() {
  RequireFlag("samples", FLAGS_samples);
  RequireFlag("output_dir", FLAGS_output_dir);
  report::HitComparisonConfig config;
  if (FLAGS_compare_hits_nhit_above < -1) {
    throw std::invalid_argument("--compare_hits_nhit_above must be >= -1 (-1: all events)");
  }
  config.nhit_above = FLAGS_compare_hits_nhit_above;
  config.observables.nhit_bin = FLAGS_compare_hits_nhit_bin;
  config.observables.nhit_max = FLAGS_compare_hits_nhit_max;
  config.observables.radial_max_cm = FLAGS_compare_hits_radial_max_cm;
  config.observables.per_fired_layer_bin = FLAGS_compare_hits_per_fired_layer_bin;
  config.observables.per_fired_layer_max = FLAGS_compare_hits_per_fired_layer_max;
  // --events is shared with simulate (default 1000 there); here it is per sample and
  // defaults to all.
  if (!gflags::GetCommandLineFlagInfoOrDie("events").is_default) {
    if (FLAGS_events < 0) throw std::invalid_argument("--events must be >= 0 (0: all)");
    config.max_events = FLAGS_events;
  }
  try {
    config.observables.Validate();
  } catch (const std::invalid_argument& e) {  // the fields are the flags without the prefix
    throw std::invalid_argument(std::string("--compare_hits_") + e.what());
  }
  const Geometry geometry = GeometryFromFlags();
  const std::vector<report::HitSampleInput> inputs = report::ParseHitSamples(FLAGS_samples);
  const HitReaderOptions options = HitReaderOptionsFromFlags();
  const std::vector<report::HitSample> samples =
      report::ReadHitSamples(inputs, geometry, config, options);
  report::WriteHitComparison(samples, FLAGS_output_dir);
  std::printf("sdhcal compare-hits: %zu samples (reference: %s)\n%sreport: %s/index.html\n",
              samples.size(), samples[0].name.c_str(),
              report::FormatHitSummary(report::HitSummary(samples)).c_str(),
              FLAGS_output_dir.c_str());
  return 0;
}

}  // namespace

SDHCAL_REGISTER_COMMAND(Command{
    .name = "compare-hits",
    .summary = "compare hit-level observables of hit files: Nhit, thresholds, profiles, χ², KS",
    .usage = "sdhcal compare-hits --samples=NAME=FILE,NAME=FILE,... --output_dir=DIR\n"
             "  [--events=N per sample (default: all)] [--lcio_collection=HCALEndcap]\n"
             "  [--out_of_geometry=error|drop]"
             "  [--compare_hits_nhit_above=500] [--compare_hits_nhit_bin=10] [--compare_hits_radial_max_cm=40]",
    .flags = Flags({{"samples", "output_dir", "events", "compare_hits_nhit_above",
                     "compare_hits_nhit_bin", "compare_hits_nhit_max",
                     "compare_hits_radial_max_cm", "compare_hits_per_fired_layer_bin",
                     "compare_hits_per_fired_layer_max"},
                    kHitReaderFlags, kGeometryFlags}),
    .run = RunCompareHits,
    .order = 75,
});

}  // namespace sdhcal::tools
