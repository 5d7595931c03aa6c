#include "reco/second_transform.h"

#include <gtest/gtest.h>

#include "tests/reco/synthetic_events.h"

namespace sdhcal {
namespace {

using testing::AddHit;

struct ZyFixture {
  Geometry g;
  Clusters clusters;
  HoughBinning zy{HoughConfig(), g.WidthY(), g.layer_pitch_cm};
  explicit ZyFixture(const Event& e) {
    ClusterScratch s;
    BuildClusters(e, g, &s, &clusters);
  }
  std::vector<int> All() const {
    std::vector<int> v(clusters.size());
    for (int c = 0; c < clusters.size(); ++c) v[c] = c;
    return v;
  }
};

TEST(SecondTransform, AlignedInZyKeepsAllClusters) {
  Geometry g;
  Event e;
  for (int k = 0; k < 10; ++k) AddHit(g, &e, 30, 40 + k / 3, k);
  ZyFixture s(e);
  std::vector<int> track = s.All();
  SecondTransformScratch scratch;
  HoughPeak peak;
  ASSERT_TRUE(ConfirmInZY(s.clusters, s.zy, HoughConfig(), &track, &scratch, &peak));
  EXPECT_EQ(track.size(), 10u);
  EXPECT_GE(peak.votes, 7);
}

TEST(SecondTransform, ScatteredYIsRejected) {
  Geometry g;
  Event e;
  const int y[10] = {10, 70, 30, 85, 5, 55, 40, 90, 20, 65};
  for (int k = 0; k < 10; ++k) AddHit(g, &e, 30, y[k], k);
  ZyFixture s(e);
  std::vector<int> track = s.All();
  SecondTransformScratch scratch;
  HoughPeak peak;
  EXPECT_FALSE(ConfirmInZY(s.clusters, s.zy, HoughConfig(), &track, &scratch, &peak));
  EXPECT_EQ(track.size(), 10u);  // unchanged
}

TEST(SecondTransform, KeepsOnlyTheAlignedSubset) {
  Geometry g;
  Event e;
  for (int k = 0; k < 12; ++k) AddHit(g, &e, 30, (k % 4 == 3) ? 80 - 5 * k : 20, k);
  ZyFixture s(e);
  std::vector<int> track = s.All();
  SecondTransformScratch scratch;
  HoughPeak peak;
  ASSERT_TRUE(ConfirmInZY(s.clusters, s.zy, HoughConfig(), &track, &scratch, &peak));
  ASSERT_EQ(track.size(), 9u);
  for (const int c : track) EXPECT_NE(s.clusters[c].layer % 4, 3);
  EXPECT_EQ(peak.theta_index, 50);  // y constant along z: θ′ = π/2
}

TEST(SecondTransform, OneLayerIsVetoed) {
  // Ten clusters in one layer share the θ′ = 0 bin; the veto keeps them from confirming.
  Geometry g;
  Event e;
  for (int j = 0; j < 10; ++j) AddHit(g, &e, 30, 5 + 3 * j, 7);
  ZyFixture s(e);
  std::vector<int> track = s.All();
  SecondTransformScratch scratch;
  HoughPeak peak;
  EXPECT_FALSE(ConfirmInZY(s.clusters, s.zy, HoughConfig(), &track, &scratch, &peak));
  HoughConfig no_veto;
  no_veto.in_layer_veto = false;
  const HoughBinning zy(no_veto, g.WidthY(), g.layer_pitch_cm);
  EXPECT_TRUE(ConfirmInZY(s.clusters, zy, no_veto, &track, &scratch, &peak));
  EXPECT_EQ(peak.theta_index, 0);
}

}  // namespace
}  // namespace sdhcal
