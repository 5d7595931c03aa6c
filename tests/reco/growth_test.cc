#include "reco/growth.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <numbers>

#include "tests/reco/synthetic_events.h"
#include "tests/simd_levels.h"

namespace sdhcal {
namespace {

using testing::AddHit;

TEST(Growth, DistanceToLineIsPerpendicular) {
  TrackFit fit;
  fit.x = {0.0, 1.0, 0, 0, true};  // x = z: the 45° line in (z, x)
  fit.y = {0.0, 0.0, 0, 0, true};
  EXPECT_NEAR(DistanceToLine(fit, 0.0, 0.0, 0.0), 0.0, 1e-12);
  EXPECT_NEAR(DistanceToLine(fit, 1.0, 0.0, 0.0), std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(DistanceToLine(fit, 5.0, 3.0, 5.0), 3.0, 1e-12);
}

struct Fixture {
  Geometry g;
  Event e;
  Clusters c;
  void Build() {
    ClusterScratch s;
    BuildClusters(e, g, &s, &c);
  }
};

TEST(Growth, AddsNearbyUnassignedSmallClustersAndExtendsTheEnds) {
  Fixture f;
  // A beam-parallel track at pad (20, 30) in layers 10 … 40; the seed holds 10 … 20 only.
  for (int k = 10; k <= 40; ++k) AddHit(f.g, &f.e, 20, 30, k);
  AddHit(f.g, &f.e, 23, 30, 15);                                  // 3.1 cm away: not added
  for (int i = 0; i < 5; ++i) AddHit(f.g, &f.e, 40 + i, 60, 25);  // far 5-hit blob
  f.Build();
  std::vector<int> track;
  for (int c = 0; c < f.c.size(); ++c) {
    if (f.c[c].layer <= 20 && f.c[c].x_cm < 22) track.push_back(c);
  }
  ASSERT_EQ(track.size(), 11u);
  TrackFit fit = FitTrack(f.c, track, f.g.pad_pitch_cm);
  std::vector<int> owner(f.c.size(), -1);
  const int added = GrowTrack(f.c, GrowthConfig(), f.g.pad_pitch_cm, owner, &track, &fit);
  EXPECT_EQ(added, 20);  // layers 21 … 40, two layers at a time
  EXPECT_EQ(track.size(), 31u);
  EXPECT_TRUE(std::is_sorted(track.begin(), track.end()));
  for (const int c : track) EXPECT_NEAR(f.c[c].x_cm, f.g.X(20), 1e-9);
}

TEST(Growth, SkipsAssignedAndBigClustersAndCanBeSwitchedOff) {
  Fixture f;
  for (int k = 0; k <= 12; ++k) AddHit(f.g, &f.e, 50, 50, k);
  for (int i = 0; i < 5; ++i) AddHit(f.g, &f.e, 48 + i, 50, 13);  // 5 hits on the line
  f.Build();
  std::vector<int> track = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9};  // layers 0 … 9
  TrackFit fit = FitTrack(f.c, track, f.g.pad_pitch_cm);
  std::vector<int> owner(f.c.size(), -1);
  owner[11] = 0;  // layer 11 belongs to another track (the first: index 0)
  GrowthConfig off;
  off.enabled = false;
  std::vector<int> copy = track;
  EXPECT_EQ(GrowTrack(f.c, off, f.g.pad_pitch_cm, owner, &copy, &fit), 0);
  testing::ForEachSimdLevel([&] {
    std::vector<int> grown = track;
    TrackFit grown_fit = fit;
    EXPECT_EQ(GrowTrack(f.c, GrowthConfig(), f.g.pad_pitch_cm, owner, &grown, &grown_fit), 2);
    // Layer 10, then layer 12 (within two layers of 10); 11 is owned, 13 is too big.
    EXPECT_EQ(grown.back(), 12);
    EXPECT_EQ(grown[10], 10);
  });
}

// Growth's first pass takes exactly the clusters that DistanceToLine puts within the limit,
// on steep lines and with clusters a hair's breadth either side of it (its quick in-plane
// test must never leave one out).
TEST(Growth, TakesExactlyTheClustersWithinTheDistanceOfSteepLines) {
  const Geometry g;
  const GrowthConfig config = [] {
    GrowthConfig c;
    c.max_iterations = 1;
    return c;
  }();
  uint64_t state = 777;
  const auto uniform = [&state] {  // [0, 1)
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(state >> 11) * 0x1.0p-53;
  };
  const double offsets[] = {-1e-7, -1e-13, 0.0, 1e-13, 1e-7};
  for (int trial = 0; trial < 40; ++trial) {
    TrackFit fit;
    // A third of the lines have no y slope, with offsets along x, and a third no x slope,
    // with offsets along y: offsets along the line's slope are where the quick test is tight.
    const int kind = trial % 3;
    fit.x = {40 + 20 * uniform(), kind == 1 ? 0.0 : 6 * uniform() - 3, 0, 10, true};
    fit.y = {40 + 20 * uniform(), kind == 0 ? 0.0 : 6 * uniform() - 3, 0, 10, true};
    const double d[3] = {fit.x.slope, fit.y.slope, 1.0};
    const double d_norm = std::sqrt(d[0] * d[0] + d[1] * d[1] + 1.0);
    Clusters clusters;
    for (int k = 0; k < g.n_layers; ++k) {
      clusters.layer_begin.push_back(clusters.size());
      for (int j = 0; j < 20; ++j) {
        // An in-plane offset at angle phi whose 3D distance is max · (1 + offset), or random.
        const double pi = std::numbers::pi;
        const double phi = kind == 2 ? 2 * pi * uniform() : kind * pi / 2 + (j % 2) * pi;
        const double e[3] = {std::cos(phi), std::sin(phi), 0.0};
        const double cx = e[1] * d[2] - e[2] * d[1], cy = e[2] * d[0] - e[0] * d[2],
                     cz = e[0] * d[1] - e[1] * d[0];
        const double per_unit = std::sqrt(cx * cx + cy * cy + cz * cz) / d_norm;
        const double distance = j < 15 ? config.max_distance_cm * (1 + offsets[j % 5])
                                       : 3 * config.max_distance_cm * uniform();
        Cluster c;
        c.layer = k;
        c.z_cm = g.Z(k);
        c.x_cm = fit.x.At(c.z_cm) + e[0] * distance / per_unit;
        c.y_cm = fit.y.At(c.z_cm) + e[1] * distance / per_unit;
        c.n_hits = 1;
        c.size_i = c.size_j = 1;
        clusters.clusters.push_back(c);
      }
    }
    clusters.layer_begin.push_back(clusters.size());
    // The track: one cluster of layer 2 and one of layer 45, so that every layer is searched,
    // and every third cluster of layers 10–19 (members in every lane of the 8-cluster tests,
    // several in one test, near the line or not), which growth must leave out.
    std::vector<int> track = {clusters.layer_begin[2]};
    for (int c = clusters.layer_begin[10]; c < clusters.layer_begin[20]; ++c) {
      if (c % 3 == trial % 3) track.push_back(c);
    }
    track.push_back(clusters.layer_begin[45]);
    std::vector<bool> member(clusters.size(), false);
    for (const int c : track) member[c] = true;
    std::vector<int> want;
    for (int c = 0; c < clusters.size(); ++c) {
      const Cluster& cl = clusters[c];
      if (!member[c] && DistanceToLine(fit, cl.x_cm, cl.y_cm, cl.z_cm) <= config.max_distance_cm) {
        want.push_back(c);
      }
    }
    // Without and with the column copies (as BuildClusters makes them, which the AVX-512
    // path reads), at every vector path.
    for (const bool columns : {false, true}) {
      if (columns) {
        for (const Cluster& cl : clusters.clusters) {
          clusters.x_cm.push_back(cl.x_cm);
          clusters.y_cm.push_back(cl.y_cm);
          clusters.z_cm.push_back(cl.z_cm);
          clusters.n_hits.push_back(cl.n_hits);
        }
      }
      testing::ForEachSimdLevel([&] {
        const std::vector<int> owner(clusters.size(), -1);
        std::vector<int> grown = track;
        TrackFit grown_fit = fit;
        GrowTrack(clusters, config, g.pad_pitch_cm, owner, &grown, &grown_fit);
        std::vector<int> added;
        for (const int c : grown) {
          if (!member[c]) added.push_back(c);
        }
        ASSERT_EQ(grown.size(), track.size() + added.size()) << "a member lost or repeated";
        ASSERT_EQ(added, want) << "trial " << trial << " columns " << columns;
      });
      if (HasFatalFailure()) return;
    }
    ASSERT_GT(want.size(), 100u);  // the boundary cases are really there
  }
}

}  // namespace
}  // namespace sdhcal
