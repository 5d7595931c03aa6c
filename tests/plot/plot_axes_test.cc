#include "plot/plot_axes.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace sdhcal::plot::axes {
namespace {

TEST(LabelledTicksTest, LabelsThatFitAreKept) {
  double step = 0, plain = 0;
  const LabelSpace wide{400, true, 11};
  EXPECT_EQ(LabelledTicks(0, 12, false, wide, &step), AxisTicks(0, 12, false, &plain));
  EXPECT_EQ(step, plain);
}

TEST(LabelledTicksTest, CrowdedLabelsAreThinnedUntilTheyCannotCollide) {
  // The ASIC maps of the efficiency page: 12 columns over 84 px. Every second column gives
  // labels 14 px apart, narrower than "10" and "12" ("1012" on the page).
  const LabelSpace narrow{84, true, 11};
  double step = 0;
  const std::vector<double> plain = AxisTicks(0, 12, false, &step);
  ASSERT_TRUE(LabelsCollide(plain, step, 0, 12, false, narrow));
  const std::vector<double> t = LabelledTicks(0, 12, false, narrow, &step);
  EXPECT_FALSE(LabelsCollide(t, step, 0, 12, false, narrow));
  EXPECT_EQ(t, (std::vector<double>{0, 5, 10}));
  // Stacked labels need the font height between centres.
  const LabelSpace short_axis{40, false, 11};
  const std::vector<double> y = LabelledTicks(0, 1, false, short_axis, &step);
  EXPECT_FALSE(LabelsCollide(y, step, 0, 1, false, short_axis));
  EXPECT_GE(y.size(), 2u);
}

TEST(LabelledTicksTest, CrowdedLogAxesKeepTheDecades) {
  const LabelSpace narrow{30, true, 11};
  double step = 0;
  EXPECT_EQ(LabelledTicks(1, 100, true, narrow, &step), (std::vector<double>{1, 10, 100}));
}

}  // namespace
}  // namespace sdhcal::plot::axes
