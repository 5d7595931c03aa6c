// Simulation throughput, events/s on one core: π− at 10, 40 and 80 GeV, μ− and e−.
#include <benchmark/benchmark.h>

#include <string>

#include "sim/simulator.h"

namespace {

void Simulate(benchmark::State& state, const std::string& particle, double energy) {
  sdhcal::SimConfig c;
  c.beam.particle = particle;
  c.beam.energy_gev = energy;
  const sdhcal::Simulator sim(c, sdhcal::Geometry{});
  sdhcal::SimScratch scratch;
  sdhcal::SimEvent ev;
  uint64_t event = 0, hits = 0;
  for (int e = 0; e < 20; ++e) sim.Generate(event++, &ev, &scratch);  // warm the scratch
  for (auto _ : state) {
    sim.Generate(event++, &ev, &scratch);
    hits += ev.event.hits.size();
    benchmark::DoNotOptimize(ev.event.hits.data());
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["hits/event"] = benchmark::Counter(static_cast<double>(hits) / state.iterations());
}

BENCHMARK_CAPTURE(Simulate, pi_minus_10GeV, "pi-", 10.0)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(Simulate, pi_minus_40GeV, "pi-", 40.0)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(Simulate, pi_minus_80GeV, "pi-", 80.0)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(Simulate, mu_minus_40GeV, "mu-", 40.0)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(Simulate, e_minus_20GeV, "e-", 20.0)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
