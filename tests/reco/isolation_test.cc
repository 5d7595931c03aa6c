#include "reco/isolation.h"

#include <gtest/gtest.h>

#include "tests/reco/synthetic_events.h"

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
  // Cluster order in the layer is input order: (20,20), (23,20), (26,20), (23,23).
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
  AddHit(g, &e, 44, 44, 5);
  EXPECT_EQ(Isolated(e), std::vector<int>({0, 1, 2, 3}));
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

}  // namespace
}  // namespace sdhcal
