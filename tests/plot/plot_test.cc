#include "plot/plot.h"

#include <gtest/gtest.h>

#include <string>

namespace sdhcal::plot {
namespace {

size_t Count(const std::string& s, const std::string& what) {
  size_t n = 0;
  for (size_t pos = s.find(what); pos != std::string::npos; pos = s.find(what, pos + 1)) ++n;
  return n;
}

TEST(PlotTest, NiceTicksAreOneTwoFive) {
  EXPECT_EQ(NiceTicks(0, 80, 6), (std::vector<double>{0, 20, 40, 60, 80}));
  EXPECT_EQ(NiceTicks(0.03, 0.31, 6), (std::vector<double>{0.05, 0.1, 0.15, 0.2, 0.25, 0.3}));
  EXPECT_EQ(NiceTicks(-1, 1, 4), (std::vector<double>{-1, -0.5, 0, 0.5, 1}));
  EXPECT_TRUE(NiceTicks(1, 1).empty());
  EXPECT_EQ(TickLabel(0.15, 0.05), "0.15");
  EXPECT_EQ(TickLabel(40, 20), "40");
}

TEST(PlotTest, EscapesText) { EXPECT_EQ(EscapeXml("a<b & \"c\">"), "a&lt;b &amp; &quot;c&quot;&gt;"); }

TEST(PlotTest, ColorScaleEndpoints) {
  EXPECT_EQ(ColorScale(0), "#440154");
  EXPECT_EQ(ColorScale(1), "#fde725");
  EXPECT_EQ(ColorScale(-3), ColorScale(0));
}

Figure TwoPanelFigure() {
  Figure fig("Test <figure>", 600, 500);
  Panel& top = fig.AddPanel(2);
  top.x.label = "E_beam [GeV]";
  top.y.label = "E_reco [GeV]";
  Graph g;
  g.x = {10, 20, 30};
  g.y = {9, 21, 30};
  g.y_err = {1, 1, 1};
  g.label = "points";
  top.graphs.push_back(g);
  Hist h;
  h.lo = 0;
  h.hi = 40;
  h.counts = {1, 3, 2, 0};
  h.label = "hist";
  top.hists.push_back(h);
  Panel& bottom = fig.AddPanel(1);  // top must stay valid
  bottom.y.label = "ratio";
  bottom.hlines.push_back({0.0});
  Curve c;
  c.x = {0, 40};
  c.y = {-0.1, 0.1};
  bottom.curves.push_back(c);
  top.notes.push_back("a note");
  return fig;
}

TEST(PlotTest, FigureHasAllElementsAndIsDeterministic) {
  const std::string svg = TwoPanelFigure().ToSvg();
  EXPECT_EQ(svg.rfind("<svg xmlns=\"http://www.w3.org/2000/svg\"", 0), 0u);
  EXPECT_NE(svg.find("Test &lt;figure&gt;"), std::string::npos);
  EXPECT_EQ(Count(svg, "<circle"), 3u + 1u);  // 3 points + legend sample
  EXPECT_EQ(Count(svg, "<clipPath"), 2u);
  EXPECT_NE(svg.find("E_beam [GeV]"), std::string::npos);  // x label on the bottom panel
  EXPECT_NE(svg.find("a note"), std::string::npos);
  EXPECT_NE(svg.find(">hist<"), std::string::npos);
  EXPECT_EQ(svg, TwoPanelFigure().ToSvg());
  EXPECT_EQ(svg.find("@ID@"), std::string::npos);
  EXPECT_EQ(svg.substr(svg.size() - 7), "</svg>\n");
}

TEST(PlotTest, ErrorBarsSpanTheirValues) {
  Figure fig("", 400, 300);
  Panel& p = fig.AddPanel();
  p.x.min = 0;
  p.x.max = 10;
  p.y.min = 0;
  p.y.max = 10;
  Graph g;
  g.x = {5};
  g.y = {5};
  g.y_err = {2};
  p.graphs.push_back(g);
  // Plot area: x 74 … 378, y 14 … 250 (300 − 50). y = 3 and 7 map to 250 − 0.3·236 etc.
  const std::string svg = fig.ToSvg();
  EXPECT_NE(svg.find("M226.00,179.20 L226.00,84.80"), std::string::npos) << svg;
}

TEST(PlotTest, HeatMapDrawsEveryCellAndAColourBar) {
  Figure fig("map", 500, 400);
  Panel& p = fig.AddPanel();
  HeatMap h;
  h.nx = 3;
  h.ny = 2;
  h.values = {0, 1, 2, 3, std::nan(""), 5};
  h.z_label = "efficiency";
  p.heatmap = h;
  const std::string svg = fig.ToSvg();
  EXPECT_EQ(Count(svg, "#e8e8e8"), 1u);  // the NaN cell
  EXPECT_NE(svg.find(ColorScale(0)), std::string::npos);
  EXPECT_NE(svg.find(">efficiency<"), std::string::npos);
}

}  // namespace
}  // namespace sdhcal::plot
