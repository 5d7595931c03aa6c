// The effmap page's pieces (issue 34): the ASIC map draws each cell state the legend names,
// the "nothing measured" sentence names the reason, and the tables carry the counts, the
// Wilson interval and the mask.
#include "report/efficiency_report.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "analysis/compare_stats.h"
#include "core/event.h"
#include "plot/plot.h"
#include "report/efficiency_report_maps.h"
#include "tests/report/svg_xml.h"
#include "tests/test_files.h"

namespace sdhcal {
namespace {

using sdhcal::testing::ReadText;
using sdhcal::testing::ScratchDir;
using namespace sdhcal::testing;  // the XML helpers of svg_xml.h

EfficiencyCell Cell(int64_t tracks, int64_t efficient) {
  EfficiencyCell c;
  c.tracks = tracks;
  c.efficient = efficient;
  c.sum_mult = 2.0 * efficient;
  c.sum_mult2 = 4.0 * efficient;
  return c;
}

// Layer 5: ASIC 0 measured (40 of 50), ASIC 1 masked (2 of 3), ASIC 2 dead, the rest empty.
EfficiencyMap SmallMap() {
  const Geometry g;
  EfficiencyConfig config;
  config.dead_asics = {{5, 2}};
  EfficiencyMap map(g, config);
  map.SetCell(5, 0, Cell(50, 40));
  map.SetCell(5, 1, Cell(3, 2));
  EfficiencyCell dead;
  dead.dead_crossings = 7;
  map.SetCell(5, 2, dead);
  EfficiencyCell layer = Cell(53, 42);
  layer.dead_crossings = 7;
  map.SetCell(5, -1, layer);
  EfficiencyTotals totals;
  totals.tracks_found = totals.tracks_used = 60;
  totals.vetoed_dead = 7;
  map.SetTotals(totals);
  return map;
}

int CountFill(const XmlElement& root, const std::string& fill) {
  return CountXml(root, [&](const XmlElement& e) {
    return e.name == "rect" && e.AttributeIs("fill", fill);
  });
}

TEST(EfficiencyReportTest, AsicMapDrawsEveryCellStateWithItsCount) {
  const EfficiencyMap map = SmallMap();
  report::AsicMapStyle style;
  style.title = "layer 5";
  const std::string svg = report::AsicMapSvg(map, 5, style);
  XmlElement root;
  std::string error;
  ASSERT_TRUE(ParseXml(svg, &root, &error)) << error;
  // Square cells of 40 px on the 12 × 12 grid.
  int cells = 0;
  VisitXml(root, [&](const XmlElement& e) {
    if (e.name == "rect" && e.AttributeIs("width", "40.00")) {
      EXPECT_TRUE(e.AttributeIs("height", "40.00"));
      ++cells;
    }
  });
  EXPECT_EQ(cells, 144);
  EXPECT_EQ(CountFill(root, plot::ColorScale(0.8)), 1);  // the measured ASIC, ε = 0.8
  EXPECT_EQ(CountFill(root, "#d9d9d9"), 2);              // the masked one and its legend sample
  EXPECT_EQ(CountFill(root, "#000000"), 2);              // the dead one and its legend sample
  EXPECT_EQ(CountFill(root, "#ffffff"), 141 + 2);        // empty cells, legend, background
  const std::vector<std::string> texts = XmlTexts(root);
  const auto has = [&](const std::string& t) {
    return std::find(texts.begin(), texts.end(), t) != texts.end();
  };
  EXPECT_TRUE(has("0.80"));  // ε of the measured cell, then its tracks
  EXPECT_TRUE(has("50"));
  EXPECT_TRUE(has("3"));      // the masked cell: its tracks, no ratio
  EXPECT_FALSE(has("0.67"));
  EXPECT_TRUE(has("masked: fewer than 10 tracks"));
  EXPECT_TRUE(has("dead: excluded, not counted"));
  EXPECT_TRUE(has("no track crossed it"));
  EXPECT_TRUE(has("1.0"));  // the colour bar ends at 1, not 1.2
  EXPECT_FALSE(has("1.2"));
}

TEST(EfficiencyReportTest, NothingMeasuredNamesTheReason) {
  const Geometry g;
  EfficiencyRunInfo info;
  EfficiencyMap empty(g, {});
  EXPECT_EQ(WhyNothingMeasured(empty, info), "no event was read, so no track was measured");
  info.events = 196;
  info.max_layers_fired = 6;
  EXPECT_NE(WhyNothingMeasured(empty, info).find("no HT track was found in the 196 events"),
            std::string::npos);
  EXPECT_NE(WhyNothingMeasured(empty, info).find("no event has hits in more than 6 layers"),
            std::string::npos);
  EfficiencyTotals t;
  t.tracks_found = 4;
  empty.SetTotals(t);
  EXPECT_NE(WhyNothingMeasured(empty, info).find("none of the 4 HT tracks passed the quality cut"),
            std::string::npos);
  t.tracks_used = 4;
  t.vetoed_short = 9;
  empty.SetTotals(t);
  EXPECT_NE(WhyNothingMeasured(empty, info).find("9 in layers without track clusters"),
            std::string::npos);
  empty.SetCell(20, -1, Cell(3, 3));
  EXPECT_NE(WhyNothingMeasured(empty, info).find("every layer is masked"), std::string::npos);
  empty.SetCell(21, -1, Cell(30, 29));
  EXPECT_EQ(WhyNothingMeasured(empty, info), "");
}

TEST(EfficiencyReportTest, TablesCarryCountsIntervalsAndMasks) {
  const auto dir = ScratchDir();
  EfficiencyRunInfo info;
  info.events = 60;
  EfficiencyMap map = SmallMap();
  map.SetCell(6, -1, Cell(3, 3));  // a layer below the minimum count
  map.SetCell(6, 0, Cell(3, 3));
  WriteEfficiencyReport(map, info, dir.string());
  const std::string layers = ReadText(dir / "layers.csv");
  EXPECT_NE(layers.find("layer,tracks,efficiency,efficiency_err,efficiency_lo,efficiency_hi,"
                        "multiplicity,multiplicity_err,dead,masked,asic_tracks,dead_crossings\n"),
            std::string::npos);
  const std::string asics = ReadText(dir / "asics.csv");
  // ASIC 1 of layer 5: 2 of 3, masked; its Wilson interval (z = 1) around 2/3.
  const report::Fraction f = report::BinomialFraction(2, 3);
  EXPECT_NE(asics.find("\n5,1,3," + FormatDouble(2.0 / 3) + ","), std::string::npos) << asics;
  EXPECT_NE(asics.find("," + FormatDouble(f.lower) + "," + FormatDouble(f.upper) + ",2,0,1,0\n"),
            std::string::npos);
  EXPECT_NE(asics.find("\n5,2,0,nan,nan,nan,nan,nan,1,1,7\n"), std::string::npos);
  const std::string html = ReadText(dir / "index.html");
  EXPECT_NE(html.find("masked (&lt; 10 tracks)"), std::string::npos);  // layer 6
  EXPECT_EQ(html.find("Nothing measured"), std::string::npos);         // layer 5 is measured
  EXPECT_NE(layers.find("\n6,3,1,0,"), std::string::npos);
  EXPECT_NE(layers.find(",2,0,0,1,3,0\n"), std::string::npos);  // layer 6: masked, Σ ASIC 3
  EXPECT_NE(html.find("<td>53</td><td>7</td>"), std::string::npos);    // Σ ASIC, on dead
}

}  // namespace
}  // namespace sdhcal
