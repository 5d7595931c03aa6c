// The Hough core (FillAccumulator + FindPeaks) against OpenCV's cv::HoughLinesPointSet on the
// same random points, side by side in one process (issue 18). The paper's grid: θ_i = iπ/100,
// 1 cm ρ bins over [−150, 170) cm, a line needs ≥ 7 votes (OpenCV: threshold 6, "more than").
// Points: z ∈ [0, 125] cm, x ∈ [0, 100] cm, uniform, plus three planted straight lines; before timing, both must find the planted lines. Built only when CMake finds
// OpenCV (Debian's libopencv-dev); nothing else depends on it. Run single-threaded.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "reco/hough_accumulator.h"
#include "reco/hough_binning.h"
#include "reco/hough_peaks.h"

namespace sdhcal {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct Line {
  double theta, rho;  // radians, cm
};
// On grid samples (θ_55, θ_40, θ_70) and ρ bin centres, so that each line's votes share a bin.
const Line kPlanted[] = {{55 * kPi / 100, 40.5}, {40 * kPi / 100, 20.5}, {70 * kPi / 100, 10.5}};

struct Points {
  std::vector<double> z, u;
  std::vector<cv::Point2f> cv;
};

// `n` points: max(12, n/20) on each planted line (spread over z), the rest uniform; the
// planted lines stand out of the uniform background at every size.
Points MakePoints(int n) {
  std::mt19937_64 rng(20261215 + n);
  std::uniform_real_distribution<double> zd(0, 125), ud(0, 100);
  Points p;
  const auto add = [&](double z, double u) {
    p.z.push_back(z);
    p.u.push_back(u);
    p.cv.emplace_back(static_cast<float>(z), static_cast<float>(u));
  };
  const int m = std::max(12, n / 20);
  for (const Line& l : kPlanted) {
    for (int k = 0; k < m; ++k) {
      const double z = 125.0 * (k + 0.5) / m;  // u = (ρ − z cos θ) / sin θ
      add(z, (l.rho - z * std::cos(l.theta)) / std::sin(l.theta));
    }
  }
  while (static_cast<int>(p.z.size()) < n) add(zd(rng), ud(rng));
  return p;
}

HoughBinning PaperBinning() {
  HoughConfig c;
  c.in_layer_veto = false;  // the same θ grid as OpenCV's
  return HoughBinning(c, 100.0, 2.6131);
}

void RunOurs(const HoughBinning& b, const Points& p, HoughAccumulator* acc,
             std::vector<HoughPeak>* peaks) {
  FillAccumulator(b, p.z, p.u, acc);
  FindPeaks(*acc, 7, peaks);
}

void RunOpenCv(const Points& p, cv::Mat* lines) {
  cv::HoughLinesPointSet(p.cv, *lines, 1000, 6, -150.0, 169.0, 1.0, 0.0, kPi, kPi / 100);
}

// Both find every planted line within one θ step and 1.5 cm of ρ (bin centres).
bool FindsPlanted(const HoughBinning& b, const std::vector<HoughPeak>& ours, const cv::Mat& cv) {
  for (const Line& l : kPlanted) {
    bool mine = false, theirs = false;
    for (const HoughPeak& k : ours) {
      mine |= std::abs(b.Theta(k.theta_index) - l.theta) <= kPi / 100 + 1e-9 &&
              std::abs(b.RhoCentre(k.rho_bin) - l.rho) <= 1.5;
    }
    for (int r = 0; r < cv.rows; ++r) {
      const cv::Vec3d v = cv.at<cv::Vec3d>(r, 0);  // votes, ρ, θ
      theirs |= std::abs(v[2] - l.theta) <= kPi / 100 + 1e-9 && std::abs(v[1] - l.rho) <= 1.5;
    }
    if (!mine || !theirs) {
      std::fprintf(stderr, "planted line θ=%.3f ρ=%.1f: ours %s, OpenCV %s\n", l.theta, l.rho,
                   mine ? "found" : "MISSED", theirs ? "found" : "MISSED");
      return false;
    }
  }
  return true;
}

void BM_Ours(benchmark::State& state) {
  const HoughBinning b = PaperBinning();
  const Points p = MakePoints(static_cast<int>(state.range(0)));
  HoughAccumulator acc;
  std::vector<HoughPeak> peaks;
  cv::Mat lines;
  RunOurs(b, p, &acc, &peaks);
  RunOpenCv(p, &lines);
  if (!FindsPlanted(b, peaks, lines)) {
    state.SkipWithError("the planted lines were not all found");
    return;
  }
  for (auto _ : state) {
    RunOurs(b, p, &acc, &peaks);
    benchmark::DoNotOptimize(peaks.data());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
  state.counters["peaks"] = static_cast<double>(peaks.size());
}

void BM_OpenCv(benchmark::State& state) {
  const Points p = MakePoints(static_cast<int>(state.range(0)));
  cv::Mat lines;
  for (auto _ : state) {
    RunOpenCv(p, &lines);
    benchmark::DoNotOptimize(lines.data);
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
  state.counters["lines"] = static_cast<double>(lines.rows);
}

BENCHMARK(BM_Ours)->Arg(100)->Arg(300)->Arg(1000)->Arg(3000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_OpenCv)->Arg(100)->Arg(300)->Arg(1000)->Arg(3000)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace sdhcal

BENCHMARK_MAIN();
