#include "plot/svg_elements.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "plot/layout.h"

namespace sdhcal::plot::svg {
namespace {

constexpr int kTickFont = 11;      ///< px, axis tick labels
constexpr int kColorBarFont = 10;  ///< px, colour-bar tick labels

double Bottom(const PanelBox& box) { return box.top + box.height; }
double Right(const PanelBox& box) { return box.left + box.width; }

// Cuts the segment (x0, y0)-(x1, y1) to the frame (Liang-Barsky); false when nothing is left.
bool ClipSegment(const PanelBox& box, double& x0, double& y0, double& x1, double& y1) {
  double t0 = 0, t1 = 1;
  const double dx = x1 - x0, dy = y1 - y0;
  const double p[4] = {-dx, dx, -dy, dy};
  const double q[4] = {x0 - box.left, Right(box) - x0, y0 - box.top, Bottom(box) - y0};
  for (int k = 0; k < 4; ++k) {
    if (p[k] == 0) {
      if (q[k] < 0) return false;
      continue;
    }
    const double t = q[k] / p[k];
    if (p[k] < 0) {
      t0 = std::max(t0, t);
    } else {
      t1 = std::min(t1, t);
    }
    if (t0 > t1) return false;
  }
  x1 = x0 + t1 * dx;
  y1 = y0 + t1 * dy;
  x0 += t0 * dx;
  y0 += t0 * dy;
  return true;
}

// A polyline through `pts` (px), cut at the frame: one subpath per visible run.
std::string ClippedPath(const PanelBox& box, const std::vector<std::pair<double, double>>& pts) {
  std::string d;
  double last_x = NAN, last_y = NAN;
  for (size_t i = 1; i < pts.size(); ++i) {
    double x0 = pts[i - 1].first, y0 = pts[i - 1].second, x1 = pts[i].first, y1 = pts[i].second;
    if (!std::isfinite(x0) || !std::isfinite(y0) || !std::isfinite(x1) || !std::isfinite(y1)) {
      continue;
    }
    if (!ClipSegment(box, x0, y0, x1, y1)) continue;
    if (!(x0 == last_x && y0 == last_y)) d += (d.empty() ? "M" : " M") + Num(x0) + "," + Num(y0);
    d += " L" + Num(x1) + "," + Num(y1);
    last_x = x1;
    last_y = y1;
  }
  return d;
}

// A small filled arrow head at (x, y) pointing up (dir = -1) or down (+1), its tip there.
std::string Arrow(double x, double y, int dir, const std::string& color) {
  return "<path d=\"M" + Num(x) + "," + Num(y) + " L" + Num(x - 3.2) + "," + Num(y - dir * 6) +
         " L" + Num(x + 3.2) + "," + Num(y - dir * 6) + " Z\" fill=\"" + color + "\"/>\n";
}

}  // namespace

std::string Dash(bool dashed) { return dashed ? " stroke-dasharray=\"6,4\"" : ""; }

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

void AppendColorBar(std::string& s, const HeatMap& h, const PanelBox& box,
                    layout::Occupancy& taken) {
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
  double label_right = bx + bw + 6;
  for (double v : axes::LabelledTicks(z_lo, z_hi, false, space, &zstep)) {
    const double yy = y0 + ph * (1 - (v - z_lo) / (z_hi - z_lo));
    s += "<line x1=\"" + Num(bx + bw) + "\" y1=\"" + Num(yy) + "\" x2=\"" + Num(bx + bw + 4) +
         "\" y2=\"" + Num(yy) + "\" stroke=\"black\"/>\n";
    const std::string label = TickLabel(v, zstep);
    const TextBox tb = TextBoxAt(bx + bw + 6, yy + 4, label, kColorBarFont);
    if (!taken.TryTake(tb)) continue;
    label_right = std::max(label_right, tb.right);
    s += Text(bx + bw + 6, yy + 4, label, kColorBarFont);
  }
  s += "<rect x=\"" + Num(bx) + "\" y=\"" + Num(y0) + "\" width=\"" + Num(bw) + "\" height=\"" +
       Num(ph) + "\" fill=\"none\" stroke=\"black\"/>\n";
  // The label, rotated, right of the tick labels (its glyphs reach 0.93 em left of the
  // baseline once rotated).
  const double zx = std::max(bx + bw + 50, label_right + 3 + kAscentEm * 12);
  const std::string z_label = ShortenToWidth(h.z_label, ph, 12);
  const double zw = TextWidth(z_label, 12);
  taken.Take({zx - kAscentEm * 12, y0 + ph / 2 - zw / 2, zx + kDescentEm * 12,
              y0 + ph / 2 + zw / 2});
  s += Text(zx, y0 + ph / 2, z_label, 12, "middle",
            " transform=\"rotate(-90 " + Num(zx) + " " + Num(y0 + ph / 2) + ")\"");
}

void AppendHists(std::string& s, const std::vector<Hist>& hists, const PanelBox& box) {
  const double top = box.top, bottom = Bottom(box);
  const double x_lo = std::min(box.tx.lo, box.tx.hi), x_hi = std::max(box.tx.lo, box.tx.hi);
  // y (data) to px, held inside the frame: a bin above the range is drawn flat on the frame.
  auto py = [&](double v) {
    if (box.ty.log && v <= 0) return bottom;
    return std::clamp(box.ty(v), top, bottom);
  };
  for (const auto& h : hists) {
    if (h.counts.empty()) continue;
    const double w = (h.hi - h.lo) / h.counts.size();
    const double base = box.ty.log ? bottom : py(0.0);
    std::string d, bars;
    for (size_t b = 0; b < h.counts.size(); ++b) {
      const double lo = std::max(h.lo + b * w, x_lo), hi = std::min(h.lo + (b + 1) * w, x_hi);
      if (!(hi > lo)) continue;  // the bin is outside the x range
      const double yv = py(h.counts[b]);
      d += (d.empty() ? "M" + Num(box.tx(lo)) + "," + Num(base) : std::string()) + " L" +
           Num(box.tx(lo)) + "," + Num(yv) + " L" + Num(box.tx(hi)) + "," + Num(yv);
      if (h.errors && h.counts[b] > 0) {
        const double e = std::sqrt(h.counts[b]), xc = box.tx(h.lo + (b + 0.5) * w);
        if (xc >= box.left && xc <= Right(box)) {
          bars += "M" + Num(xc) + "," + Num(py(h.counts[b] - e)) + " L" + Num(xc) + "," +
                  Num(py(h.counts[b] + e)) + " ";
        }
      }
    }
    if (d.empty()) continue;
    d += " L" + Num(box.tx(std::min(h.hi, x_hi))) + "," + Num(base);
    s += "<path d=\"" + d + "\" fill=\"" + (h.filled ? h.color : std::string("none")) + "\"" +
         (h.filled ? " fill-opacity=\"0.25\"" : "") + " stroke=\"" + h.color +
         "\" stroke-width=\"1.3\"/>\n";
    if (!bars.empty()) {
      bars.pop_back();
      s += "<path d=\"" + bars + "\" stroke=\"" + h.color + "\" stroke-width=\"1\"/>\n";
    }
  }
}

void AppendCurves(std::string& s, const std::vector<Curve>& curves, const PanelBox& box) {
  for (const auto& c : curves) {
    std::vector<std::pair<double, double>> pts;
    for (size_t i = 0; i < c.x.size() && i < c.y.size(); ++i) {
      if (!std::isfinite(c.y[i]) || (box.ty.log && c.y[i] <= 0)) {
        pts.emplace_back(NAN, NAN);  // a gap
        continue;
      }
      pts.emplace_back(box.tx(c.x[i]), box.ty(c.y[i]));
    }
    const std::string d = ClippedPath(box, pts);
    if (d.empty()) continue;
    s += "<path d=\"" + d + "\" fill=\"none\" stroke=\"" + c.color + "\" stroke-width=\"" +
         Num(c.width) + "\"" + Dash(c.dashed) + "/>\n";
  }
}

void AppendHLines(std::string& s, const std::vector<HLine>& lines, const PanelBox& box) {
  for (const auto& l : lines) {
    const double y = box.ty(l.y);
    if (!(y >= box.top && y <= Bottom(box))) continue;
    s += "<line x1=\"" + Num(box.left) + "\" y1=\"" + Num(box.ty(l.y)) + "\" x2=\"" +
         Num(box.left + box.width) + "\" y2=\"" + Num(box.ty(l.y)) + "\" stroke=\"" + l.color +
         "\" stroke-width=\"1\"" + Dash(l.dashed) + "/>\n";
  }
}

namespace {

void AppendGraphLine(std::string& s, const Graph& g, const PanelBox& box, double dx) {
  std::vector<std::pair<double, double>> pts;
  for (size_t i = 0; i < g.x.size(); ++i) {
    if (!std::isfinite(g.y[i])) continue;  // joined across a missing point, as before
    pts.emplace_back(box.tx(g.x[i]) + dx, box.ty(g.y[i]));
  }
  const std::string d = ClippedPath(box, pts);
  if (d.empty()) return;
  s += "<path d=\"" + d + "\" fill=\"none\" stroke=\"" + g.color + "\" stroke-width=\"1.3\"" +
       Dash(g.dashed) + "/>\n";
}

// One vertical error bar from value lo to hi (data) at px, caps `cap` px wide; an end cut by
// the frame gets an arrow at the frame instead of its cap.
void AppendYBar(std::string& s, const PanelBox& box, double px, double lo, double hi, double cap,
                const std::string& color, const std::string& style) {
  double a = box.ty(lo), b = box.ty(hi);  // a: lower end (larger px), b: upper end
  if (a < b) std::swap(a, b);
  const double top = box.top, bottom = Bottom(box);
  if (b > bottom || a < top) return;  // entirely outside
  const bool cut_low = a > bottom, cut_high = b < top;
  a = std::min(a, bottom);
  b = std::max(b, top);
  std::string d = "M" + Num(px) + "," + Num(a) + " L" + Num(px) + "," + Num(b);
  if (!cut_low) d += " M" + Num(px - cap) + "," + Num(a) + " L" + Num(px + cap) + "," + Num(a);
  if (!cut_high) d += " M" + Num(px - cap) + "," + Num(b) + " L" + Num(px + cap) + "," + Num(b);
  s += "<path d=\"" + d + "\" stroke=\"" + color + "\"" + style + "/>\n";
  if (cut_low) s += Arrow(px, bottom, +1, color);
  if (cut_high) s += Arrow(px, top, -1, color);
}

void AppendGraphPoint(std::string& s, const Graph& g, size_t i, const PanelBox& box, double dx) {
  const double px = box.tx(g.x[i]) + dx, py = box.ty(g.y[i]);
  if (px < box.left - 0.01 || px > Right(box) + 0.01) return;  // outside the x range
  if (i < g.y_err_outer.size() && g.y_err_outer[i] > 0 && std::isfinite(g.y_err_outer[i])) {
    AppendYBar(s, box, px, g.y[i] - g.y_err_outer[i], g.y[i] + g.y_err_outer[i], 6, g.color,
               " stroke-width=\"0.8\" opacity=\"0.7\"");
  }
  if (i < g.y_err.size() && g.y_err[i] > 0 && std::isfinite(g.y_err[i])) {
    AppendYBar(s, box, px, g.y[i] - g.y_err[i], g.y[i] + g.y_err[i], 3, g.color,
               " stroke-width=\"1.2\"");
  }
  if (py < box.top || py > Bottom(box)) {
    // The point itself is beyond the y range: an arrow on the frame says where it went.
    if (g.marker != Marker::kNone) {
      s += py < box.top ? Arrow(px, box.top, -1, g.color) : Arrow(px, Bottom(box), +1, g.color);
    }
    return;
  }
  if (i < g.x_err.size() && g.x_err[i] > 0 && std::isfinite(g.x_err[i])) {
    double x0 = box.tx(g.x[i] - g.x_err[i]) + dx, x1 = box.tx(g.x[i] + g.x_err[i]) + dx;
    double y0 = py, y1 = py;
    if (ClipSegment(box, x0, y0, x1, y1)) {
      s += "<path d=\"M" + Num(x0) + "," + Num(y0) + " L" + Num(x1) + "," + Num(y1) +
           "\" stroke=\"" + g.color + "\" stroke-width=\"1.2\"/>\n";
    }
  }
  AppendMarker(s, g.marker, px, py, g.color, g.marker_size);
}

}  // namespace

void AppendGraphs(std::string& s, const std::vector<Graph>& graphs, const PanelBox& box,
                  const std::vector<double>& dx) {
  for (size_t k = 0; k < graphs.size(); ++k) {
    const Graph& g = graphs[k];
    const double off = k < dx.size() ? dx[k] : 0.0;
    if (g.line) AppendGraphLine(s, g, box, off);
    for (size_t i = 0; i < g.x.size(); ++i) {
      if (!std::isfinite(g.x[i]) || !std::isfinite(g.y[i])) continue;
      AppendGraphPoint(s, g, i, box, off);
    }
  }
}

void AppendFrame(std::string& s, const Axis& x, const Axis& y, const std::string& x_title,
                 bool x_labels, const PanelBox& box, layout::Occupancy& taken) {
  const double left = box.left, y0 = box.top, ph = box.height, plot_w = box.width;
  s += "<rect x=\"" + Num(left) + "\" y=\"" + Num(y0) + "\" width=\"" + Num(plot_w) +
       "\" height=\"" + Num(ph) + "\" fill=\"none\" stroke=\"black\" stroke-width=\"1\"/>\n";
  double xstep = 0;
  const axes::LabelSpace x_space{plot_w, true, kTickFont};
  for (double v : axes::LabelledTicks(box.tx.lo, box.tx.hi, x.log, x_space, &xstep)) {
    const double px = box.tx(v);
    s += "<line x1=\"" + Num(px) + "\" y1=\"" + Num(y0 + ph) + "\" x2=\"" + Num(px) +
         "\" y2=\"" + Num(y0 + ph - 5) + "\" stroke=\"black\"/>\n";
    if (!x_labels) continue;
    const std::string label = TickLabel(v, xstep);
    if (taken.TryTake(TextBoxAt(px, y0 + ph + 16, label, kTickFont, "middle"))) {
      s += Text(px, y0 + ph + 16, label, kTickFont, "middle");
    }
  }
  double ystep = 0;
  const axes::LabelSpace y_space{ph, false, kTickFont};
  double widest = 0;
  for (double v : axes::LabelledTicks(box.ty.lo, box.ty.hi, y.log, y_space, &ystep)) {
    const double py = box.ty(v);
    s += "<line x1=\"" + Num(left) + "\" y1=\"" + Num(py) + "\" x2=\"" + Num(left + 5) +
         "\" y2=\"" + Num(py) + "\" stroke=\"black\"/>\n";
    // A label of a stacked panel at its top or bottom edge may meet the neighbour's: the
    // one placed later is left out.
    const std::string label = TickLabel(v, ystep);
    const TextBox tb = TextBoxAt(left - 6, py + 4, label, kTickFont, "end");
    if (!taken.TryTake(tb)) continue;
    widest = std::max(widest, tb.right - tb.left);
    s += Text(left - 6, py + 4, label, kTickFont, "end");
  }
  if (x_labels && !x_title.empty()) {
    const std::string t = ShortenToWidth(x_title, plot_w, 13);
    taken.Take(TextBoxAt(left + plot_w / 2, y0 + ph + 38, t, 13, "middle"));
    s += Text(left + plot_w / 2, y0 + ph + 38, t, 13, "middle");
  }
  // The y title, rotated: its baseline is a vertical line at yx, the glyphs reach 0.93 em to
  // its left and 0.24 em to its right. Smaller (down to 10 px), then shortened, to fit.
  if (y.label.empty()) return;
  int font = 13;
  while (font > 10 && TextWidth(y.label, font) > ph - 2) --font;
  const std::string label = ShortenToWidth(y.label, ph - 2, font);
  const double yx = std::max(1 + kAscentEm * font, left - 6 - widest - 3 - kDescentEm * font);
  const double w = TextWidth(label, font), yc = y0 + ph / 2;
  taken.Take({yx - kAscentEm * font, yc - w / 2, yx + kDescentEm * font, yc + w / 2});
  s += Text(yx, yc, label, font, "middle",
            " transform=\"rotate(-90 " + Num(yx) + " " + Num(yc) + ")\"");
}

}  // namespace sdhcal::plot::svg
