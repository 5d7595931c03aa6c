#include "plot/layout.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>
#include <vector>

#include "plot/plot.h"

namespace sdhcal::plot {
namespace {

size_t Count(const std::string& s, const std::string& what) {
  size_t n = 0;
  for (size_t pos = s.find(what); pos != std::string::npos; pos = s.find(what, pos + 1)) ++n;
  return n;
}

// The value of attribute `name` of the first element that contains `marker`.
double AttributeNear(const std::string& svg, const std::string& marker, const std::string& name) {
  const size_t at = svg.find(marker);
  if (at == std::string::npos) return -1;
  const size_t a = svg.find(" " + name + "=\"", at);
  return std::atof(svg.c_str() + a + name.size() + 3);
}

// A 400 × 300 panel over [0, 10] × [0, 10]: the frame is x 74 … 378, y 14 … 250.
svg::PanelBox Box() {
  return {{0, 10, 74, 378, false}, {0, 10, 250, 14, false}, 74, 14, 304, 236, 0, 10, false};
}

TEST(LayoutTest, OccupancyRefusesATouchingBox) {
  layout::Occupancy taken;
  EXPECT_TRUE(taken.TryTake({0, 0, 10, 10}));
  EXPECT_FALSE(taken.TryTake({10.5, 0, 20, 10}));  // within the 1 px gap
  EXPECT_TRUE(taken.TryTake({12, 0, 20, 10}));
  EXPECT_FALSE(taken.Free({5, 5, 6, 6}));
}

TEST(LayoutTest, TitleIsWrappedToTheWidth) {
  const std::string title =
      "Reconstructed energy and linearity (paper fig. 8); bars: stat, stat ⊕ syst (wide caps)";
  EXPECT_GT(TextWidth(title, 15, true), 624);  // wider than a 640 px figure
  const std::vector<std::string> lines = layout::WrapTitle(title, 624, 15);
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0], "Reconstructed energy and linearity (paper fig. 8);");
  EXPECT_EQ(lines[1], "bars: stat, stat ⊕ syst (wide caps)");
  EXPECT_EQ(layout::WrapTitle("short", 624, 15), std::vector<std::string>{"short"});
  // One word too long for the width is shortened.
  const std::vector<std::string> one = layout::WrapTitle(std::string(80, 'W'), 200, 15);
  ASSERT_EQ(one.size(), 1u);
  EXPECT_LE(TextWidth(one[0], 15, true), 200);
}

TEST(LayoutTest, BlockAvoidsTheData) {
  const svg::PanelBox box = Box();
  const layout::Block b{100, 40};
  TextBox where;
  // Data in the top-right corner: the preferred top-right place is taken, top-left is free.
  std::vector<layout::Point> data = {{370, 20}, {330, 40}};
  ASSERT_TRUE(layout::PlaceBlock(b, LegendPosition::kTopRight, box, data, {}, &where));
  EXPECT_DOUBLE_EQ(where.left, 80);
  EXPECT_DOUBLE_EQ(where.top, 20);
  // Data all over: no place is free; the one covering the fewest points is returned.
  data.clear();
  for (double x = 75; x < 378; x += 5) {
    for (double y = 15; y < 250; y += 5) data.push_back({x, y});
  }
  EXPECT_FALSE(layout::PlaceBlock(b, LegendPosition::kTopRight, box, data, {}, &where));
  // A taken box is avoided like data.
  layout::Occupancy taken;
  taken.Take({270, 14, 378, 70});
  ASSERT_TRUE(layout::PlaceBlock(b, LegendPosition::kTopRight, box, {}, taken, &where));
  EXPECT_DOUBLE_EQ(where.left, 80);
}

TEST(LayoutTest, CoincidentSeriesAreSpreadByAMarkerSize) {
  Panel p;
  Graph a, b, c;
  a.x = b.x = {2, 5, 8};
  a.y = b.y = {3, 5, 7};
  c.x = {1};
  c.y = {9};
  p.graphs = {a, b, c};
  const std::vector<double> dx = layout::DodgeOffsets(p, Box());
  ASSERT_EQ(dx.size(), 3u);
  EXPECT_DOUBLE_EQ(dx[0], -(2 * 3.6 + 1) / 2);
  EXPECT_DOUBLE_EQ(dx[1], (2 * 3.6 + 1) / 2);
  EXPECT_DOUBLE_EQ(dx[2], 0);  // apart from the others: not moved
}

