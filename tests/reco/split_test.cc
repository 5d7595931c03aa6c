// Gap splitting (reco/split.h) on hand-made lines with known answers.
#include "reco/split.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "tests/reco/synthetic_events.h"

namespace sdhcal {
namespace {

using testing::AddHit;

// Clusters of a beam-parallel line at pad (40, 40) in layers 0 … 30 except `missing`, plus
// the extra hits; `track` holds the line's clusters (not the extras).
struct Line {
  Geometry g;
  Event e;
  Clusters c;
  std::vector<int> track;
  Line(std::vector<int> missing, std::vector<std::array<int, 3>> extra = {}) {
    for (int k = 0; k <= 30; ++k) {
      if (std::find(missing.begin(), missing.end(), k) == missing.end()) AddHit(g, &e, 40, 40, k);
    }
    for (const auto& h : extra) AddHit(g, &e, h[0], h[1], h[2]);
    ClusterScratch s;
    BuildClusters(e, g, &s, &c);
    for (int i = 0; i < c.size(); ++i) {
      if (std::abs(c[i].x_cm - g.X(40)) < 1e-9 && std::abs(c[i].y_cm - g.Y(40)) < 1e-9) {
        track.push_back(i);
      }
    }
  }
  std::vector<std::vector<int>> Split(const SplitConfig& config = SplitConfig(), int min = 6) {
    std::vector<std::vector<int>> pieces;
    std::vector<int> t = track;
    SplitAtGaps(c, config, min, &t, &pieces);
    return pieces;
  }
};

TEST(Split, AnEmptyGapOfAnInefficientLayerStaysInOneTrack) {
  Line line({15});
  ASSERT_EQ(line.track.size(), 30u);
  const auto pieces = line.Split();
  ASSERT_EQ(pieces.size(), 1u);
  EXPECT_EQ(pieces[0], line.track);
  // Two empty layers in a row: still one track (max_gap_layers = 2).
  EXPECT_EQ(Line({15, 16}).Split().size(), 1u);
}

TEST(Split, AGapWithHitsNextToTheLineSplits) {
  // A 4-pad cluster 1 pad off the line in the missing layer: a vertex's products.
  Line line({15}, {{41, 40, 15}, {42, 40, 15}, {41, 41, 15}, {42, 41, 15}});
  const auto pieces = line.Split();
  ASSERT_EQ(pieces.size(), 2u);
  EXPECT_EQ(pieces[0].size(), 15u);  // layers 0 … 14
  EXPECT_EQ(pieces[1].size(), 15u);  // layers 16 … 30
  // Hits 3 cm away are not next to the line (radius 2 cm).
  EXPECT_EQ(Line({15}, {{43, 40, 15}}).Split().size(), 1u);
}

TEST(Split, ALongGapAlwaysSplitsAndShortPiecesAreDropped) {
  EXPECT_EQ(Line({10, 11, 12}).Split().size(), 2u);
  // Layers 0 … 4 (5 clusters) before the gap: below the minimum of 6, dropped.
  const auto pieces = Line({5, 6, 7}).Split();
  ASSERT_EQ(pieces.size(), 1u);
  EXPECT_EQ(pieces[0].size(), 23u);  // layers 8 … 30
}

TEST(Split, OffGivesTheTrackBack) {
  Line line({10, 11, 12});
  SplitConfig off;
  off.enabled = false;
  const auto pieces = line.Split(off);
  ASSERT_EQ(pieces.size(), 1u);
  EXPECT_EQ(pieces[0], line.track);
}

}  // namespace
}  // namespace sdhcal
