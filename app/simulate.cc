// `sdhcal simulate`'s run (app/steps.h): events simulated in parallel batches and written
// in event order, so the output is byte-identical for any number of threads.
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <vector>

#include "app/progress.h"
#include "app/steps.h"
#include "core/event.h"
#include "core/parallel.h"
#include "io/hit_io.h"
#include "io/truth_csv.h"
#include "sim/simulator.h"

namespace sdhcal::app {

void Simulate(const SimulateOptions& options, const ProgressOptions& progress_options) {
  if (options.events < 0) throw std::invalid_argument("--events must be >= 0");
  RequireEventRange(options.first_event, options.events, "--first_event, --events");
  if (!IsHitFile(options.output)) {
    throw std::invalid_argument("--output must end in .csv or .h5: " + options.output);
  }
  if (!options.truth.empty() && options.truth == options.output) {
    throw std::invalid_argument("--truth and --output are the same file");
  }
  options.geometry.Validate();
  const Simulator simulator(options.sim, options.geometry);
  RunMetadata metadata = simulator.Metadata();
  metadata.Set("events", std::to_string(options.events));
  metadata.Set("first_event", std::to_string(options.first_event));

  auto writer = CreateHitWriter(options.output, metadata, /*with_segment=*/true,
                                /*with_time=*/options.sim.spill.enabled());
  std::unique_ptr<TruthWriter> truth;
  if (!options.truth.empty()) truth = std::make_unique<TruthWriter>(options.truth);

  const int threads = ResolveThreads(options.threads);
  const size_t total = static_cast<size_t>(options.events);
  const size_t batch = static_cast<size_t>(threads) * 256;
  std::vector<SimEvent> events(std::min(batch, std::max<size_t>(total, 1)));
  std::vector<SimScratch> scratch(threads);
  Progress progress("sdhcal simulate", total, progress_options);
  uint64_t hits = 0;
  for (size_t done = 0; done < total;) {
    const size_t n = std::min(batch, total - done);
    ParallelFor(n, threads, [&](size_t index, int worker) {
      simulator.Generate(options.first_event + done + index, &events[index], &scratch[worker]);
    });
    for (size_t e = 0; e < n; ++e) {
      writer->Write(events[e].event);
      hits += events[e].event.hits.size();
      if (truth) {
        for (const TruthSegment& s : events[e].segments) truth->Write(s);
      }
    }
    done += n;
    progress.Update(done);
  }
  writer->Close();
  if (truth) truth->Close();
  progress.Finish();
  // The summary is a result: stdout, as every command's (progress and notes go to stderr).
  std::printf("sdhcal simulate: %zu events of %s at %s GeV, %llu hits, %.1f s -> %s\n", total,
              options.sim.beam.particle.c_str(),
              FormatDouble(options.sim.beam.energy_gev).c_str(),
              static_cast<unsigned long long>(hits), progress.Seconds(), options.output.c_str());
}

}  // namespace sdhcal::app
