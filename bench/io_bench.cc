// Read throughput of the hit readers (hits/s, single thread) on a synthetic 10^7-hit file
// (.csv, .h5, .slcio), and of the hits CSV reader on simulated 80 GeV pion showers.
// Run: build/bench/io_bench [--benchmark_repetitions=5 --benchmark_report_aggregates_only=true]
#include <benchmark/benchmark.h>

#include <filesystem>
#include <random>

#include "io/hit_io.h"
#include "sim/simulator.h"

namespace sdhcal {
namespace {

constexpr size_t kTotalHits = 10'000'000;
constexpr int kHitsPerEvent = 200;  // a 10 GeV pion shower

// Writes the synthetic file once per process: events of 200 distinct pads, random thresholds.
std::string SyntheticFile(const std::string& extension) {
  const std::string path =
      (std::filesystem::temp_directory_path() / ("sdhcal_io_bench" + extension)).string();
  if (std::filesystem::exists(path)) return path;
  RunMetadata meta;
  meta.Set("run", "1");
  meta.Set("particle", "pi-");
  auto writer = CreateHitWriter(path, meta, false);
  std::mt19937_64 rng(42);
  Event event;
  const Geometry g;
  for (size_t e = 0; e * kHitsPerEvent < kTotalHits; ++e) {
    event.event = e;
    event.run = 1;  // the file's run (its metadata): the writers refuse another
    event.hits.clear();
    const int k0 = static_cast<int>(rng() % 40);
    for (int h = 0; h < kHitsPerEvent; ++h) {
      // Distinct pads: one per (layer, slot) in an 8-layer band.
      Hit hit;
      hit.k = static_cast<uint8_t>(k0 + h % 8);
      hit.j = static_cast<uint8_t>((h / 8) % 96);
      hit.i = static_cast<uint8_t>(rng() % 96);
      hit.threshold = static_cast<uint8_t>(1 + rng() % 3);
      event.hits.push_back(hit);
    }
    std::sort(event.hits.begin(), event.hits.end(), [](const Hit& a, const Hit& b) {
      return std::tie(a.k, a.j, a.i) < std::tie(b.k, b.j, b.i);
    });
    event.hits.erase(std::unique(event.hits.begin(), event.hits.end(),
                                 [](const Hit& a, const Hit& b) {
                                   return a.i == b.i && a.j == b.j && a.k == b.k;
                                 }),
                     event.hits.end());
    writer->Write(event);
  }
  writer->Close();
  return path;
}

// Reads the whole file in each iteration; returns the hits read in all.
size_t ReadEachIteration(benchmark::State& state, const std::string& path) {
  const Geometry g;
  size_t hits = 0;
  for (auto _ : state) {
    auto reader = OpenHitReader(path, g);
    Event event;
    while (reader->Next(&event)) hits += event.hits.size();
    benchmark::DoNotOptimize(hits);
  }
  return hits;
}

void ReadFile(benchmark::State& state, const std::string& extension) {
  const std::string path = SyntheticFile(extension);
  state.SetItemsProcessed(static_cast<int64_t>(ReadEachIteration(state, path)));
  state.SetBytesProcessed(static_cast<int64_t>(std::filesystem::file_size(path)) *
                          state.iterations());
}

void BM_ReadCsv(benchmark::State& state) { ReadFile(state, ".csv"); }
void BM_ReadHdf5(benchmark::State& state) { ReadFile(state, ".h5"); }
// LCIO: zlib-compressed CalorimeterHit collections in the SDHCAL convention.
void BM_ReadSlcio(benchmark::State& state) { ReadFile(state, ".slcio"); }
// Simulated π− 80 GeV showers (~1,200 hits each) with their truth segment, as `sdhcal
// simulate` writes them; written once per process, so it is in the page cache when timed.
std::string SimulatedCsv() {
  static const std::string path = [] {
    const std::string p =
        (std::filesystem::temp_directory_path() / "sdhcal_io_bench_pi80.csv").string();
    // The events the speed figures of docs/PERFORMANCE.md have been measured on since they
    // began: the model of then, so that a change of the default model does not move them.
    SimConfig config = SimConfigForModel("simdigital");
    config.beam.energy_gev = 80;
    config.seed = 20120101;
    const Simulator sim(config, Geometry());
    RunMetadata meta;
    meta.Set("run", "1");
    meta.Set("particle", "pi-");
    auto writer = CreateHitWriter(p, meta, /*with_segment=*/true);
    SimEvent ev;
    for (int n = 0; n < 500; ++n) {
      sim.Generate(n, &ev);
      writer->Write(ev.event);
    }
    writer->Close();
    return p;
  }();
  return path;
}

// Issue 18's bar: ≥ 60 M hits/s per core. Opening (header, metadata) is timed too, once per
// ~530,000 hits. CPU time, not wall time: on a shared machine that is the rate per core.
void BM_ReadCsvPion80(benchmark::State& state) {
  const auto hits = static_cast<double>(ReadEachIteration(state, SimulatedCsv()));
  state.counters["hits/s"] = benchmark::Counter(hits, benchmark::Counter::kIsRate);
  state.counters["hits/file"] =
      hits / static_cast<double>(std::max<int64_t>(1, state.iterations()));
}

BENCHMARK(BM_ReadCsv)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_ReadCsvPion80)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ReadHdf5)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_ReadSlcio)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace sdhcal

BENCHMARK_MAIN();
