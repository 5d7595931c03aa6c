#include "core/geometry.h"

#include <gtest/gtest.h>

namespace sdhcal {
namespace {

TEST(GeometryTest, DefaultsAreSdhcal2012) {
  const Geometry g;
  EXPECT_EQ(g.n_layers, 48);
  EXPECT_EQ(g.n_pads_x, 96);
  EXPECT_EQ(g.n_pads_y, 96);
  EXPECT_DOUBLE_EQ(g.pad_pitch_cm, 1.0408);
  EXPECT_DOUBLE_EQ(g.layer_pitch_cm, 2.6131);
  EXPECT_EQ(g.AsicsPerLayer(), 144);
  EXPECT_NEAR(g.LayerLambda(), 0.119, 0.0005);  // SPEC §2: 0.119 λ_I per layer
  EXPECT_NEAR(g.LayerX0(), 1.14, 0.005);        // and 1.14 X0
}

TEST(GeometryTest, CornerPadsMapToPadCentres) {
  const Geometry g;
  EXPECT_DOUBLE_EQ(g.X(0), 0.5 * 1.0408);
  EXPECT_DOUBLE_EQ(g.Y(0), 0.5 * 1.0408);
  EXPECT_DOUBLE_EQ(g.X(95), 95.5 * 1.0408);
  EXPECT_DOUBLE_EQ(g.Y(95), 95.5 * 1.0408);
  EXPECT_DOUBLE_EQ(g.Z(0), 0.0);
  EXPECT_DOUBLE_EQ(g.Z(47), 47 * 2.6131);
  EXPECT_NEAR(g.WidthX(), 99.9168, 1e-9);
}

TEST(GeometryTest, AsicIndicesAreRowMajorEightByEight) {
  const Geometry g;
  EXPECT_EQ(g.Asic(0, 0), 0);
  EXPECT_EQ(g.Asic(7, 7), 0);
  EXPECT_EQ(g.Asic(8, 0), 1);
  EXPECT_EQ(g.Asic(95, 0), 11);
  EXPECT_EQ(g.Asic(0, 8), 12);
  EXPECT_EQ(g.Asic(0, 95), 132);
  EXPECT_EQ(g.Asic(95, 95), 143);
  EXPECT_EQ(g.Asic(17, 40), 5 * 12 + 2);
}

TEST(GeometryTest, ContainsRejectsOutOfRange) {
  const Geometry g;
  EXPECT_TRUE(g.Contains(0, 0, 0));
  EXPECT_TRUE(g.Contains(95, 95, 47));
  EXPECT_FALSE(g.Contains(96, 0, 0));
  EXPECT_FALSE(g.Contains(0, 96, 0));
  EXPECT_FALSE(g.Contains(0, 0, 48));
  EXPECT_FALSE(g.Contains(-1, 0, 0));
  EXPECT_EQ(g.PadIndex(95, 95, 47), g.NumPads() - 1);
}

}  // namespace
}  // namespace sdhcal
