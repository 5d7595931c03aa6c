// The fast Hough core against its plain reference (reco/reference/hough.h), exactly: counts,
// candidate bins, peaks in order and collected points, on simulated showers and on random
// point sets of the sizes the OpenCV comparison uses, with refills of other sizes in between
// (the fill clears only what the last one touched) and points off a narrow ρ axis.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "core/geometry.h"
#include "reco/clustering.h"
#include "reco/hough_accumulator.h"
#include "reco/hough_peaks.h"
#include "reco/isolation.h"
#include "reco/reference/hough.h"
#include "tests/reco/simulated_samples.h"
#include "tests/simd_levels.h"

namespace sdhcal {
namespace {

struct Points {
  std::vector<double> z, u;
};

// Checks one fill of `acc` (reused) and everything read from it against the reference.
void ExpectSameAsReferenceNow(const HoughBinning& b, const Points& p, int min_votes,
                              const reference::Accumulator& ref, HoughAccumulator* acc,
                              std::mt19937_64* rng, int* peaks_seen) {
  FillAccumulator(b, p.z, p.u, acc);
  ASSERT_EQ(acc->counts.size(), ref.counts.size());
  for (size_t f = 0; f < ref.counts.size(); ++f) {
    ASSERT_EQ(acc->counts[f], ref.counts[f]) << "bin " << f << " of " << p.z.size() << " points";
  }
  // Every entry lies in its row's range (what the next fill clears and the peak finding scans).
  for (int i = 0; i < acc->n_theta; ++i) {
    for (int r = 0; r < acc->n_rho; ++r) {
      if (r >= acc->row_lo[i] && r <= acc->row_hi[i]) continue;
      ASSERT_EQ(acc->Count(i, r), 0) << "row " << i << " bin " << r << " outside its range";
    }
  }
  HoughPeak best, ref_best;
  const bool any = FindBestBin(*acc, min_votes, &best);
  ASSERT_EQ(any, reference::BestBin(ref, &ref_best));
  if (any) {
    ASSERT_EQ(best.theta_index, ref_best.theta_index);
    ASSERT_EQ(best.rho_bin, ref_best.rho_bin);
    ASSERT_EQ(best.votes, ref_best.votes);
  }
  std::vector<HoughPeak> peaks;
  FindPeaks(*acc, min_votes, &peaks);
  const std::vector<HoughPeak> ref_peaks = reference::Peaks(ref);
  ASSERT_EQ(peaks.size(), ref_peaks.size());
  for (size_t k = 0; k < peaks.size(); ++k) {
    ASSERT_EQ(peaks[k].theta_index, ref_peaks[k].theta_index) << "peak " << k;
    ASSERT_EQ(peaks[k].rho_bin, ref_peaks[k].rho_bin) << "peak " << k;
    ASSERT_EQ(peaks[k].votes, ref_peaks[k].votes) << "peak " << k;
  }
  *peaks_seen += static_cast<int>(peaks.size());
  std::vector<uint8_t> skip(p.z.size());
  std::vector<int> points;
  for (size_t k = 0; k < peaks.size() && k < 40; ++k) {
    for (auto& s : skip) s = (*rng)() % 4 == 0;
    for (const int collect : {0, 1, 2}) {
      CollectPeakPoints(*acc, b, p.z, p.u, peaks[k], collect, nullptr, &points);
      ASSERT_EQ(points, reference::Collect(b, p.z, p.u, peaks[k], collect, nullptr));
      CollectPeakPoints(*acc, b, p.z, p.u, peaks[k], collect, skip.data(), &points);
      ASSERT_EQ(points, reference::Collect(b, p.z, p.u, peaks[k], collect, skip.data()));
    }
  }
}

// At every vector path of this CPU (each refilling the same reused accumulator).
void ExpectSameAsReference(const HoughBinning& b, const Points& p, int min_votes,
                           HoughAccumulator* acc, std::mt19937_64* rng, int* peaks_seen) {
  const reference::Accumulator ref = reference::Fill(b, p.z, p.u, min_votes);
  testing::ForEachSimdLevel(
      [&] { ExpectSameAsReferenceNow(b, p, min_votes, ref, acc, rng, peaks_seen); });
}

TEST(HoughOracle, SimulatedShowersMatchTheReference) {
  const Geometry g;
  const HoughConfig config;
  const HoughBinning zx(config, g.WidthX(), g.layer_pitch_cm);
  HoughAccumulator acc;
  std::mt19937_64 rng(18);
  ClusterScratch scratch;
  Clusters clusters;
  std::vector<int> candidates;
  int peaks = 0;
  const int events = testing::ForEachSimulatedEvent(
      g, {{"pi-", 10}, {"pi-", 80}, {"e-", 10}, {"e-", 80}, {"mu-", 10}, {"mu-", 80}}, 1818, 6,
      [&](const Event& event, const std::string&) {
        BuildClusters(event, g, &scratch, &clusters);
        SelectIsolated(clusters, IsolationConfig(), &candidates);
        Points p;
        for (const int c : candidates) {
          p.z.push_back(clusters[c].z_cm);
          p.u.push_back(clusters[c].x_cm);
        }
        ExpectSameAsReference(zx, p, config.min_votes, &acc, &rng, &peaks);
      });
  EXPECT_EQ(events, 36);
  EXPECT_GT(peaks, 100);  // the showers do have peaks
}

TEST(HoughOracle, RandomPointSetsOfEverySizeMatchTheReference) {
  HoughConfig config;
  config.in_layer_veto = false;  // the OpenCV comparison's grid
  const HoughBinning b(config, 100.0, 2.6131);
  HoughAccumulator acc;
  std::mt19937_64 rng(1800);
  int peaks = 0;
  // Sizes in an order that makes each fill clear more or less than the last one wrote.
  for (const int n : {3000, 100, 1000, 0, 300, 7, 3000, 31, 1}) {
    std::uniform_real_distribution<double> zd(0, 125), ud(0, 100);
    Points p;
    for (int k = 0; k < n; ++k) {
      p.z.push_back(zd(rng));
      p.u.push_back(ud(rng));
    }
    // A few exact duplicates and points on bin edges (ρ integral at θ = π/2).
    for (int k = 0; k + 1 < n && k < 20; k += 2) {
      p.z[k + 1] = p.z[k];
      p.u[k + 1] = p.u[k];
      p.u[k] = static_cast<int>(p.u[k]);
    }
    for (const int votes : {7, 1}) {
      ExpectSameAsReference(b, p, votes, &acc, &rng, &peaks);
      if (HasFatalFailure()) return;
    }
  }
  EXPECT_GT(peaks, 1000);
}

TEST(HoughOracle, PointsOffANarrowAxisMatchTheReference) {
  HoughConfig config;
  config.rho_min_cm = -20;
  config.rho_max_cm = 40;  // most points fall off the axis at most θ
  const HoughBinning b(config, 96.0, 2.6131);
  HoughAccumulator acc;
  std::mt19937_64 rng(1801);
  int peaks = 0;
  for (const int n : {500, 50, 2000}) {
    std::uniform_real_distribution<double> zd(0, 125), ud(-10, 100);
    Points p;
    for (int k = 0; k < n; ++k) {
      p.z.push_back(zd(rng));
      p.u.push_back(ud(rng));
    }
    ExpectSameAsReference(b, p, 7, &acc, &rng, &peaks);
    if (HasFatalFailure()) return;
  }
  EXPECT_GT(peaks, 10);
}

}  // namespace
}  // namespace sdhcal
