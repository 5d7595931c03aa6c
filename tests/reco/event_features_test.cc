#include "reco/event_features.h"

#include <gtest/gtest.h>

#include "tests/reco/synthetic_events.h"

namespace sdhcal {
namespace {

using testing::AddHit;

TEST(EventFeatures, CountsByThresholdAndTrackHits) {
  Geometry g;
  Event e;
  e.run = 7;
  e.event = 42;
  AddHit(g, &e, 1, 1, 0, 1);
  AddHit(g, &e, 2, 1, 0, 2);  // same cluster as (1,1)
  AddHit(g, &e, 9, 9, 0, 3);
  AddHit(g, &e, 20, 20, 3, 3);
  AddHit(g, &e, 40, 40, 4, 1);
  ClusterScratch s;
  Clusters c;
  BuildClusters(e, g, &s, &c);
  ASSERT_EQ(c.size(), 4);
  const std::vector<int> track_clusters = {0, 2};  // {(1,1),(2,1)} and (20,20,3)
  const EventFeatures f = ComputeEventFeatures(e, c, track_clusters, 1, 3);
  EXPECT_EQ(f.run, 7);
  EXPECT_EQ(f.event, 42u);
  EXPECT_EQ(f.nhit, 5);
  EXPECT_EQ(f.n1, 2);
  EXPECT_EQ(f.n2, 1);
  EXPECT_EQ(f.n3, 2);
  EXPECT_EQ(f.nht, 3);
  EXPECT_EQ(f.nht1, 1);
  EXPECT_EQ(f.nht2, 1);
  EXPECT_EQ(f.nht3, 1);
  EXPECT_EQ(f.n1_prime(), 1);
  EXPECT_EQ(f.n3_prime(), 1);
  EXPECT_EQ(f.ntracks, 1);
  EXPECT_EQ(f.shower_start, 3);
}

// A threshold outside 1 … 3 counts as the nearest of them, as in the clusters' counts.
TEST(EventFeatures, ThresholdsOutsideOneToThreeAreClamped) {
  Geometry g;
  Event e;
  const int thresholds[] = {0, 1, 2, 3, 4, 255, 2, 0};
  for (int h = 0; h < 8; ++h) AddHit(g, &e, 3 * h, 5, h % 3, thresholds[h]);
  ClusterScratch s;
  Clusters c;
  BuildClusters(e, g, &s, &c);
  const EventFeatures f = ComputeEventFeatures(e, c, {}, 0, -1);
  EXPECT_EQ(f.nhit, 8);
  EXPECT_EQ(f.n1, 3);  // 0, 1, 0
  EXPECT_EQ(f.n2, 2);
  EXPECT_EQ(f.n3, 3);  // 3, 4, 255
  int clustered[3] = {0, 0, 0};
  for (const Cluster& cl : c.clusters) {
    for (int t = 0; t < 3; ++t) clustered[t] += cl.n_threshold[t];
  }
  EXPECT_EQ(clustered[0], f.n1);
  EXPECT_EQ(clustered[1], f.n2);
  EXPECT_EQ(clustered[2], f.n3);
}

}  // namespace
}  // namespace sdhcal
