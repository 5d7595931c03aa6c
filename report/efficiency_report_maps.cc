#include "report/efficiency_report_maps.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "plot/plot.h"

namespace sdhcal::report {
namespace {

constexpr const char* kFont = "DejaVu Sans, Arial, Helvetica, sans-serif";
constexpr const char* kMaskFill = "#d9d9d9";
constexpr const char* kDeadFill = "#000000";
constexpr int kLegendWidth = 270;  // px right of the grid: colour bar, its ticks, the states

std::string N(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.2f", v);
  return b;
}

std::string Text(double x, double y, const std::string& text, int size, const char* anchor,
                 const std::string& extra = "") {
  return "<text x=\"" + N(x) + "\" y=\"" + N(y) + "\" font-size=\"" + std::to_string(size) +
         "\" text-anchor=\"" + anchor + "\"" + extra + ">" + plot::EscapeXml(text) + "</text>\n";
}

std::string Rect(double x, double y, double w, double h, const std::string& fill,
                 const std::string& stroke = "#bbbbbb") {
  return "<rect x=\"" + N(x) + "\" y=\"" + N(y) + "\" width=\"" + N(w) + "\" height=\"" + N(h) +
         "\" fill=\"" + fill + "\" stroke=\"" + stroke + "\" stroke-width=\"0.5\"/>\n";
}

std::string Line(double x0, double y0, double x1, double y1, const std::string& color,
                 double width) {
  return "<line x1=\"" + N(x0) + "\" y1=\"" + N(y0) + "\" x2=\"" + N(x1) + "\" y2=\"" + N(y1) +
         "\" stroke=\"" + color + "\" stroke-width=\"" + N(width) + "\"/>\n";
}

// Hatching drawn as lines inside the square (no <pattern>: ids would clash when many maps
// are inlined into one page).
std::string Hatched(double x, double y, double c) {
  std::string s = Rect(x, y, c, c, kMaskFill);
  for (const double f : {0.5, 1.0}) {
    s += Line(x, y + f * c, x + f * c, y, "#777777", 0.8);
  }
  s += Line(x + 0.5 * c, y + c, x + c, y + 0.5 * c, "#777777", 0.8);
  return s;
}

std::string DeadCell(double x, double y, double c) {
  const double m = 0.2 * c;
  return Rect(x, y, c, c, kDeadFill) + Line(x + m, y + m, x + c - m, y + c - m, "#ffffff", 1.2) +
         Line(x + m, y + c - m, x + c - m, y + m, "#ffffff", 1.2);
}

// Relative luminance of "#rrggbb", for a readable count on the cell.
double Luminance(const std::string& hex) {
  const long v = std::strtol(hex.c_str() + 1, nullptr, 16);
  return (0.2126 * ((v >> 16) & 255) + 0.7152 * ((v >> 8) & 255) + 0.0722 * (v & 255)) / 255;
}

// The colour bar (0 at the bottom, 1 at the top) and the states below it, from (x, y).
std::string Legend(double x, double y, double bar_h, int min_tracks) {
  std::string s;
  constexpr int kSteps = 50;
  for (int n = 0; n < kSteps; ++n) {
    const double z = (n + 0.5) / kSteps;
    s += "<rect x=\"" + N(x) + "\" y=\"" + N(y + bar_h * (1 - (n + 1.0) / kSteps)) +
         "\" width=\"14\" height=\"" + N(bar_h / kSteps + 0.3) + "\" fill=\"" +
         plot::ColorScale(z) + "\"/>\n";
  }
  s += "<rect x=\"" + N(x) + "\" y=\"" + N(y) + "\" width=\"14\" height=\"" + N(bar_h) +
       "\" fill=\"none\" stroke=\"#000000\" stroke-width=\"0.6\"/>\n";
  for (int t = 0; t <= 5; ++t) {
    const double ty = y + bar_h * (1 - t / 5.0);
    s += Line(x + 14, ty, x + 18, ty, "#000000", 0.6);
    s += Text(x + 21, ty + 4, plot::TickLabel(t / 5.0, 0.2), 11, "start");
  }
  s += Text(x + 52, y + bar_h / 2 + 4, "efficiency ε", 12, "start");
  double sy = y + bar_h + 22;
  const auto entry = [&](const std::string& cell, const std::string& text) {
    s += cell + Text(x + 20, sy + 11, text, 11, "start");
    sy += 20;
  };
  entry(Hatched(x, sy, 14), "masked: fewer than " + std::to_string(min_tracks) + " tracks");
  entry(Rect(x, sy, 14, 14, "#ffffff"), "no track crossed it");
  entry(DeadCell(x, sy, 14), "dead: excluded, not counted");
  s += Text(x, sy + 11, "in a cell: ε, then the number of tracks", 11, "start");
  return s;
}

std::string SvgOpen(double w, double h) {
  return "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + N(w) + "\" height=\"" + N(h) +
         "\" viewBox=\"0 0 " + N(w) + " " + N(h) + "\" font-family=\"" + kFont + "\">\n" +
         Rect(0, 0, w, h, "#ffffff", "none");
}

}  // namespace

std::string AsicMapSvg(const EfficiencyMap& map, int k, const AsicMapStyle& style) {
  const Geometry& g = map.geometry();
  const int nx = g.AsicsX(), ny = g.AsicsY();
  const double c = style.cell_px;
  const double left = style.axis_titles ? 58 : 24, top = style.title.empty() ? 8 : 30;
  const double bottom = style.axis_titles ? 44 : 20;
  const double right = style.legend ? kLegendWidth : 8;
  const double gw = nx * c, gh = ny * c;
  const double width = left + gw + right, height = top + gh + bottom;
  std::string s = SvgOpen(width, height);
  if (!style.title.empty()) {
    s += Text(left + gw / 2, 20, style.title, style.axis_titles ? 14 : 12, "middle",
              " font-weight=\"bold\"");
  }
  const bool dead_layer = map.IsDeadLayer(k);
  for (int row = 0; row < ny; ++row) {
    for (int col = 0; col < nx; ++col) {
      const int a = row * nx + col;  // Geometry::Asic: row-major, column fastest
      const EfficiencyCell& cell = map.asic(k, a);
      const double x = left + col * c, y = top + (ny - 1 - row) * c;
      std::string count_color = "#000000";
      if (dead_layer || map.IsDeadAsic(k, a)) {
        s += DeadCell(x, y, c);
        continue;
      }
      if (cell.tracks == 0) {
        s += Rect(x, y, c, c, "#ffffff");
        continue;
      }
      if (map.IsMasked(cell)) {
        s += Hatched(x, y, c);
      } else {
        const std::string fill = plot::ColorScale(cell.Efficiency());
        s += Rect(x, y, c, c, fill, fill);
        if (Luminance(fill) < 0.5) count_color = "#ffffff";
      }
      if (style.counts) {  // ε (unless masked) over the number of tracks
        const std::string n = std::to_string(cell.tracks);
        const int size = n.size() <= 4 ? 10 : 8;
        const std::string fill = " fill=\"" + count_color + "\"";
        if (!map.IsMasked(cell)) {
          char e[16];
          std::snprintf(e, sizeof e, "%.2f", cell.Efficiency());
          s += Text(x + c / 2, y + c / 2 - 2, e, 10, "middle", fill);
        }
        s += Text(x + c / 2, y + c / 2 + (map.IsMasked(cell) ? 4 : 11), n, size, "middle", fill);
      }
    }
  }
  s += "<rect x=\"" + N(left) + "\" y=\"" + N(top) + "\" width=\"" + N(gw) + "\" height=\"" +
       N(gh) + "\" fill=\"none\" stroke=\"#000000\" stroke-width=\"0.8\"/>\n";
  const int step = style.axis_titles ? 2 : 4;
  const int tick_font = style.axis_titles ? 11 : 9;
  for (int t = 0; t <= nx; t += step) {
    const double x = left + t * c;
    s += Line(x, top + gh, x, top + gh + 4, "#000000", 0.6);
    s += Text(x, top + gh + 5 + tick_font, std::to_string(t), tick_font, "middle");
  }
  for (int t = 0; t <= ny; t += step) {
    const double y = top + gh - t * c;
    s += Line(left - 4, y, left, y, "#000000", 0.6);
    s += Text(left - 6, y + tick_font / 2.8, std::to_string(t), tick_font, "end");
  }
  if (style.axis_titles) {
    s += Text(left + gw / 2, top + gh + 36, "ASIC column (i / 8)", 12, "middle");
    const double yc = top + gh / 2;
    s += Text(16, yc, "ASIC row (j / 8)", 12, "middle",
              " transform=\"rotate(-90 16 " + N(yc) + ")\"");
  }
  if (style.legend) s += Legend(left + gw + 16, top, gh * 0.5, map.config().min_tracks);
  return s + "</svg>\n";
}

std::string AsicMapLegendSvg(int min_tracks) {
  const double bar_h = 120;
  std::string s = SvgOpen(kLegendWidth, bar_h + 120);
  return s + Legend(8, 8, bar_h, min_tracks) + "</svg>\n";
}

}  // namespace sdhcal::report
