// `sdhcal evaluate`: compares the Hough-transform tracks with the simulation truth (issue 4):
// findable-segment efficiency, purity, fake rate, events with tracks, direction residuals.
// Flags -> EvaluationConfig -> analysis::EvaluateTruth -> JSON (the physics is in
// analysis/truth_matching.h and analysis/evaluation.h).
#include <gflags/gflags.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "analysis/evaluation.h"
#include "core/parallel.h"
#include "io/atomic_file.h"
#include "tools/command.h"
#include "tools/common_flags.h"
#include "app/progress.h"
#include "tools/reco_flags.h"

DEFINE_int32(eval_min_layers, sdhcal::analysis::EvaluationConfig{}.min_layers,
             "Findable segment: a charged hadron/muon leaving isolated clusters in >= N layers");
DEFINE_double(eval_match_fraction, sdhcal::analysis::EvaluationConfig{}.match_fraction,
              "A track matches a segment when at least this fraction of its hits come from it");
DEFINE_double(eval_kink_deg, sdhcal::analysis::EvaluationConfig{}.kink_deg,
              "Diagnostic only: hadron/muon segments where one starts at the end of another "
              "and turns by at most this angle (degrees) form one chain for the chain_* figures");

DEFINE_bool(breakdown, sdhcal::analysis::EvaluationConfig{}.breakdown,
            "Also say where each visible segment was lost (the first stage) and why each fake "
            "passed, per segment length; printed and in the JSON's 'breakdown'");

namespace sdhcal::tools {
namespace {

analysis::EvaluationConfig EvaluationConfigFromFlags() {
  analysis::EvaluationConfig c;
  c.min_layers = FLAGS_eval_min_layers;
  c.match_fraction = FLAGS_eval_match_fraction;
  c.kink_deg = FLAGS_eval_kink_deg;
  c.breakdown = FLAGS_breakdown;
  return c;
}

int RunEvaluate() {
  const ProgressOptions progress_options = ProgressOptionsFromFlags();
  RequireFlag("input", FLAGS_input);
  RequireFlag("truth", FLAGS_truth);
  RequireFlag("output", FLAGS_output);
  const analysis::EvaluationConfig eval = EvaluationConfigFromFlags();
  eval.Validate();
  const Geometry geometry = GeometryFromFlags();
  const RecoConfig config = RecoConfigFromFlags();
  ValidateRecoConfig(config, geometry);
  RecoPipelineOptions options;
  options.threads = ResolveThreads(FLAGS_threads);
  options.batch_events = static_cast<size_t>(std::max(1, FLAGS_batch_events));
  options.reader = HitReaderOptionsFromFlags();
  options.shard = ShardFromFlags();  // of each hit file: each is evaluated against its truth
  const std::vector<std::string> inputs = FileList("input", FLAGS_input);
  // Counted in events, as reco does (the total where the inputs tell it cheaply).
  Progress progress("sdhcal evaluate",
                    CheapEventTotal(inputs, geometry, options.reader, options.shard),
                    progress_options);
  uint64_t events_done = 0;
  const analysis::EvaluationResult result = analysis::EvaluateTruth(
      inputs, FileList("truth", FLAGS_truth), geometry, config, options, eval,
      [&](const HitReader& r) { ReportOutOfGeometry("evaluate", r); },
      [&] { progress.Update(++events_done); });
  progress.Finish();
  std::fputs(analysis::FormatEvaluationTable(result).c_str(), stdout);
  WriteFileAtomically(FLAGS_output, analysis::EvaluationJson(result).dump(2) + "\n");
  return 0;
}

}  // namespace

SDHCAL_REGISTER_COMMAND(Command{
    .name = "evaluate",
    .summary = "compare Hough-transform tracks with the simulation truth (JSON)",
    .usage = "sdhcal evaluate --input=HITS[,HITS...] --truth=SEGMENTS.csv[,...] --output=EVAL.json",
    .flags = Flags({{"input", "truth", "output", "eval_min_layers", "eval_match_fraction", "eval_kink_deg", "breakdown",
                     "batch_events", "threads", "shard"},
                    kHitReaderFlags, kGeometryFlags, RecoFlagNames(), kProgressFlags}),
    .run = RunEvaluate,
    .order = 35,
});

}  // namespace sdhcal::tools
