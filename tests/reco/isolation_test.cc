#include "reco/isolation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>

#include "reco/reference/clustering.h"
#include "tests/reco/simulated_samples.h"
#include "tests/reco/synthetic_events.h"
#include "tests/simd_levels.h"

namespace sdhcal {
namespace {

using testing::AddHit;

std::vector<int> Isolated(const Event& e, const IsolationConfig& config = {}) {
  Geometry g;
  ClusterScratch s;
  Clusters c;
  BuildClusters(e, g, &s, &c);
  std::vector<int> out;
  SelectIsolated(c, config, &out);
  return out;
}

TEST(Isolation, SmallLoneClusterIsKeptFiveHitsIsNot) {
  Geometry g;
  Event e;
  for (int i = 0; i < 4; ++i) AddHit(g, &e, 10 + i, 10, 0);  // 4 hits: kept
  for (int i = 0; i < 5; ++i) AddHit(g, &e, 60 + i, 60, 0);  // 5 hits: not a candidate
  EXPECT_EQ(Isolated(e), std::vector<int>({0}));
}

TEST(Isolation, TwoNeighboursAllowedThreeNot) {
  Geometry g;
  Event e;
  // Pads 3 apart (3.12 cm) along x: the middle one has two neighbours within 5 cm.
  AddHit(g, &e, 20, 20, 0);
  AddHit(g, &e, 23, 20, 0);
  AddHit(g, &e, 26, 20, 0);
  EXPECT_EQ(Isolated(e).size(), 3u);
  AddHit(g, &e, 23, 23, 0);  // a third neighbour of (23,20); (20,20),(26,20) get 2 each
  const std::vector<int> kept = Isolated(e);
  // Clusters are numbered in (j, i) order: (20,20), (23,20), (26,20), (23,23).
  // (23,20) and (23,23) now have three neighbours each; the outer two have two.
  EXPECT_EQ(kept, std::vector<int>({0, 2}));
}

TEST(Isolation, WindowIsStrictFiveCentimetres) {
  Geometry g;
  Event e;
  AddHit(g, &e, 40, 40, 5);
  // Three clusters 5 pads (5.2 cm) away: outside the square.
  AddHit(g, &e, 45, 40, 5);
  AddHit(g, &e, 35, 40, 5);
  AddHit(g, &e, 40, 45, 5);
  EXPECT_EQ(Isolated(e).size(), 4u);
  // A fourth one 4 pads away diagonally (4.16 cm in both) is inside the square of the
  // centre and of (45,40) and (40,45): it has three neighbours, the others at most two.
  // Clusters are numbered in (j, i) order: (35,40), (40,40), (45,40), (44,44), (40,45).
  AddHit(g, &e, 44, 44, 5);
  EXPECT_EQ(Isolated(e), std::vector<int>({0, 1, 2, 4}));
}

TEST(Isolation, DenseNeighbourVetoesOnlyAboveFiveHits) {
  Geometry g;
  Event e;
  AddHit(g, &e, 50, 50, 2);
  for (int i = 0; i < 5; ++i) AddHit(g, &e, 52 + i, 52, 2);  // 5-hit neighbour: no veto
  EXPECT_EQ(Isolated(e), std::vector<int>({0}));
  AddHit(g, &e, 52, 53, 2);  // the neighbour now has 6 hits
  EXPECT_TRUE(Isolated(e).empty());
}

TEST(Isolation, OtherLayersDoNotCount) {
  Geometry g;
  Event e;
  AddHit(g, &e, 10, 10, 1);
  for (int k = 0; k < 48; k += 2) {
    for (int i = 0; i < 8; ++i) AddHit(g, &e, 8 + i, 10, k);  // big clusters in even layers
  }
  const std::vector<int> kept = Isolated(e);
  ASSERT_EQ(kept.size(), 1u);
}

TEST(Isolation, ConfigIsHonoured) {
  Geometry g;
  Event e;
  AddHit(g, &e, 20, 20, 0);
  AddHit(g, &e, 23, 20, 0);
  IsolationConfig strict;
  strict.max_neighbours = 0;
  EXPECT_TRUE(Isolated(e, strict).empty());
  strict.half_window_cm = 3.0;
  EXPECT_EQ(Isolated(e, strict).size(), 2u);
}

// Configurations around the paper's: windows that are smaller, larger, infinite or NaN,
// no neighbour allowed, every cluster dense, every cluster small, an int-max count.
std::vector<IsolationConfig> OracleConfigs() {
  std::vector<IsolationConfig> configs(8);
  configs[1].half_window_cm = 3.0;
  configs[2].half_window_cm = 12.0;
  configs[2].max_neighbours = 5;
  configs[3].max_neighbours = 0;
  configs[3].dense_neighbour_hits = 0;
  configs[4].max_hits = 1000;
  configs[4].dense_neighbour_hits = 2;
  configs[5].half_window_cm = std::numeric_limits<double>::infinity();
  configs[5].max_neighbours = std::numeric_limits<int>::max();
  configs[6].half_window_cm = std::numeric_limits<double>::quiet_NaN();
  configs[7].max_neighbours = -1;
  return configs;
}

// At each SIMD level (the AVX-512 loop reads the column copies when they are there).
void ExpectSameAsReference(const Clusters& clusters, const std::string& what) {
  std::vector<int> fast, ref;
  for (const IsolationConfig& config : OracleConfigs()) {
    reference::SelectIsolated(clusters, config, &ref);
    testing::ForEachSimdLevel([&] {
      SelectIsolated(clusters, config, &fast);
      ASSERT_EQ(fast, ref) << what << ", window " << config.half_window_cm << ", max "
                           << config.max_neighbours;
    });
  }
}

TEST(IsolationOracle, SimulatedShowersMatchTheReference) {
  const Geometry g;
  ClusterScratch s;
  Clusters clusters;
  const int events = testing::ForEachSimulatedEvent(
      g, {{"pi-", 10}, {"pi-", 40}, {"pi-", 80}, {"e-", 50}, {"mu-", 40}}, 1820, 24,
      [&](const Event& event, const std::string& what) {
        BuildClusters(event, g, &s, &clusters);
        ExpectSameAsReference(clusters, what);
      });
  EXPECT_EQ(events, 120);
}

// Hand-made cluster sets: random barycentres on and off the pad grid (a few NaN, infinite
// or huge), exact ties at the window's edge, pairs just inside it, clusters at the same
// place, layers of 0 … 300 clusters (the largest take the plain loop), odd and even sizes.
TEST(IsolationOracle, RandomClusterSetsMatchTheReference) {
  std::mt19937_64 rng(1821);
  const Geometry g;
  for (int trial = 0; trial < 60; ++trial) {
    Clusters c;
    const int n_layers = 1 + static_cast<int>(rng() % 6);
    for (int k = 0; k < n_layers; ++k) {
      c.layer_begin.push_back(c.size());
      const int m = trial % 10 == 9 && k == 0 ? 250 + static_cast<int>(rng() % 60)
                                              : static_cast<int>(rng() % 40);
      const double spread = 5.0 + static_cast<double>(rng() % 60);
      for (int d = 0; d < m; ++d) {
        Cluster cl;
        cl.layer = k;
        cl.n_hits = 1 + static_cast<int>(rng() % 9);
        switch (rng() % 4) {
          case 0:  // on a pad centre
            cl.x_cm = g.X(static_cast<double>(rng() % 96));
            cl.y_cm = g.Y(static_cast<double>(rng() % 96));
            break;
          case 1:  // anywhere near the shower axis
            cl.x_cm = 50 + spread * (static_cast<double>(rng() % 10000) / 10000 - 0.5);
            cl.y_cm = 50 + spread * (static_cast<double>(rng() % 10000) / 10000 - 0.5);
            break;
          case 2:  // one window away from the previous one, just inside, or on top of it
            if (d > 0) {
              const double offsets[] = {5.0, 5.0 * (1 - 1e-12), 0.0};
              cl.x_cm = c.clusters.back().x_cm + offsets[rng() % 3];
              cl.y_cm = c.clusters.back().y_cm - offsets[rng() % 3];
              break;
            }
            [[fallthrough]];
          default:  // a barycentre of a few pads, or off the detector
            cl.x_cm = g.X(static_cast<double>(rng() % 400) / 3.0) - (rng() % 3 ? 0 : 40);
            cl.y_cm = g.Y(static_cast<double>(rng() % 400) / 7.0);
        }
        if (rng() % 64 == 0) {  // not a barycentre BuildClusters gives, still compared alike
          const double odd[] = {std::numeric_limits<double>::quiet_NaN(),
                                std::numeric_limits<double>::infinity(), -1e300, 1e17};
          (rng() % 2 ? cl.x_cm : cl.y_cm) = odd[rng() % 4];
        }
        c.clusters.push_back(cl);
      }
    }
    c.layer_begin.push_back(c.size());
    if (trial % 2 == 1) {  // the column copies BuildClusters fills
      for (const Cluster& cl : c.clusters) {
        c.x_cm.push_back(cl.x_cm);
        c.y_cm.push_back(cl.y_cm);
        c.z_cm.push_back(cl.z_cm);
        c.n_hits.push_back(cl.n_hits);
      }
    }
    ExpectSameAsReference(c, "trial " + std::to_string(trial));
    if (HasFatalFailure()) return;
  }
  ExpectSameAsReference(Clusters(), "no layers");
}

}  // namespace
}  // namespace sdhcal
