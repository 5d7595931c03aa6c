#include "plot/svg_elements.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace sdhcal::plot::svg {
namespace {

constexpr int kTickFont = 11;      ///< px, axis tick labels
constexpr int kColorBarFont = 10;  ///< px, colour-bar tick labels

std::string Dash(bool dashed) { return dashed ? " stroke-dasharray=\"6,4\"" : ""; }

}  // namespace

std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

std::string Text(double x, double y, const std::string& text, int size, const char* anchor,
                 const std::string& extra) {
  return "<text x=\"" + Num(x) + "\" y=\"" + Num(y) + "\" font-size=\"" +
         std::to_string(size) + "\" text-anchor=\"" + anchor + "\"" + extra + ">" +
         EscapeXml(text) + "</text>\n";
}

void AppendMarker(std::string& s, Marker m, double x, double y, const std::string& color,
                  double r) {
  switch (m) {
    case Marker::kNone: return;
    case Marker::kCircle:
      s += "<circle cx=\"" + Num(x) + "\" cy=\"" + Num(y) + "\" r=\"" + Num(r) + "\" fill=\"" +
           color + "\"/>\n";
      return;
    case Marker::kSquare:
      s += "<rect x=\"" + Num(x - r) + "\" y=\"" + Num(y - r) + "\" width=\"" + Num(2 * r) +
           "\" height=\"" + Num(2 * r) + "\" fill=\"" + color + "\"/>\n";
      return;
    case Marker::kTriangle:
      s += "<path d=\"M" + Num(x) + "," + Num(y - 1.2 * r) + " L" + Num(x + 1.1 * r) + "," +
           Num(y + 0.8 * r) + " L" + Num(x - 1.1 * r) + "," + Num(y + 0.8 * r) + " Z\" fill=\"" +
           color + "\"/>\n";
      return;
    case Marker::kDiamond:
      s += "<path d=\"M" + Num(x) + "," + Num(y - 1.3 * r) + " L" + Num(x + r) + "," + Num(y) +
           " L" + Num(x) + "," + Num(y + 1.3 * r) + " L" + Num(x - r) + "," + Num(y) +
           " Z\" fill=\"" + color + "\"/>\n";
      return;
  }
}

namespace {

// The colour-scale limits of a heat map: its z_min/z_max, else the data range.
std::pair<double, double> ZRange(const HeatMap& h) {
  axes::Range z;
  for (double v : h.values) z.Add(v);
  const double z_lo = std::isnan(h.z_min) ? (z.valid() ? z.lo : 0.0) : h.z_min;
  double z_hi = std::isnan(h.z_max) ? (z.valid() ? z.hi : 1.0) : h.z_max;
  if (!(z_hi > z_lo)) z_hi = z_lo + 1;
  return {z_lo, z_hi};
}

}  // namespace

void AppendHeatMapCells(std::string& s, const HeatMap& h, const PanelBox& box) {
  const auto [z_lo, z_hi] = ZRange(h);
  const double cw = (h.x_hi - h.x_lo) / std::max(h.nx, 1),
               ch = (h.y_hi - h.y_lo) / std::max(h.ny, 1);
  for (int iy = 0; iy < h.ny; ++iy) {
    for (int ix = 0; ix < h.nx; ++ix) {
      const double v = h.values[static_cast<size_t>(iy) * h.nx + ix];
      if (h.skip_nan && std::isnan(v)) continue;
      const double px0 = box.tx(h.x_lo + ix * cw), px1 = box.tx(h.x_lo + (ix + 1) * cw);
      const double py0 = box.ty(h.y_lo + (iy + 1) * ch), py1 = box.ty(h.y_lo + iy * ch);
      const std::string fill =
          std::isfinite(v) ? ColorScale((v - z_lo) / (z_hi - z_lo)) : "#e8e8e8";
      s += "<rect x=\"" + Num(px0) + "\" y=\"" + Num(py0) + "\" width=\"" +
           Num(px1 - px0 + 0.3) + "\" height=\"" + Num(py1 - py0 + 0.3) + "\" fill=\"" + fill +
           "\"/>\n";
    }
  }
}

