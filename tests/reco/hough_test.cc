#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <vector>

#include "core/geometry.h"
#include "reco/hough_accumulator.h"
#include "reco/hough_binning.h"
#include "reco/hough_peaks.h"
#include "reco/hough_row.h"
#include "tests/simd_levels.h"

namespace sdhcal {
namespace {

constexpr double kPi = std::numbers::pi;

HoughBinning PaperBinning() {
  Geometry g;
  return HoughBinning(HoughConfig(), g.WidthX(), g.layer_pitch_cm);
}

TEST(HoughBinning, ThetaSamplesIncludeHalfPiAndRhoAxisIsWidened) {
  const HoughBinning b = PaperBinning();
  EXPECT_EQ(b.n_theta(), 100);
  EXPECT_EQ(b.n_rho(), 320);
  EXPECT_DOUBLE_EQ(b.Theta(50), kPi / 2);
  EXPECT_DOUBLE_EQ(b.Theta(0), 0.0);
  EXPECT_DOUBLE_EQ(b.RhoCentre(0), -149.5);
  EXPECT_EQ(b.RhoBin(50, 100.0, 12.3), 162);  // ρ = x = 12.3 → bin floor(162.3)
  EXPECT_EQ(b.RhoBin(0, 2.0, 50.0), 152);     // θ = 0: ρ = z
  EXPECT_EQ(b.RhoBin(75, 100.0, 0.0), static_cast<int>(std::floor(150 - 100 / std::sqrt(2.0))));
}

TEST(HoughBinning, InLayerVetoRemovesAnglesThatCannotCrossSevenLayers) {
  // W |tan θ| < 6 pitches: θ < 8.92° with W = 99.9 cm and pitch 2.6131 cm.
  const HoughBinning b = PaperBinning();
  EXPECT_EQ(b.first_theta(), 5);  // 9.0° survives, 7.2° does not
  EXPECT_EQ(b.end_theta(), 96);   // 171.0° survives, 172.8° does not
  HoughConfig off;
  off.in_layer_veto = false;
  const HoughBinning all(off, 99.9, 2.6131);
  EXPECT_EQ(all.first_theta(), 0);
  EXPECT_EQ(all.end_theta(), 100);
}

TEST(HoughAccumulator, AlignedPointsMakeAPeakAtTheirLine) {
  const HoughBinning b = PaperBinning();
  // Points on the line θ = 60° (sample 33.33 is not a sample: use sample 40 = 72°), ρ = 40.5.
  const double theta = b.Theta(40), rho = 40.5;
  std::vector<double> z, u;
  for (int k = 0; k < 10; ++k) {
    const double zz = 5.0 * k;
    z.push_back(zz);
    u.push_back((rho - zz * std::cos(theta)) / std::sin(theta));
  }
  HoughAccumulator acc;
  FillAccumulator(b, z, u, &acc);
  const int rho_bin = 190;  // floor(40.5 + 150)
  EXPECT_EQ(acc.Count(40, rho_bin), 10);
  // Every point votes once per non-vetoed θ.
  long total = 0;
  for (const uint16_t c : acc.counts) total += c;
  EXPECT_EQ(total, 10L * (b.end_theta() - b.first_theta()));
  // Vetoed θ samples are empty.
  for (int r = 0; r < acc.n_rho; ++r) EXPECT_EQ(acc.Count(0, r), 0);
  std::vector<HoughPeak> peaks;
  FindPeaks(acc, 7, &peaks);
  ASSERT_FALSE(peaks.empty());
  EXPECT_EQ(peaks[0].theta_index, 40);
  EXPECT_EQ(peaks[0].rho_bin, rho_bin);
  EXPECT_EQ(peaks[0].votes, 10);
  // The adjacent-bin maximum: no other reported peak touches the main one.
  for (size_t p = 1; p < peaks.size(); ++p) {
    EXPECT_FALSE(std::abs(peaks[p].theta_index - 40) <= 1 &&
                 std::abs(peaks[p].rho_bin - rho_bin) <= 1);
  }
  std::vector<int> points;
  CollectPeakPoints(acc, b, z, u, peaks[0], 1, nullptr, &points);
  EXPECT_EQ(points.size(), 10u);
}

TEST(HoughAccumulator, RefillClearsThePreviousEvent) {
  const HoughBinning b = PaperBinning();
  HoughAccumulator acc;
  std::vector<double> z(20, 10.0), u(20, 30.0);
  FillAccumulator(b, z, u, &acc);
  std::vector<HoughPeak> peaks;
  FindPeaks(acc, 7, &peaks);
  EXPECT_FALSE(peaks.empty());
  std::vector<double> z2 = {1.0}, u2 = {1.0};
  FillAccumulator(b, z2, u2, &acc);
  long total = 0;
  for (const uint16_t c : acc.counts) total += c;
  EXPECT_EQ(total, b.end_theta() - b.first_theta());
  FindPeaks(acc, 7, &peaks);
  EXPECT_TRUE(peaks.empty());
  HoughPeak best;
  EXPECT_FALSE(FindBestBin(acc, 7, &best));
}

TEST(HoughAccumulator, PointsOffTheAxisDoNotVote) {
  HoughConfig c;
  c.rho_min_cm = 0;
  c.rho_max_cm = 10;
  c.in_layer_veto = false;
  const HoughBinning b(c, 100, 2.6);
  HoughAccumulator acc;
  std::vector<double> z = {50.0}, u = {50.0};  // ρ ≥ 50 for θ ≤ π/2: off the axis there
  FillAccumulator(b, z, u, &acc);
  int16_t bin = 0;
  EXPECT_EQ(RhoBinsAtTheta(b, 0, z, u, &bin).outside, 1);
  EXPECT_EQ(bin, kRhoOutside);
  EXPECT_EQ(RhoBinsAtTheta(b, 50, z, u, &bin).outside, 1);
  EXPECT_EQ(bin, kRhoOutside);
  for (int r = 0; r < acc.n_rho; ++r) EXPECT_EQ(acc.Count(0, r), 0);
  // θ_72 = 129.6°: ρ = 50 (cos θ + sin θ) = 6.7 cm is on the axis.
  EXPECT_EQ(acc.Count(72, 6), 1);
}

// Builds an accumulator with hand-set counts (the fill is tested above).
HoughAccumulator HandMade(const std::vector<std::pair<int, int>>& bins_and_counts) {
  HoughAccumulator acc;
  acc.n_theta = 10;
  acc.n_rho = 10;
  acc.first_theta = 0;
  acc.end_theta = 10;
  acc.counts.assign(100, 0);
  acc.row_lo.assign(10, 0);  // every bin of every row may hold entries
  acc.row_hi.assign(10, 9);
  for (auto [flat, count] : bins_and_counts) acc.counts[flat] = static_cast<uint16_t>(count);
  return acc;
}

TEST(HoughPeaks, AdjacentCandidatesKeepOnlyTheMostPopulated) {
  // (2,3)=9 with neighbours (2,4)=8 and (3,4)=7; a separate peak (6,6)=7; (0,0)=6 is below.
  const HoughAccumulator acc = HandMade({{23, 9}, {24, 8}, {34, 7}, {66, 7}, {0, 6}});
  std::vector<HoughPeak> peaks;
  FindPeaks(acc, 7, &peaks);
  ASSERT_EQ(peaks.size(), 2u);
  EXPECT_EQ(peaks[0].theta_index, 2);
  EXPECT_EQ(peaks[0].rho_bin, 3);
  EXPECT_EQ(peaks[0].votes, 9);
  EXPECT_EQ(peaks[1].theta_index, 6);
  EXPECT_EQ(peaks[1].votes, 7);
}

TEST(HoughPeaks, EqualNeighboursKeepTheLowestIndexAndEdgesAreSafe) {
  const HoughAccumulator acc = HandMade({{0, 8}, {1, 8}, {99, 7}, {98, 7}, {55, 7}, {57, 7}});
  std::vector<HoughPeak> peaks;
  FindPeaks(acc, 7, &peaks);
  ASSERT_EQ(peaks.size(), 4u);
  EXPECT_EQ(peaks[0].theta_index * 10 + peaks[0].rho_bin, 0);
  // 55 and 57 are not adjacent (one bin apart): both stay. 98 beats 99.
  EXPECT_EQ(peaks[1].theta_index * 10 + peaks[1].rho_bin, 55);
  EXPECT_EQ(peaks[2].theta_index * 10 + peaks[2].rho_bin, 57);
  EXPECT_EQ(peaks[3].theta_index * 10 + peaks[3].rho_bin, 98);
  HoughPeak best;
  ASSERT_TRUE(FindBestBin(acc, 7, &best));
  EXPECT_EQ(best.theta_index * 10 + best.rho_bin, 0);
  EXPECT_FALSE(FindBestBin(HandMade({{5, 6}}), 7, &best));
}

TEST(HoughPeaks, CollectionTakesPlusMinusOneBinAndSkipsUsedPoints) {
  const HoughBinning b = PaperBinning();
  // Points at θ = π/2 (ρ = u): u = 10.2, 11.5, 9.1, 12.6, 8.4 → bins 160, 161, 159, 162, 158.
  std::vector<double> z = {0, 10, 20, 30, 40}, u = {10.2, 11.5, 9.1, 12.6, 8.4};
  HoughAccumulator acc;
  FillAccumulator(b, z, u, &acc);
  const HoughPeak peak{50, 160, 1};
  std::vector<int> points;
  CollectPeakPoints(acc, b, z, u, peak, 1, nullptr, &points);
  EXPECT_EQ(points, std::vector<int>({0, 1, 2}));
  const std::vector<uint8_t> skip = {0, 1, 0, 0, 0};
  CollectPeakPoints(acc, b, z, u, peak, 1, skip.data(), &points);
  EXPECT_EQ(points, std::vector<int>({0, 2}));
  CollectPeakPoints(acc, b, z, u, peak, 0, nullptr, &points);
  EXPECT_EQ(points, std::vector<int>({0}));
}

// CountTwoRows adds exactly one vote per point to each row, whatever the number of points
// (below and from 64, both halves, the odd one out) and however often a bin repeats.
TEST(HoughRow, TwoRowsCountEveryVoteOnce) {
  uint32_t state = 777;
  const auto next = [&state] { return state = state * 1664525u + 1013904223u; };
  for (int n = 0; n <= 300; n += n < 70 || (n > 56 && n < 76) ? 1 : 17) {  // both loops
    for (int spread : {1, 3, 40}) {
      std::vector<int16_t> a(n), b(n);
      for (int p = 0; p < n; ++p) {
        a[p] = static_cast<int16_t>(next() % spread);
        b[p] = static_cast<int16_t>(next() % spread);
      }
      std::vector<uint16_t> want_a(40, 0), want_b(40, 0), got_a(40, 0), got_b(40, 0);
      for (int p = 0; p < n; ++p) {
        ++want_a[a[p]];
        ++want_b[b[p]];
      }
      CountTwoRows(a.data(), b.data(), n, got_a.data(), got_b.data());
      ASSERT_EQ(got_a, want_a) << "n " << n << " spread " << spread;
      ASSERT_EQ(got_b, want_b) << "n " << n << " spread " << spread;
    }
  }
}

// The branch-free compaction against a plain loop, at every vector path: every length 0 … 70
// (whole groups of 8 and 32, and tails), every skip pattern of a seeded generator, bins off the
// axis, and ranges at 0.
TEST(HoughRow, CompactionTakesExactlyThePointsInRangeInOrder) {
  uint32_t state = 12345;
  const auto next = [&state] { return state = state * 1664525u + 1013904223u; };
  for (int n = 0; n <= 70; ++n) {
    for (int trial = 0; trial < 20; ++trial) {
      std::vector<int16_t> bins(n);
      std::vector<uint8_t> skip(n);
      for (int p = 0; p < n; ++p) {
        bins[p] = next() % 7 == 0 ? kRhoOutside : static_cast<int16_t>(next() % 12);
        skip[p] = next() % 4 == 0;
      }
      const int lo = static_cast<int>(next() % 6), hi = lo + static_cast<int>(next() % 4) - 1;
      const uint8_t* const skips[] = {nullptr, skip.data()};
      for (const uint8_t* s : skips) {
        std::vector<int> want;
        for (int p = 0; p < n; ++p) {
          if (bins[p] >= lo && bins[p] <= hi && !(s && s[p])) want.push_back(p);
        }
        testing::ForEachSimdLevel([&] {
          std::vector<int> got(n);
          got.resize(CompactBinsInRange(bins.data(), n, lo, hi, s, got.data()));
          ASSERT_EQ(got, want) << "n " << n << " range [" << lo << ", " << hi << "]";
        });
        if (HasFatalFailure()) return;
      }
    }
  }
}

// With the points' bounding box, RhoBinsAtTheta skips its off-axis tests where the whole
// box is on the axis: the bins and range are those of RhoBin point by point, with and without
// the box, at every vector path and θ, for boxes inside the axis, straddling its ends, and
// exactly at them, and for point counts that leave every tail length of 4, 8 and 16 lanes.
TEST(HoughRow, BoundingBoxGivesTheSameBins) {
  const Geometry g;
  HoughConfig narrow;
  narrow.rho_min_cm = -20;
  narrow.rho_max_cm = 60;
  HoughConfig fine;  // not 1 cm bins (the AVX-512 path then multiplies by 1 / bin)
  fine.rho_bin_cm = 0.7;
  const HoughBinning binnings[] = {PaperBinning(), HoughBinning(narrow, g.WidthX(), 2.8),
                                   HoughBinning(fine, g.WidthX(), 2.8)};
  uint32_t state = 99;
  const auto uniform = [&state] {
    state = state * 1664525u + 1013904223u;
    return (state >> 8) * (1.0 / 16777216.0);
  };
  int fast_rows = 0, slow_rows = 0;
  for (const HoughBinning& b : binnings) {
    for (int trial = 0; trial < 30; ++trial) {
      const int n = 1 + trial * 3;  // 1 … 88
      std::vector<double> z(n), u(n);
      for (int p = 0; p < n; ++p) {
        z[p] = 125 * uniform();
        u[p] = trial % 3 == 0 ? 30 + 10 * uniform() : 96 * uniform();
      }
      // Points exactly on the lowest ρ edge at θ = 0 (ρ = z = ρ_min is bin 0 if ≥ 0).
      if (trial % 5 == 0) z[0] = std::max(0.0, b.rho_min());
      const PointBox box(z, u);
      for (int i = b.first_theta(); i < b.end_theta(); ++i) {
        // What one point at a time gives (HoughBinning::RhoBin).
        std::vector<int16_t> want(n);
        RowBins r0{0, b.n_rho(), -1};
        for (int p = 0; p < n; ++p) {
          const int bin = b.RhoBin(i, z[p], u[p]);
          const bool in = bin >= 0 && bin < b.n_rho();
          want[p] = in ? static_cast<int16_t>(bin) : kRhoOutside;
          r0.outside += !in;
          if (in) r0.lo = std::min(r0.lo, bin), r0.hi = std::max(r0.hi, bin);
        }
        if (r0.outside == n) r0.lo = 0;
        testing::ForEachSimdLevel([&] {
          for (const PointBox* with : {static_cast<const PointBox*>(nullptr), &box}) {
            std::vector<int16_t> got(n);
            const RowBins r = RhoBinsAtTheta(b, i, z, u, got.data(), with);
            ASSERT_EQ(got, want) << "theta " << i << " trial " << trial << " box " << !!with;
            ASSERT_EQ(r.outside, r0.outside);
            ASSERT_EQ(r.lo, r0.lo);
            ASSERT_EQ(r.hi, r0.hi);
          }
        });
        if (HasFatalFailure()) return;
        (box.OnAxis(b, i) ? fast_rows : slow_rows)++;
      }
    }
  }
  EXPECT_GT(fast_rows, 1000);  // both paths are exercised
  EXPECT_GT(slow_rows, 1000);
}

// A NaN or an infinity anywhere (first, inside a pair, in the odd tail) makes the box unusable,
// so that RhoBinsAtTheta never takes its fast path with such a point.
TEST(HoughRow, BoundingBoxOfNonFinitePointsIsNeverOnTheAxis) {
  const HoughBinning b = PaperBinning();
  for (const double bad : {std::nan(""), std::numeric_limits<double>::infinity(),
                           -std::numeric_limits<double>::infinity()}) {
    for (int n = 1; n <= 7; ++n) {
      for (int at = 0; at < n; ++at) {
        for (const bool in_z : {true, false}) {
          std::vector<double> z(n, 50.0), u(n, 40.0);
          (in_z ? z : u)[at] = bad;
          const PointBox box(z, u);
          EXPECT_FALSE(box.finite) << "n " << n << " at " << at;
          EXPECT_FALSE(box.OnAxis(b, 50));
        }
      }
      const std::vector<double> z(n, 50.0), u(n, 40.0);
      EXPECT_TRUE(PointBox(z, u).OnAxis(b, 50));
      EXPECT_EQ(PointBox(z, u).z_lo, 50.0);
    }
  }
}

}  // namespace
}  // namespace sdhcal
