#include "reco/trim.h"

#include <gtest/gtest.h>

#include "reco/growth.h"
#include "reco/reco_config.h"
#include "tests/reco/synthetic_events.h"

namespace sdhcal {
namespace {

using testing::AddHit;

// A beam-parallel track at pad (20, 30) in layers 0 … 19 plus a foreign cluster 3.1 cm off
// the line (pad 23 in layer 12). The fit through all of them is pulled by it.
struct TrimFixture {
  Geometry g;
  Event e;
  Clusters c;
  std::vector<int> track;
  TrimFixture() {
    for (int k = 0; k < 20; ++k) AddHit(g, &e, 20, 30, k);
    AddHit(g, &e, 23, 30, 12);
    ClusterScratch s;
    BuildClusters(e, g, &s, &c);
    for (int i = 0; i < c.size(); ++i) track.push_back(i);
  }
};

TEST(Trim, DropsFarClustersAndRefits) {
  TrimFixture f;
  ASSERT_EQ(f.track.size(), 21u);  // the 20 on the line and the one at pad 23
  TrackFit fit = FitTrack(f.c, f.track, f.g.pad_pitch_cm);
  ASSERT_TRUE(fit.ok());
  EXPECT_GT(std::abs(fit.x.At(0.0) - f.g.X(20)), 0.01);  // pulled by the outlier
  TrimConfig config;
  config.max_distance_cm = 1.5;
  EXPECT_EQ(TrimTrack(f.c, config, f.g.pad_pitch_cm, &f.track, &fit), 1);
  ASSERT_EQ(f.track.size(), 20u);
  for (const int id : f.track) EXPECT_NEAR(f.c[id].x_cm, f.g.X(20), 1e-9);
  EXPECT_TRUE(std::is_sorted(f.track.begin(), f.track.end()));
  // The refit is the line itself.
  EXPECT_NEAR(fit.x.At(0.0), f.g.X(20), 1e-9);
  EXPECT_NEAR(fit.x.slope, 0.0, 1e-12);
}

TEST(Trim, OffInThePaperRecipeAndKeepsNearClusters) {
  TrimFixture f;
  TrackFit fit = FitTrack(f.c, f.track, f.g.pad_pitch_cm);
  const std::vector<int> before = f.track;
  EXPECT_EQ(TrimTrack(f.c, RecoConfig::Paper().trim, f.g.pad_pitch_cm, &f.track, &fit), 0);
  EXPECT_EQ(f.track, before);
  TrimConfig wide;
  wide.max_distance_cm = 4.0;  // the outlier is 3.1 cm off: kept
  EXPECT_EQ(TrimTrack(f.c, wide, f.g.pad_pitch_cm, &f.track, &fit), 0);
  EXPECT_EQ(f.track, before);
}

}  // namespace
}  // namespace sdhcal

namespace sdhcal {
namespace {

// A beam-parallel track of single pads in layers 5 … 20 whose end clusters (layers 5 and 20)
// have 3 pads: the large end clusters of a line running into another particle's hits.
struct EndFixture {
  Geometry g;
  Event e;
  Clusters c;
  std::vector<int> track;
  EndFixture() {
    for (int k = 5; k <= 20; ++k) AddHit(g, &e, 20, 30, k);
    for (int k : {5, 20}) {
      AddHit(g, &e, 21, 30, k);
      AddHit(g, &e, 20, 31, k);
    }
    ClusterScratch s;
    BuildClusters(e, g, &s, &c);
    for (int i = 0; i < c.size(); ++i) track.push_back(i);
  }
};

TEST(Trim, EndTrimmingDropsLargeEndClustersInsideTheDetector) {
  EndFixture f;
  ASSERT_EQ(f.track.size(), 16u);
  TrimConfig ends;  // the defaults: distance 0.75 cm (nothing is that far), ends > 1 hit
  TrackFit fit = FitTrack(f.c, f.track, f.g.pad_pitch_cm);
  EXPECT_EQ(TrimTrack(f.c, ends, f.g.pad_pitch_cm, &f.track, &fit, 6, 47), 2);
  ASSERT_EQ(f.track.size(), 14u);
  EXPECT_EQ(f.c[f.track.front()].layer, 6);
  EXPECT_EQ(f.c[f.track.back()].layer, 19);
  EXPECT_TRUE(fit.ok());
}

TEST(Trim, EndTrimmingKeepsAFaceEndAndTheMinimumLength) {
  EndFixture f;
  TrimConfig ends;
  TrackFit fit = FitTrack(f.c, f.track, f.g.pad_pitch_cm);
  // Layer 20 as the detector's last layer: the particle left there, its end is kept.
  EXPECT_EQ(TrimTrack(f.c, ends, f.g.pad_pitch_cm, &f.track, &fit, 6, 20), 1);
  EXPECT_EQ(f.c[f.track.back()].layer, 20);
  // Never below the minimum: a 16-cluster minimum keeps all 16.
  EndFixture g;
  fit = FitTrack(g.c, g.track, g.g.pad_pitch_cm);
  EXPECT_EQ(TrimTrack(g.c, ends, g.g.pad_pitch_cm, &g.track, &fit, 16, 47), 0);
  EXPECT_EQ(g.track.size(), 16u);
}

}  // namespace
}  // namespace sdhcal
