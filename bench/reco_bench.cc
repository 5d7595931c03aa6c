// Events/s per core of ReconstructEvent on simulated samples (issue 4, item 6). Events are
// simulated once up front; the timed loop only reconstructs, with one warm scratch (no
// allocation per hit once the buffers have grown). Run single-threaded.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "reco/reconstruct_event.h"
#include "sim/simulator.h"

namespace sdhcal {
namespace {

constexpr int kEventsPerSample = 400;

const std::vector<Event>& Sample(const std::string& particle, double energy_gev) {
  static std::map<std::pair<std::string, double>, std::vector<Event>> cache;
  auto& events = cache[{particle, energy_gev}];
  if (events.empty()) {
    // The events the speed figures of docs/PERFORMANCE.md have been measured on since they
    // began: the model of then, so that a change of the default model does not move them.
    SimConfig config = SimConfigForModel("simdigital");
    config.beam.particle = particle;
    config.beam.energy_gev = energy_gev;
    config.seed = 20120101;
    const Simulator sim(config, Geometry());
    SimEvent ev;
    for (int n = 0; n < kEventsPerSample; ++n) {
      sim.Generate(n, &ev);
      events.push_back(ev.event);
    }
  }
  return events;
}

void BM_Reconstruct(benchmark::State& state, const std::string& particle, double energy_gev,
                    bool grow) {
  const std::vector<Event>& events = Sample(particle, energy_gev);
  const Geometry geometry;
  RecoConfig config;
  config.growth.enabled = grow;
  ValidateRecoConfig(config, geometry);
  RecoScratch scratch;
  EventReco reco;
  size_t n = 0, hits = 0, tracks = 0;
  for (auto _ : state) {
    const Event& e = events[n % events.size()];
    ReconstructEvent(e, geometry, config, &scratch, &reco);
    benchmark::DoNotOptimize(reco.tracks.data());
    hits += e.hits.size();
    tracks += reco.tracks.size();
    ++n;
  }
  state.SetItemsProcessed(static_cast<int64_t>(n));
  state.counters["hits/event"] = static_cast<double>(hits) / std::max<size_t>(1, n);
  state.counters["tracks/event"] = static_cast<double>(tracks) / std::max<size_t>(1, n);
  state.counters["us/event"] = benchmark::Counter(
      static_cast<double>(n), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

// The same loop with each stage timed (RecoStageTimes): µs per event of every stage as
// counters "s01 clustering" … "s12 features" (numbered, since counters print sorted by name),
// and their sum. The timing itself costs less than the noise between runs (compared with
// BM_Reconstruct). Named "…_by_stage" so that a filter such as pi_minus_80GeV$ still selects
// the plain loop alone.
void BM_ReconstructStages(benchmark::State& state, const std::string& particle, double energy_gev) {
  const std::vector<Event>& events = Sample(particle, energy_gev);
  const Geometry geometry;
  RecoConfig config;
  ValidateRecoConfig(config, geometry);
  RecoScratch scratch;
  EventReco reco;
  RecoStageTimes times;
  size_t n = 0;
  for (auto _ : state) {
    ReconstructEvent(events[n % events.size()], geometry, config, &scratch, &reco, nullptr, &times);
    benchmark::DoNotOptimize(reco.tracks.data());
    ++n;
  }
  state.SetItemsProcessed(static_cast<int64_t>(n));
  double total = 0;
  for (int stage = 0; stage < RecoStageTimes::kStages; ++stage) {
    char name[48];
    std::snprintf(name, sizeof name, "s%02d %s", stage + 1, RecoStageTimes::Name(stage));
    const double us = times.MicrosecondsPerEvent(stage);
    state.counters[name] = us;
    total += us;
  }
  state.counters["stages us/event"] = total;
}

BENCHMARK_CAPTURE(BM_Reconstruct, mu_minus_40GeV, std::string("mu-"), 40.0, true);
BENCHMARK_CAPTURE(BM_Reconstruct, pi_minus_10GeV, std::string("pi-"), 10.0, true);
BENCHMARK_CAPTURE(BM_Reconstruct, pi_minus_40GeV, std::string("pi-"), 40.0, true);
BENCHMARK_CAPTURE(BM_Reconstruct, pi_minus_80GeV, std::string("pi-"), 80.0, true);
BENCHMARK_CAPTURE(BM_Reconstruct, pi_minus_80GeV_no_growth, std::string("pi-"), 80.0, false);
BENCHMARK_CAPTURE(BM_Reconstruct, e_minus_50GeV, std::string("e-"), 50.0, true);
BENCHMARK_CAPTURE(BM_ReconstructStages, pi_minus_80GeV_by_stage, std::string("pi-"), 80.0);
BENCHMARK_CAPTURE(BM_ReconstructStages, mu_minus_40GeV_by_stage, std::string("mu-"), 40.0);

}  // namespace
}  // namespace sdhcal

BENCHMARK_MAIN();