void AppendColorBar(std::string& s, const HeatMap& h, const PanelBox& box) {
  const auto [z_lo, z_hi] = ZRange(h);
  const double y0 = box.top, ph = box.height;
  const double bx = box.left + box.width + 14, bw = 14;
  const int steps = 64;
  for (int k = 0; k < steps; ++k) {
    const double f0 = static_cast<double>(k) / steps;
    const double yb = y0 + ph * (1 - f0 - 1.0 / steps);
    s += "<rect x=\"" + Num(bx) + "\" y=\"" + Num(yb) + "\" width=\"" + Num(bw) +
         "\" height=\"" + Num(ph / steps + 0.5) + "\" fill=\"" + ColorScale(f0 + 0.5 / steps) +
         "\"/>\n";
  }
  double zstep = 0;
  const axes::LabelSpace space{ph, false, kColorBarFont};
  for (double v : axes::LabelledTicks(z_lo, z_hi, false, space, &zstep)) {
    const double yy = y0 + ph * (1 - (v - z_lo) / (z_hi - z_lo));
    s += "<line x1=\"" + Num(bx + bw) + "\" y1=\"" + Num(yy) + "\" x2=\"" + Num(bx + bw + 4) +
         "\" y2=\"" + Num(yy) + "\" stroke=\"black\"/>\n";
    s += Text(bx + bw + 6, yy + 4, TickLabel(v, zstep), kColorBarFont);
  }
  s += "<rect x=\"" + Num(bx) + "\" y=\"" + Num(y0) + "\" width=\"" + Num(bw) + "\" height=\"" +
       Num(ph) + "\" fill=\"none\" stroke=\"black\"/>\n";
  s += Text(bx + bw + 50, y0 + ph / 2, h.z_label, 12, "middle",
            " transform=\"rotate(-90 " + Num(bx + bw + 50) + " " + Num(y0 + ph / 2) + ")\"");
}

void AppendHists(std::string& s, const std::vector<Hist>& hists, const PanelBox& box) {
  const double y_lo = box.ty.lo;
  for (const auto& h : hists) {
    if (h.counts.empty()) continue;
    const double w = (h.hi - h.lo) / h.counts.size();
    const double base = box.ty.log ? y_lo : std::max(0.0, y_lo);
    std::string d = "M" + Num(box.tx(h.lo)) + "," + Num(box.ty(base));
    for (size_t b = 0; b < h.counts.size(); ++b) {
      const double yv = box.ty.log ? std::max(h.counts[b], y_lo) : h.counts[b];
      d += " L" + Num(box.tx(h.lo + b * w)) + "," + Num(box.ty(yv)) + " L" +
           Num(box.tx(h.lo + (b + 1) * w)) + "," + Num(box.ty(yv));
    }
    d += " L" + Num(box.tx(h.hi)) + "," + Num(box.ty(base));
    s += "<path d=\"" + d + "\" fill=\"" + (h.filled ? h.color : std::string("none")) + "\"" +
         (h.filled ? " fill-opacity=\"0.25\"" : "") + " stroke=\"" + h.color +
         "\" stroke-width=\"1.3\"/>\n";
  }
}

void AppendCurves(std::string& s, const std::vector<Curve>& curves, const PanelBox& box) {
  for (const auto& c : curves) {
    std::string d;
    for (size_t i = 0; i < c.x.size() && i < c.y.size(); ++i) {
      if (!std::isfinite(c.y[i]) || (box.ty.log && c.y[i] <= 0)) continue;
      d += (d.empty() ? "M" : " L") + Num(box.tx(c.x[i])) + "," + Num(box.ty(c.y[i]));
    }
    if (d.empty()) continue;
    s += "<path d=\"" + d + "\" fill=\"none\" stroke=\"" + c.color + "\" stroke-width=\"" +
         Num(c.width) + "\"" + Dash(c.dashed) + "/>\n";
  }
}

void AppendHLines(std::string& s, const std::vector<HLine>& lines, const PanelBox& box) {
  for (const auto& l : lines) {
    s += "<line x1=\"" + Num(box.left) + "\" y1=\"" + Num(box.ty(l.y)) + "\" x2=\"" +
         Num(box.left + box.width) + "\" y2=\"" + Num(box.ty(l.y)) + "\" stroke=\"" + l.color +
         "\" stroke-width=\"1\"" + Dash(l.dashed) + "/>\n";
  }
}