TEST(LayoutTest, LegendMovesOffTheDataAndHeadroomIsAdded) {
  // Points rising to the top-right corner; the legend asked top-right goes elsewhere.
  Figure fig("", 400, 300);
  Panel& p = fig.AddPanel();
  Graph g;
  for (int i = 0; i <= 10; ++i) {
    g.x.push_back(i);
    g.y.push_back(i);
  }
  g.label = "rising";
  p.graphs.push_back(g);
  p.legend = LegendPosition::kTopRight;
  const std::string svg = fig.ToSvg();
  EXPECT_LT(AttributeNear(svg, "class=\"legend\"", "x"), 150) << svg;
  // Data across the whole top of an automatic axis: headroom makes a free place.
  Figure flat("", 400, 300);
  Panel& q = flat.AddPanel();
  Graph h;
  for (int i = 0; i <= 20; ++i) {
    h.x.push_back(i);
    h.y.push_back(i % 2 ? 10 : 0);
    h.line = true;
  }
  h.label = "zigzag";
  q.graphs.push_back(h);
  q.notes.push_back("a note");
  const std::string s = flat.ToSvg();
  // Without headroom y = 10 would be 10 px below the frame's top (range -0.5 … 10.5); with
  // it, the y tick label 10 is lower than the notes and the legend (both about 30 px high).
  const size_t ten = s.find("text-anchor=\"end\">10</text>");
  ASSERT_NE(ten, std::string::npos) << s;
  const double y10 = std::atof(s.c_str() + s.rfind(" y=\"", ten) + 4);
  EXPECT_GT(y10, 14 + 6 + 24 + 4) << s;
}

TEST(LayoutTest, ErrorBarCutByTheFrameEndsInAnArrow) {
  Figure fig("", 400, 300);
  Panel& p = fig.AddPanel();
  p.x.min = 0;
  p.x.max = 10;
  p.y.min = 0;
  p.y.max = 10;
  Graph g;
  g.x = {5, 7};
  g.y = {8, 12};  // the second point is above the range
  g.y_err = {5, 1};
  p.graphs.push_back(g);
  const std::string svg = fig.ToSvg();
  // The bar of (5, 8 ± 5) runs from y = 3 (px 179.20) to the frame (px 14), no cap there.
  EXPECT_NE(svg.find("M226.00,179.20 L226.00,14.00 M223.00,179.20 L229.00,179.20\""),
            std::string::npos)
      << svg;
  // Its arrow, and the arrow of the point beyond the range; one marker drawn.
  EXPECT_EQ(Count(svg, "<path d=\"M226.00,14.00 L222.80,20.00 L229.20,20.00 Z\""), 1u);
  EXPECT_EQ(Count(svg, "<path d=\"M286.80,14.00 L283.60,20.00 L290.00,20.00 Z\""), 1u);
  EXPECT_EQ(Count(svg, "<circle"), 1u);
}

TEST(LayoutTest, HistogramIsCutToTheRangeAndHasPoissonBars) {
  Figure fig("", 400, 300);
  Panel& p = fig.AddPanel();
  p.x.min = 0;
  p.x.max = 10;
  p.y.min = 0;
  p.y.max = 10;
  Hist h;
  h.lo = 0;
  h.hi = 20;  // the second half beyond the x range
  h.counts = {4, 25, 9, 9};
  h.errors = true;
  p.hists.push_back(h);
  const std::string svg = fig.ToSvg();
  // Bin 0 (count 4, √4 = 2): a bar from 2 to 6 at x = 2.5; bin 1 (25) flat on the frame
  // with its bar from 20 (beyond) cut to the frame; bins 2 and 3 are not drawn.
  EXPECT_NE(svg.find("M150.00,202.80 L150.00,108.40"), std::string::npos) << svg;
  EXPECT_NE(svg.find(" L226.00,14.00 L378.00,14.00 L378.00,250.00\""), std::string::npos) << svg;
  EXPECT_EQ(svg.find("530.00"), std::string::npos);  // nothing at x = 15
}

TEST(LayoutTest, StackedPanelsDropATickLabelThatWouldTouch) {
  // Two panels 8 px apart: the lower panel's top label and the upper panel's bottom label
  // would overlap; every label kept keeps 1 px from every other.
  Figure fig("", 400, 300);
  Panel& top = fig.AddPanel();
  top.y.min = 0;
  top.y.max = 1;
  Panel& bottom = fig.AddPanel();
  bottom.y.min = 0;
  bottom.y.max = 3;
  Graph g;
  g.x = {0, 1};
  g.y = {0, 1};
  top.graphs.push_back(g);
  const std::string svg = fig.ToSvg();
  std::vector<TextBox> boxes;
  for (size_t at = svg.find("<text"); at != std::string::npos; at = svg.find("<text", at + 1)) {
    const double x = AttributeNear(svg.substr(at), "<text", "x");
    const double y = AttributeNear(svg.substr(at), "<text", "y");
    const size_t a = svg.find('>', at) + 1, b = svg.find("</text>", at);
    const std::string text = svg.substr(a, b - a);
    const std::string tag = svg.substr(at, a - at);
    if (tag.find("rotate") != std::string::npos) continue;
    const char* anchor = tag.find("\"end\"") != std::string::npos      ? "end"
                         : tag.find("\"middle\"") != std::string::npos ? "middle"
                                                                       : "start";
    boxes.push_back(TextBoxAt(x, y, text, std::atof(tag.c_str() + tag.find("font-size=\"") + 11),
                              anchor));
  }
  ASSERT_GT(boxes.size(), 8u);
  for (size_t i = 0; i < boxes.size(); ++i) {
    for (size_t j = i + 1; j < boxes.size(); ++j) {
      EXPECT_FALSE(boxes[i].Overlaps(boxes[j])) << i << " " << j << "\n" << svg;
    }
  }
}

}  // namespace
}  // namespace sdhcal::plot
