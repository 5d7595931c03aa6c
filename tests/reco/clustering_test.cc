#include "reco/clustering.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "tests/reco/synthetic_events.h"

namespace sdhcal {
namespace {

using testing::AddHit;

Clusters Build(const Event& e, const Geometry& g = Geometry()) {
  ClusterScratch s;
  Clusters out;
  BuildClusters(e, g, &s, &out);
  return out;
}

TEST(Clustering, CornerAndEdgeNeighboursJoinGapsSeparate) {
  Geometry g;
  Event e;
  AddHit(g, &e, 10, 10, 3);
  AddHit(g, &e, 11, 11, 3);  // corner neighbour of (10,10)
  AddHit(g, &e, 12, 11, 3);  // edge neighbour of (11,11)
  AddHit(g, &e, 14, 11, 3);  // one empty pad away: a new cluster
  AddHit(g, &e, 10, 10, 4);  // same pad, next layer: separate
  const Clusters c = Build(e, g);
  ASSERT_EQ(c.size(), 3);
  EXPECT_EQ(c[0].layer, 3);
  EXPECT_EQ(c[0].n_hits, 3);
  EXPECT_EQ(c[0].size_i, 3);
  EXPECT_EQ(c[0].size_j, 2);
  EXPECT_NEAR(c[0].x_cm, g.X(11.0), 1e-12);
  EXPECT_NEAR(c[0].y_cm, g.Y(32.0 / 3.0), 1e-12);
  EXPECT_NEAR(c[0].z_cm, g.Z(3), 1e-12);
  EXPECT_EQ(c[1].n_hits, 1);
  EXPECT_NEAR(c[1].x_cm, g.X(14), 1e-12);
  EXPECT_EQ(c[2].layer, 4);
  EXPECT_EQ(c.layer_begin[3], 0);
  EXPECT_EQ(c.layer_begin[4], 2);
  EXPECT_EQ(c.layer_begin[5], 3);
  EXPECT_EQ(c.LayerBegin(48), 3);
}

TEST(Clustering, HitIndicesAndThresholdCountsCoverEveryHitOnce) {
  Geometry g;
  Event e;
  // A U shape whose arms only connect at the bottom: found as one cluster from any seed.
  for (int j = 20; j < 25; ++j) AddHit(g, &e, 30, j, 0, 1);
  for (int j = 20; j < 25; ++j) AddHit(g, &e, 34, j, 0, 3);
  for (int i = 31; i < 34; ++i) AddHit(g, &e, i, 20, 0, 2);
  AddHit(g, &e, 0, 0, 47, 1);   // corner pad of the last layer
  AddHit(g, &e, 95, 95, 47, 2); // opposite corner
  const Clusters c = Build(e, g);
  ASSERT_EQ(c.size(), 3);
  EXPECT_EQ(c[0].n_hits, 13);
  EXPECT_EQ(c[0].n_threshold[0], 5);
  EXPECT_EQ(c[0].n_threshold[1], 3);
  EXPECT_EQ(c[0].n_threshold[2], 5);
  EXPECT_EQ(c[0].size_i, 5);
  EXPECT_EQ(c[0].size_j, 5);
  std::vector<int> seen(e.hits.size(), 0);
  for (const int h : c.hit_index) ++seen[h];
  for (const int s : seen) EXPECT_EQ(s, 1);
  EXPECT_EQ(c[1].n_hits, 1);
  EXPECT_EQ(c[2].n_hits, 1);
}

TEST(Clustering, ReusedScratchGivesTheSameAnswer) {
  Geometry g;
  ClusterScratch s;
  Clusters a, b;
  Event e1, e2;
  for (int i = 0; i < 96; i += 2) AddHit(g, &e1, i, i, i % 48);
  AddHit(g, &e2, 5, 5, 1);
  AddHit(g, &e2, 6, 6, 1);
  BuildClusters(e1, g, &s, &a);
  BuildClusters(e2, g, &s, &b);
  ASSERT_EQ(b.size(), 1);
  EXPECT_EQ(b[0].n_hits, 2);
  BuildClusters(e1, g, &s, &b);
  ASSERT_EQ(a.size(), b.size());
  for (int c = 0; c < a.size(); ++c) EXPECT_EQ(a[c].x_cm, b[c].x_cm);
}

TEST(Clustering, EmptyEventAndOutOfGeometryHit) {
  Geometry g;
  Event e;
  EXPECT_EQ(Build(e, g).size(), 0);
  Geometry small = g;
  small.n_pads_x = 10;
  AddHit(g, &e, 50, 5, 0);
  ClusterScratch s;
  Clusters out;
  EXPECT_THROW(BuildClusters(e, small, &s, &out), std::invalid_argument);
}

}  // namespace
}  // namespace sdhcal