namespace {

void AppendGraphLine(std::string& s, const Graph& g, const PanelBox& box) {
  std::string d;
  for (size_t i = 0; i < g.x.size(); ++i) {
    if (!std::isfinite(g.y[i])) continue;
    d += (d.empty() ? "M" : " L") + Num(box.tx(g.x[i])) + "," + Num(box.ty(g.y[i]));
  }
  if (d.empty()) return;
  s += "<path d=\"" + d + "\" fill=\"none\" stroke=\"" + g.color + "\" stroke-width=\"1.3\"" +
       Dash(g.dashed) + "/>\n";
}

void AppendGraphPoint(std::string& s, const Graph& g, size_t i, const PanelBox& box) {
  const double px = box.tx(g.x[i]), py = box.ty(g.y[i]);
  if (i < g.y_err_outer.size() && g.y_err_outer[i] > 0 && std::isfinite(g.y_err_outer[i])) {
    const double a = box.ty(g.y[i] - g.y_err_outer[i]), b = box.ty(g.y[i] + g.y_err_outer[i]);
    s += "<path d=\"M" + Num(px) + "," + Num(a) + " L" + Num(px) + "," + Num(b) + " M" +
         Num(px - 6) + "," + Num(a) + " L" + Num(px + 6) + "," + Num(a) + " M" + Num(px - 6) +
         "," + Num(b) + " L" + Num(px + 6) + "," + Num(b) + "\" stroke=\"" + g.color +
         "\" stroke-width=\"0.8\" opacity=\"0.7\"/>\n";
  }
  if (i < g.y_err.size() && g.y_err[i] > 0) {
    const double a = box.ty(g.y[i] - g.y_err[i]), b = box.ty(g.y[i] + g.y_err[i]);
    s += "<path d=\"M" + Num(px) + "," + Num(a) + " L" + Num(px) + "," + Num(b) + " M" +
         Num(px - 3) + "," + Num(a) + " L" + Num(px + 3) + "," + Num(a) + " M" + Num(px - 3) +
         "," + Num(b) + " L" + Num(px + 3) + "," + Num(b) + "\" stroke=\"" + g.color +
         "\" stroke-width=\"1.2\"/>\n";
  }
  if (i < g.x_err.size() && g.x_err[i] > 0) {
    s += "<path d=\"M" + Num(box.tx(g.x[i] - g.x_err[i])) + "," + Num(py) + " L" +
         Num(box.tx(g.x[i] + g.x_err[i])) + "," + Num(py) + "\" stroke=\"" + g.color +
         "\" stroke-width=\"1.2\"/>\n";
  }
  AppendMarker(s, g.marker, px, py, g.color, g.marker_size);
}

}  // namespace

void AppendGraphs(std::string& s, const std::vector<Graph>& graphs, const PanelBox& box) {
  for (const auto& g : graphs) {
    if (g.line) AppendGraphLine(s, g, box);
    for (size_t i = 0; i < g.x.size(); ++i) {
      if (!std::isfinite(g.x[i]) || !std::isfinite(g.y[i])) continue;
      AppendGraphPoint(s, g, i, box);
    }
  }
}

void AppendFrame(std::string& s, const Axis& x, const Axis& y, const std::string& x_title,
                 bool x_labels, const PanelBox& box) {
  const double left = box.left, y0 = box.top, ph = box.height, plot_w = box.width;
  s += "<rect x=\"" + Num(left) + "\" y=\"" + Num(y0) + "\" width=\"" + Num(plot_w) +
       "\" height=\"" + Num(ph) + "\" fill=\"none\" stroke=\"black\" stroke-width=\"1\"/>\n";
  double xstep = 0;
  const axes::LabelSpace x_space{plot_w, true, kTickFont};
  for (double v : axes::LabelledTicks(box.tx.lo, box.tx.hi, x.log, x_space, &xstep)) {
    const double px = box.tx(v);
    s += "<line x1=\"" + Num(px) + "\" y1=\"" + Num(y0 + ph) + "\" x2=\"" + Num(px) +
         "\" y2=\"" + Num(y0 + ph - 5) + "\" stroke=\"black\"/>\n";
    if (x_labels) s += Text(px, y0 + ph + 16, TickLabel(v, xstep), kTickFont, "middle");
  }
  double ystep = 0;
  const axes::LabelSpace y_space{ph, false, kTickFont};
  for (double v : axes::LabelledTicks(box.ty.lo, box.ty.hi, y.log, y_space, &ystep)) {
    const double py = box.ty(v);
    s += "<line x1=\"" + Num(left) + "\" y1=\"" + Num(py) + "\" x2=\"" + Num(left + 5) +
         "\" y2=\"" + Num(py) + "\" stroke=\"black\"/>\n";
    s += Text(left - 6, py + 4, TickLabel(v, ystep), kTickFont, "end");
  }
  if (x_labels) s += Text(left + plot_w / 2, y0 + ph + 38, x_title, 13, "middle");
  s += Text(18, y0 + ph / 2, y.label, 13, "middle",
            " transform=\"rotate(-90 18 " + Num(y0 + ph / 2) + ")\"");
}

