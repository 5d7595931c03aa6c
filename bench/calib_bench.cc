// Calibration of 10^6 synthetic events: the Ceres calibrator (chunked residual blocks,
// analytic Jacobian, DENSE_QR, covariance) against the closed-form weighted least squares.
// Goal (issue 5): <= 1 s per core and within 10x of the closed form. Run single-threaded:
//   bench/calib_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include "calib/calibrator.h"
#include "calib/synthetic_features.h"

namespace sdhcal::calib {
namespace {

constexpr int kEvents = 1000000;

const FeatureTable& Table() {
  static const FeatureTable table = [] {
    testing::SyntheticConfig sc;
    sc.events = kEvents;
    return testing::MakeSyntheticTable(sc);
  }();
  return table;
}

void Run(benchmark::State& state, bool compress) {
  CalibConfig config = CalibConfig::Paper();
  config.train = TrainingSplit::kAll;
  config.compress_blocks = compress;
  Table();  // built once, outside the timed loop
  for (auto _ : state) {
    CalibrationResult r = Calibrate(Table(), config);
    benchmark::DoNotOptimize(r.constants.values.data());
  }
  state.SetItemsProcessed(state.iterations() * kEvents);
}

void BM_CeresCalibrationCompressedBlocks(benchmark::State& state) { Run(state, true); }
void BM_CeresCalibrationPerEventResiduals(benchmark::State& state) { Run(state, false); }

void BM_ClosedFormWeightedLeastSquares(benchmark::State& state) {
  CalibConfig config = CalibConfig::Paper();
  config.train = TrainingSplit::kAll;
  Table();
  for (auto _ : state) {
    const auto rows = SelectTraining(Table(), config);
    std::vector<double> p = SolveClosedForm(rows, config.model, config.n_scale);
    benchmark::DoNotOptimize(p.data());
  }
  state.SetItemsProcessed(state.iterations() * kEvents);
}

BENCHMARK(BM_CeresCalibrationCompressedBlocks)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_CeresCalibrationPerEventResiduals)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_ClosedFormWeightedLeastSquares)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace sdhcal::calib

BENCHMARK_MAIN();
