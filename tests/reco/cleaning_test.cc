#include "reco/cleaning.h"

#include <gtest/gtest.h>

#include "tests/reco/synthetic_events.h"

namespace sdhcal {
namespace {

using testing::AddHit;

Clusters OnePerLayer(const std::vector<int>& layers) {
  Geometry g;
  Event e;
  for (const int k : layers) AddHit(g, &e, 10, 10, k);
  ClusterScratch s;
  Clusters c;
  BuildClusters(e, g, &s, &c);
  return c;
}

std::vector<int> Layers(const Clusters& c, const std::vector<int>& ids) {
  std::vector<int> out;
  for (const int id : ids) out.push_back(c[id].layer);
  return out;
}

TEST(Cleaning, ContiguousTrackIsUntouched) {
  const Clusters c = OnePerLayer({3, 4, 5, 6, 7, 8, 9});
  std::vector<int> track = {0, 1, 2, 3, 4, 5, 6};
  EXPECT_TRUE(CleanTrack(c, CleaningConfig(), &track));
  EXPECT_EQ(track.size(), 7u);
}

TEST(Cleaning, StragglersFarAwayAreRemoved) {
  // Layers 0-7 and a pair at 20, 23: each of the pair has only one neighbour within ±3.
  const Clusters c = OnePerLayer({0, 1, 2, 3, 4, 5, 6, 7, 20, 23});
  std::vector<int> track = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9};
  EXPECT_TRUE(CleanTrack(c, CleaningConfig(), &track));
  EXPECT_EQ(Layers(c, track), std::vector<int>({0, 1, 2, 3, 4, 5, 6, 7}));
}

TEST(Cleaning, RepeatsUntilStable) {
  // 10, 13, 16, 19 in a chain: 10 and 19 have one neighbour and go in pass 1; then 13
  // and 16 have one each and go in pass 2.
  const Clusters c = OnePerLayer({0, 1, 2, 3, 4, 5, 6, 10, 13, 16, 19});
  std::vector<int> track = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
  EXPECT_TRUE(CleanTrack(c, CleaningConfig(), &track));
  EXPECT_EQ(Layers(c, track), std::vector<int>({0, 1, 2, 3, 4, 5, 6}));
}

TEST(Cleaning, TooFewClustersLeftDropsTheTrack) {
  const Clusters c = OnePerLayer({0, 1, 2, 3, 4, 5, 30, 40});
  std::vector<int> track = {0, 1, 2, 3, 4, 5, 6, 7};
  CleaningConfig paper;  // SPEC §3.6: at least 7 clusters
  paper.min_clusters = 7;
  EXPECT_FALSE(CleanTrack(c, paper, &track));
  EXPECT_EQ(track.size(), 6u);
  // The default (issue 32) keeps a track of 6.
  track = {0, 1, 2, 3, 4, 5, 6, 7};
  EXPECT_TRUE(CleanTrack(c, CleaningConfig(), &track));
  EXPECT_EQ(track.size(), 6u);
}

TEST(Cleaning, SameLayerClustersAreNotNeighboursByDefault) {
  Geometry g;
  Event e;
  for (int i = 0; i < 7; ++i) AddHit(g, &e, 5 + 10 * i, 10, 12);  // 7 clusters in one layer
  ClusterScratch s;
  Clusters c;
  BuildClusters(e, g, &s, &c);
  std::vector<int> track = {0, 1, 2, 3, 4, 5, 6};
  EXPECT_FALSE(CleanTrack(c, CleaningConfig(), &track));
  EXPECT_TRUE(track.empty());
  CleaningConfig literal;
  literal.count_same_layer = true;
  track = {0, 1, 2, 3, 4, 5, 6};
  EXPECT_TRUE(CleanTrack(c, literal, &track));
}

}  // namespace
}  // namespace sdhcal