namespace {

struct LegendEntry {
  std::string label, color;
  int kind;  // 0 line, 1 dashed line, 2 marker, 3 box
  Marker marker;
};

std::vector<LegendEntry> LegendEntries(const Panel& p) {
  std::vector<LegendEntry> entries;
  for (const auto& h : p.hists) {
    if (!h.label.empty()) entries.push_back({h.label, h.color, 3, Marker::kNone});
  }
  for (const auto& c : p.curves) {
    if (!c.label.empty()) entries.push_back({c.label, c.color, c.dashed ? 1 : 0, Marker::kNone});
  }
  for (const auto& g : p.graphs) {
    if (g.label.empty()) continue;
    // A joined graph without markers (e.g. fitted lines) shows as a line sample.
    const bool line_only = g.marker == Marker::kNone && g.line;
    entries.push_back({g.label, g.color, line_only ? (g.dashed ? 1 : 0) : 2, g.marker});
  }
  return entries;
}

void AppendLegendEntry(std::string& s, const LegendEntry& e, double lx, double yy) {
  if (e.kind <= 1) {
    s += "<line x1=\"" + Num(lx + 6) + "\" y1=\"" + Num(yy - 4) + "\" x2=\"" + Num(lx + 26) +
         "\" y2=\"" + Num(yy - 4) + "\" stroke=\"" + e.color + "\" stroke-width=\"1.8\"" +
         Dash(e.kind == 1) + "/>\n";
  } else if (e.kind == 2) {
    AppendMarker(s, e.marker == Marker::kNone ? Marker::kCircle : e.marker, lx + 16, yy - 4,
                 e.color);
  } else {
    s += "<rect x=\"" + Num(lx + 8) + "\" y=\"" + Num(yy - 9) +
         "\" width=\"16\" height=\"10\" fill=\"" + e.color + "\" fill-opacity=\"0.25\" stroke=\"" +
         e.color + "\"/>\n";
  }
  s += Text(lx + 32, yy, e.label, 11);
}

}  // namespace

void AppendNotesAndLegend(std::string& s, const Panel& p, const PanelBox& box) {
  for (size_t n = 0; n < p.notes.size(); ++n) {
    s += Text(box.left + 8, box.top + 16 + 15 * n, p.notes[n], 11);
  }
  const std::vector<LegendEntry> entries = LegendEntries(p);
  if (entries.empty() || p.legend == LegendPosition::kNone) return;
  size_t chars = 0;
  for (const auto& e : entries) chars = std::max(chars, e.label.size());
  const double lw = 36 + 6.4 * chars, lh = 8 + 16.0 * entries.size();
  const bool leftside =
      p.legend == LegendPosition::kTopLeft || p.legend == LegendPosition::kBottomLeft;
  const bool topside =
      p.legend == LegendPosition::kTopRight || p.legend == LegendPosition::kTopLeft;
  const double lx = leftside ? box.left + 8 : box.left + box.width - lw - 8;
  const double ly = topside ? box.top + 8 + (leftside ? 15.0 * p.notes.size() : 0.0)
                            : box.top + box.height - lh - 8;
  s += "<rect x=\"" + Num(lx) + "\" y=\"" + Num(ly) + "\" width=\"" + Num(lw) + "\" height=\"" +
       Num(lh) + "\" fill=\"white\" fill-opacity=\"0.85\" stroke=\"#999999\"/>\n";
  for (size_t k = 0; k < entries.size(); ++k) {
    AppendLegendEntry(s, entries[k], lx, ly + 14 + 16.0 * k);
  }
}

}  // namespace sdhcal::plot::svg
