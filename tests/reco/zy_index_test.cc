// The (z, y) index and the indexed second transform: the index against brute-force counts,
// and ConfirmInZYIndexed against ConfirmInZY (the reference) on simulated showers, at every
// vector path of this CPU.
#include "reco/zy_index.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <random>
#include <vector>

#include "reco/clustering.h"
#include "reco/hough_accumulator.h"
#include "reco/hough_peaks.h"
#include "reco/isolation.h"
#include "reco/second_transform.h"
#include "sim/simulator.h"
#include "tests/simd_levels.h"

namespace sdhcal {
namespace {

// Candidates (isolated clusters) of simulated events.
struct Sample {
  Clusters clusters;
  std::vector<int> candidates;
  std::vector<double> z, x, y;
};

std::vector<Sample> SimulatedSamples(const char* particle, double energy_gev, int events) {
  SimConfig config;
  config.beam.particle = particle;
  config.beam.energy_gev = energy_gev;
  config.seed = 4242;
  const Geometry g;
  const Simulator sim(config, g);
  std::vector<Sample> out(events);
  SimEvent ev;
  ClusterScratch scratch;
  for (int n = 0; n < events; ++n) {
    sim.Generate(n, &ev);
    Sample& s = out[n];
    BuildClusters(ev.event, g, &scratch, &s.clusters);
    SelectIsolated(s.clusters, IsolationConfig(), &s.candidates);
    for (const int c : s.candidates) {
      s.z.push_back(s.clusters[c].z_cm);
      s.x.push_back(s.clusters[c].x_cm);
      s.y.push_back(s.clusters[c].y_cm);
    }
  }
  return out;
}

// Checks the index of each sample against a brute-force count of every row; counts the hot
// points, the rows with more than 24 hot bins and the hot points in bin 0.
void ExpectIndexMatchesBruteForce(const HoughConfig& config, int votes,
                                  const std::vector<Sample>& samples, int* hot_seen,
                                  int* crowded_rows, int* hot_in_bin_0) {
  const Geometry g;
  const HoughBinning zy(config, g.WidthY(), g.layer_pitch_cm);
  for (const Sample& s : samples) {
    // A fresh index each time: its masks exactly fill their buffer, so that a write past the
    // points' masks is one past the buffer (which the sanitizer build reports).
    ZyIndex index;
    BuildZyIndex(zy, s.z, s.y, votes, &index);
    const int n = static_cast<int>(s.z.size());
    ASSERT_EQ(index.n_points, n);
    for (int i = zy.first_theta(); i < zy.end_theta(); ++i) {
      std::map<int, int> count;
      for (int p = 0; p < n; ++p) {
        const int bin = zy.RhoBin(i, s.z[p], s.y[p]);
        ASSERT_EQ(index.Bin(p, i), bin >= 0 && bin < zy.n_rho() ? bin : kRhoOutside);
        ++count[index.Bin(p, i)];
      }
      // Label of each hot bin: its rank among the row's hot bins in increasing ρ′, mod kClasses
      // (std::map iterates in increasing bin).
      std::map<int, int> expected_label;
      for (const auto& [bin, entries] : count) {
        if (entries < votes || bin == kRhoOutside) continue;
        const int rank = static_cast<int>(expected_label.size());
        expected_label[bin] = rank % ZyIndex::kClasses;
      }
      *crowded_rows += expected_label.size() > 24;
      for (int p = 0; p < n; ++p) {
        const bool hot = expected_label.count(index.Bin(p, i)) > 0;
        ASSERT_EQ(index.Hot(p, i), hot) << "theta " << i << " point " << p;
        if (!hot) continue;
        ++*hot_seen;
        *hot_in_bin_0 += index.Bin(p, i) == 0;
        const int r = i - index.first_theta;
        int labels = 0, l = -1;
        for (int k = 0; k < ZyIndex::kClasses; ++k) {
          if ((index.Masks(p)[k * index.words + r / 64] >> (r % 64)) & 1) {
            ++labels;
            l = k;
          }
        }
        ASSERT_EQ(labels, 1);
        EXPECT_EQ(l, expected_label.at(index.Bin(p, i)));
      }
    }
  }
}

TEST(ZyIndex, BinsHotFlagsAndLabelsMatchBruteForce) {
  const std::vector<Sample> samples = SimulatedSamples("pi-", 50, 4);
  testing::ForEachSimdLevel([&] {
    int hot_seen = 0, crowded = 0, in_bin_0 = 0;
    ExpectIndexMatchesBruteForce(HoughConfig(), 7, samples, &hot_seen, &crowded, &in_bin_0);
    EXPECT_GT(hot_seen, 100);  // the showers do have hot (z, y) bins
    // Two votes: rows with many hot bins (the AVX-512 path compares each hot bin, and leaves
    // crowded rows to the tag look-up).
    hot_seen = 0;
    ExpectIndexMatchesBruteForce(HoughConfig(), 2, samples, &hot_seen, &crowded, &in_bin_0);
    EXPECT_GT(crowded, 0);
    // An axis that starts at −60 cm: hot points in bin 0 (not to be confused with the zeros of
    // a partial vector step).
    HoughConfig low;
    low.rho_min_cm = -60;
    ExpectIndexMatchesBruteForce(low, 2, samples, &hot_seen, &crowded, &in_bin_0);
    EXPECT_GT(in_bin_0, 0);
  });
}

TEST(ZyIndex, PointsOffTheAxisAreNeverHot) {
  HoughConfig c;
  c.rho_min_cm = 0;
  c.rho_max_cm = 10;
  c.in_layer_veto = false;
  const HoughBinning b(c, 100, 2.6);
  std::vector<double> z(10, 50.0), y(10, 50.0);  // ρ ≥ 50 for θ ≤ π/2
  ZyIndex index;
  BuildZyIndex(b, z, y, 7, &index);
  EXPECT_EQ(index.Bin(0, 0), kRhoOutside);
  EXPECT_FALSE(index.Hot(0, 0));
  // θ_72 = 129.6°: ρ = 50 (cos θ + sin θ) = 6.7 cm is on the axis, all 10 points together.
  EXPECT_EQ(index.Bin(0, 72), 6);
  EXPECT_TRUE(index.Hot(0, 72));
}

// Checks ConfirmInZYIndexed against ConfirmInZY on one candidate set.
void ExpectSameAsReference(const Sample& s, const ZyIndex& index, const HoughBinning& zy,
                           const HoughConfig& config, const std::vector<int>& points,
                           int* confirmed) {
  std::vector<int> track;
  for (const int p : points) track.push_back(s.candidates[p]);
  SecondTransformScratch a, b;
  HoughPeak ref_peak, peak;
  const bool ref = ConfirmInZY(s.clusters, zy, config, &track, &a, &ref_peak);
  std::vector<int> kept = points;
  ASSERT_EQ(ConfirmInZYIndexed(index, config, &kept, &b, &peak), ref);
  std::vector<int> kept_clusters;
  for (const int p : kept) kept_clusters.push_back(s.candidates[p]);
  EXPECT_EQ(kept_clusters, track);
  if (!ref) return;
  ++*confirmed;
  EXPECT_EQ(peak.theta_index, ref_peak.theta_index);
  EXPECT_EQ(peak.rho_bin, ref_peak.rho_bin);
  EXPECT_EQ(peak.votes, ref_peak.votes);
}

// The (z, x) peaks' candidate sets and random candidate subsets of pion showers.
void CheckAgainstReference(const HoughConfig& config, int events, int min_confirmed) {
  const Geometry g;
  const HoughBinning zx(config, g.WidthX(), g.layer_pitch_cm);
  const HoughBinning zy(config, g.WidthY(), g.layer_pitch_cm);
  std::mt19937_64 rng(7);
  HoughAccumulator acc;
  ZyIndex index;
  std::vector<HoughPeak> peaks;
  std::vector<int> points;
  int sets = 0, confirmed = 0;
  for (const Sample& s : SimulatedSamples("pi-", 40, events)) {
    FillAccumulator(zx, s.z, s.x, &acc);
    FindPeaks(acc, config.min_votes, &peaks);
    BuildZyIndex(zy, s.z, s.y, config.min_votes, &index);
    for (const HoughPeak& peak : peaks) {
      CollectPeakPoints(acc, zx, s.z, s.x, peak, config.collect_rho_bins, nullptr, &points);
      ExpectSameAsReference(s, index, zy, config, points, &confirmed);
      ++sets;
    }
    const int n = static_cast<int>(s.candidates.size());
    for (int trial = 0; trial < 30 && n > 0; ++trial) {
      // A random subset (ascending), from a few points to most of the event.
      const int keep_per_mille = 50 + static_cast<int>(rng() % 900);
      points.clear();
      for (int p = 0; p < n; ++p) {
        if (static_cast<int>(rng() % 1000) < keep_per_mille) points.push_back(p);
      }
      ExpectSameAsReference(s, index, zy, config, points, &confirmed);
      ++sets;
    }
  }
  EXPECT_GT(sets, 30 * events);
  EXPECT_GE(confirmed, min_confirmed);  // both outcomes are exercised
  EXPECT_LT(confirmed, sets);
}

TEST(ConfirmInZYIndexed, SameAsConfirmInZYWithThePaperBinning) {
  testing::ForEachSimdLevel([] { CheckAgainstReference(HoughConfig(), 12, 50); });
}

TEST(ConfirmInZYIndexed, SameAsConfirmInZYWithOtherVotesAndBinnings) {
  testing::ForEachSimdLevel([] {
    HoughConfig c;
    c.min_votes = 5;  // three count planes, the 2-word fast paths
    CheckAgainstReference(c, 4, 20);
    c.min_votes = 3;  // two planes in the plain path, three in the AVX-512 one
    CheckAgainstReference(c, 3, 20);
    c.min_votes = 12;  // four planes (generic path)
    CheckAgainstReference(c, 4, 5);
    c = HoughConfig();
    c.n_theta = 60;  // one word of θ′ samples
    CheckAgainstReference(c, 4, 5);
    c.n_theta = 300;  // five words
    c.collect_rho_bins = 2;
    CheckAgainstReference(c, 4, 5);
  });
}

TEST(ConfirmInZYIndexed, RejectsAnIndexBuiltForMoreVotes) {
  ZyIndex index;
  index.min_votes = 9;
  std::vector<int> points(10);
  SecondTransformScratch s;
  HoughPeak peak;
  EXPECT_THROW(ConfirmInZYIndexed(index, HoughConfig(), &points, &s, &peak), std::invalid_argument);
}

}  // namespace
}  // namespace sdhcal
