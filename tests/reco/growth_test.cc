#include "reco/growth.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/reco/synthetic_events.h"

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
  AddHit(f.g, &f.e, 23, 30, 15);            // 3.1 cm away: not added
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
  owner[11] = 3;  // layer 11 belongs to another track
  GrowthConfig off;
  off.enabled = false;
  std::vector<int> copy = track;
  EXPECT_EQ(GrowTrack(f.c, off, f.g.pad_pitch_cm, owner, &copy, &fit), 0);
  EXPECT_EQ(GrowTrack(f.c, GrowthConfig(), f.g.pad_pitch_cm, owner, &track, &fit), 2);
  // Layer 10, then layer 12 (within two layers of 10); 11 is owned, 13 is too big.
  EXPECT_EQ(track.back(), 12);
  EXPECT_EQ(track[10], 10);
}

}  // namespace
}  // namespace sdhcal
