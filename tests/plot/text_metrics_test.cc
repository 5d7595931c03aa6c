#include "plot/text_metrics.h"

#include <gtest/gtest.h>

#include <string>

namespace sdhcal::plot {
namespace {

// DejaVu Sans: digits 0.636 em, '±' 0.838 em, 'i' 0.278 em; the estimate is 4 % above.
TEST(TextMetricsTest, WidthIsDejaVuSansRoundedUp) {
  EXPECT_NEAR(TextWidth("0", 10), 6.36 * 1.04, 1e-9);
  EXPECT_NEAR(TextWidth("10", 11), 2 * 6.36 * 1.1 * 1.04, 1e-9);
  EXPECT_NEAR(TextWidth("±", 10), 8.38 * 1.04, 1e-9);
  EXPECT_NEAR(TextWidth("i", 100), 27.8 * 1.04, 1e-9);
  EXPECT_EQ(TextWidth("", 12), 0.0);
  // Bold is wider; a character outside the table counts a whole em.
  EXPECT_GT(TextWidth("Energy", 15, true), TextWidth("Energy", 15));
  EXPECT_NEAR(TextWidth("\u4e2d", 10), 10 * 1.04, 1e-9);
  // Multi-byte characters count once each.
  EXPECT_NEAR(TextWidth("χ²", 10), (5.78 + 4.01) * 1.04, 1e-9);
}

TEST(TextMetricsTest, BoxFollowsTheAnchorAndTheFontsExtent) {
  const double w = TextWidth("abc", 10);
  const TextBox start = TextBoxAt(100, 50, "abc", 10);
  EXPECT_DOUBLE_EQ(start.left, 100);
  EXPECT_DOUBLE_EQ(start.right, 100 + w);
  EXPECT_DOUBLE_EQ(start.top, 50 - 9.3);
  EXPECT_DOUBLE_EQ(start.bottom, 50 + 2.4);
  EXPECT_DOUBLE_EQ(TextBoxAt(100, 50, "abc", 10, "middle").left, 100 - w / 2);
  EXPECT_DOUBLE_EQ(TextBoxAt(100, 50, "abc", 10, "end").right, 100);
  // Two stacked 11 px labels 12 px apart touch (their boxes are 12.87 px tall); 14 px apart
  // they do not.
  EXPECT_TRUE(TextBoxAt(0, 0, "1", 11).Overlaps(TextBoxAt(0, 12, "1", 11)));
  EXPECT_FALSE(TextBoxAt(0, 0, "1", 11).Overlaps(TextBoxAt(0, 14, "1", 11)));
}

TEST(TextMetricsTest, ShortensAtCodePointsWithAnEllipsis) {
  EXPECT_EQ(ShortenToWidth("short", 1000, 11), "short");
  const std::string s = ShortenToWidth("ΔR/R = (R_HT − R_std)/R_std", 60, 11);
  EXPECT_LE(TextWidth(s, 11), 60);
  ASSERT_GE(s.size(), 3u);
  EXPECT_EQ(s.substr(s.size() - 3), "…");
  EXPECT_EQ(s.substr(0, 2), "Δ");  // never cut inside a character
  EXPECT_EQ(ShortenToWidth("ΔΔΔΔ", 1, 11), "…");
}

}  // namespace
}  // namespace sdhcal::plot
