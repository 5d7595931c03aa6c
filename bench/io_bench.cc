// Read throughput of the hit readers (hits/s, single thread) on a synthetic 10^7-hit file
// (.csv, .h5, .slcio).
// Run: build/bench/io_bench [--benchmark_repetitions=5]
#include <benchmark/benchmark.h>

#include <filesystem>
#include <random>

#include "io/hit_io.h"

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

void ReadFile(benchmark::State& state, const std::string& extension) {
  const std::string path = SyntheticFile(extension);
  const Geometry g;
  size_t hits = 0;
  for (auto _ : state) {
    auto reader = OpenHitReader(path, g);
    Event event;
    while (reader->Next(&event)) hits += event.hits.size();
    benchmark::DoNotOptimize(hits);
  }
  state.SetItemsProcessed(static_cast<int64_t>(hits));
  state.SetBytesProcessed(static_cast<int64_t>(std::filesystem::file_size(path)) *
                          state.iterations());
}

void BM_ReadCsv(benchmark::State& state) { ReadFile(state, ".csv"); }
void BM_ReadHdf5(benchmark::State& state) { ReadFile(state, ".h5"); }
// LCIO: zlib-compressed CalorimeterHit collections in the SDHCAL convention.
void BM_ReadSlcio(benchmark::State& state) { ReadFile(state, ".slcio"); }
BENCHMARK(BM_ReadCsv)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_ReadHdf5)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_ReadSlcio)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace sdhcal

BENCHMARK_MAIN();
