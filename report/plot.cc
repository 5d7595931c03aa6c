#include "report/plot.h"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string_view>

#include "reco/io/atomic_file.h"
#include "report/plot_axes.h"

namespace sdhcal::plot {
namespace {

using axes::AddX;
using axes::AddY;
using axes::AxisTicks;
using axes::Range;
using axes::Resolve;
using axes::Transform;

constexpr double kLeft = 74, kRightPlain = 22, kRightColorBar = 92, kTopTitle = 36,
                 kTopPlain = 14, kBottom = 50, kGap = 8;
constexpr const char* kFont = "DejaVu Sans, Helvetica, Arial, sans-serif";
constexpr const char* kIdPlaceholder = "@ID@";

std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

void MarkerSvg(std::string& s, Marker m, double x, double y, const std::string& color,
               double r = 3.6) {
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

std::string Text(double x, double y, const std::string& text, int size,
                 const char* anchor = "start", const std::string& extra = "") {
  return "<text x=\"" + Num(x) + "\" y=\"" + Num(y) + "\" font-size=\"" +
         std::to_string(size) + "\" text-anchor=\"" + anchor + "\"" + extra + ">" +
         EscapeXml(text) + "</text>\n";
}

std::string Dash(bool dashed) { return dashed ? " stroke-dasharray=\"6,4\"" : ""; }

uint64_t Fnv1a(std::string_view s) {
  uint64_t h = 1469598103934665603ull;
  for (unsigned char c : s) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

}  // namespace

std::string EscapeXml(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string ColorScale(double z) {
  // Piecewise-linear ramp through dark blue, teal, green, yellow (viridis-like).
  static const double stops[5][3] = {
      {68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {94, 201, 98}, {253, 231, 37}};
  z = std::clamp(std::isfinite(z) ? z : 0.0, 0.0, 1.0);
  const double pos = z * 4;
  const int i = std::min(3, static_cast<int>(pos));
  const double f = pos - i;
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x",
                static_cast<int>(std::lround(stops[i][0] + f * (stops[i + 1][0] - stops[i][0]))),
                static_cast<int>(std::lround(stops[i][1] + f * (stops[i + 1][1] - stops[i][1]))),
                static_cast<int>(std::lround(stops[i][2] + f * (stops[i + 1][2] - stops[i][2]))));
  return buf;
}

Panel& Figure::AddPanel(double height_weight) {
  panels_.emplace_back();
  panels_.back().height_weight = height_weight;
  return panels_.back();
}

std::string Figure::ToSvg() const {
  std::string s;
  const bool any_heatmap =
      std::any_of(panels_.begin(), panels_.end(), [](const Panel& p) { return p.heatmap.has_value(); });
  const double right = any_heatmap ? kRightColorBar : kRightPlain;
  const double top = title_.empty() ? kTopPlain : kTopTitle;
  const double plot_w = width_ - kLeft - right;
  s += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + std::to_string(width_) +
       "\" height=\"" + std::to_string(height_) + "\" viewBox=\"0 0 " + std::to_string(width_) +
       " " + std::to_string(height_) + "\" font-family=\"" + kFont + "\">\n";
  s += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  if (!title_.empty()) {
    s += Text(width_ / 2.0, 22, title_, 15, "middle", " font-weight=\"bold\"");
  }
  if (panels_.empty()) return s + "</svg>\n";

  // Shared x range.
  const Axis& xspec = panels_.front().x;
  Range xdata;
  bool x_exact = false;
  for (const auto& p : panels_) {
    AddX(p, xdata, xspec.log);
    x_exact |= p.heatmap.has_value() || !p.hists.empty();
  }
  const auto [x_lo, x_hi] = Resolve(xspec, xdata, x_exact);
  std::string x_label = panels_.back().x.label.empty() ? xspec.label : panels_.back().x.label;

  double total_weight = 0;
  for (const auto& p : panels_) total_weight += p.height_weight;
  const double avail = height_ - top - kBottom - kGap * (panels_.size() - 1);
  double y0 = top;
  for (size_t pi = 0; pi < panels_.size(); ++pi) {
    const Panel& p = panels_[pi];
    const bool bottom = pi + 1 == panels_.size();
    const double ph = avail * p.height_weight / total_weight;
    Range ydata;
    AddY(p, ydata, p.y.log);
    const auto [y_lo, y_hi] = Resolve(p.y, ydata, p.heatmap.has_value());
    const Transform tx{x_lo, x_hi, kLeft, kLeft + plot_w, xspec.log};
    const Transform ty{y_lo, y_hi, y0 + ph, y0, p.y.log};
    const std::string clip = std::string("clip-") + kIdPlaceholder + "-" + std::to_string(pi);
    s += "<clipPath id=\"" + clip + "\"><rect x=\"" + Num(kLeft) + "\" y=\"" + Num(y0) +
         "\" width=\"" + Num(plot_w) + "\" height=\"" + Num(ph) + "\"/></clipPath>\n";
    s += "<g clip-path=\"url(#" + clip + ")\">\n";
    std::string after_clip;

    if (p.heatmap) {
      const HeatMap& h = *p.heatmap;
      Range z;
      for (double v : h.values) z.Add(v);
      double z_lo = std::isnan(h.z_min) ? (z.valid() ? z.lo : 0.0) : h.z_min;
      double z_hi = std::isnan(h.z_max) ? (z.valid() ? z.hi : 1.0) : h.z_max;
      if (!(z_hi > z_lo)) z_hi = z_lo + 1;
      const double cw = (h.x_hi - h.x_lo) / std::max(h.nx, 1),
                   ch = (h.y_hi - h.y_lo) / std::max(h.ny, 1);
      for (int iy = 0; iy < h.ny; ++iy) {
        for (int ix = 0; ix < h.nx; ++ix) {
          const double v = h.values[static_cast<size_t>(iy) * h.nx + ix];
          if (h.skip_nan && std::isnan(v)) continue;
          const double px0 = tx(h.x_lo + ix * cw), px1 = tx(h.x_lo + (ix + 1) * cw);
          const double py0 = ty(h.y_lo + (iy + 1) * ch), py1 = ty(h.y_lo + iy * ch);
          const std::string fill =
              std::isfinite(v) ? ColorScale((v - z_lo) / (z_hi - z_lo)) : "#e8e8e8";
          s += "<rect x=\"" + Num(px0) + "\" y=\"" + Num(py0) + "\" width=\"" +
               Num(px1 - px0 + 0.3) + "\" height=\"" + Num(py1 - py0 + 0.3) + "\" fill=\"" +
               fill + "\"/>\n";
        }
      }
      // Colour bar in the right margin (drawn after the clipped group).
      const double bx = kLeft + plot_w + 14, bw = 14;
      const int steps = 64;
      for (int k = 0; k < steps; ++k) {
        const double f0 = static_cast<double>(k) / steps;
        const double yb = y0 + ph * (1 - f0 - 1.0 / steps);
        after_clip += "<rect x=\"" + Num(bx) + "\" y=\"" + Num(yb) + "\" width=\"" + Num(bw) +
                      "\" height=\"" + Num(ph / steps + 0.5) + "\" fill=\"" +
                      ColorScale(f0 + 0.5 / steps) + "\"/>\n";
      }
      double zstep = 0;
      for (double v : AxisTicks(z_lo, z_hi, false, &zstep)) {
        const double yy = y0 + ph * (1 - (v - z_lo) / (z_hi - z_lo));
        after_clip += "<line x1=\"" + Num(bx + bw) + "\" y1=\"" + Num(yy) + "\" x2=\"" +
                      Num(bx + bw + 4) + "\" y2=\"" + Num(yy) + "\" stroke=\"black\"/>\n";
        after_clip += Text(bx + bw + 6, yy + 4, TickLabel(v, zstep), 10);
      }
      after_clip += "<rect x=\"" + Num(bx) + "\" y=\"" + Num(y0) + "\" width=\"" + Num(bw) +
                    "\" height=\"" + Num(ph) + "\" fill=\"none\" stroke=\"black\"/>\n";
      after_clip += Text(bx + bw + 50, y0 + ph / 2, h.z_label, 12, "middle",
                         " transform=\"rotate(-90 " + Num(bx + bw + 50) + " " +
                             Num(y0 + ph / 2) + ")\"");
    }

    for (const auto& h : p.hists) {
      if (h.counts.empty()) continue;
      const double w = (h.hi - h.lo) / h.counts.size();
      const double base = p.y.log ? y_lo : std::max(0.0, y_lo);
      std::string d = "M" + Num(tx(h.lo)) + "," + Num(ty(base));
      for (size_t b = 0; b < h.counts.size(); ++b) {
        const double yv = p.y.log ? std::max(h.counts[b], y_lo) : h.counts[b];
        d += " L" + Num(tx(h.lo + b * w)) + "," + Num(ty(yv)) + " L" +
             Num(tx(h.lo + (b + 1) * w)) + "," + Num(ty(yv));
      }
      d += " L" + Num(tx(h.hi)) + "," + Num(ty(base));
      s += "<path d=\"" + d + "\" fill=\"" + (h.filled ? h.color : std::string("none")) + "\"" +
           (h.filled ? " fill-opacity=\"0.25\"" : "") + " stroke=\"" + h.color +
           "\" stroke-width=\"1.3\"/>\n";
    }
    for (const auto& c : p.curves) {
      std::string d;
      for (size_t i = 0; i < c.x.size() && i < c.y.size(); ++i) {
        if (!std::isfinite(c.y[i]) || (p.y.log && c.y[i] <= 0)) continue;
        d += (d.empty() ? "M" : " L") + Num(tx(c.x[i])) + "," + Num(ty(c.y[i]));
      }
      if (d.empty()) continue;
      s += "<path d=\"" + d + "\" fill=\"none\" stroke=\"" + c.color + "\" stroke-width=\"" +
           Num(c.width) + "\"" + Dash(c.dashed) + "/>\n";
    }
    for (const auto& l : p.hlines) {
      s += "<line x1=\"" + Num(kLeft) + "\" y1=\"" + Num(ty(l.y)) + "\" x2=\"" +
           Num(kLeft + plot_w) + "\" y2=\"" + Num(ty(l.y)) + "\" stroke=\"" + l.color +
           "\" stroke-width=\"1\"" + Dash(l.dashed) + "/>\n";
    }
    for (const auto& g : p.graphs) {
      if (g.line) {
        std::string d;
        for (size_t i = 0; i < g.x.size(); ++i) {
          if (!std::isfinite(g.y[i])) continue;
          d += (d.empty() ? "M" : " L") + Num(tx(g.x[i])) + "," + Num(ty(g.y[i]));
        }
        if (!d.empty()) {
          s += "<path d=\"" + d + "\" fill=\"none\" stroke=\"" + g.color +
               "\" stroke-width=\"1.3\"" + Dash(g.dashed) + "/>\n";
        }
      }
      for (size_t i = 0; i < g.x.size(); ++i) {
        if (!std::isfinite(g.x[i]) || !std::isfinite(g.y[i])) continue;
        const double px = tx(g.x[i]), py = ty(g.y[i]);
        if (i < g.y_err.size() && g.y_err[i] > 0) {
          const double a = ty(g.y[i] - g.y_err[i]), b = ty(g.y[i] + g.y_err[i]);
          s += "<path d=\"M" + Num(px) + "," + Num(a) + " L" + Num(px) + "," + Num(b) + " M" +
               Num(px - 3) + "," + Num(a) + " L" + Num(px + 3) + "," + Num(a) + " M" +
               Num(px - 3) + "," + Num(b) + " L" + Num(px + 3) + "," + Num(b) + "\" stroke=\"" +
               g.color + "\" stroke-width=\"1.2\"/>\n";
        }
        if (i < g.x_err.size() && g.x_err[i] > 0) {
          s += "<path d=\"M" + Num(tx(g.x[i] - g.x_err[i])) + "," + Num(py) + " L" +
               Num(tx(g.x[i] + g.x_err[i])) + "," + Num(py) + "\" stroke=\"" + g.color +
               "\" stroke-width=\"1.2\"/>\n";
        }
        MarkerSvg(s, g.marker, px, py, g.color, g.marker_size);
      }
    }
    s += "</g>\n" + after_clip;

    // Frame, ticks and labels.
    s += "<rect x=\"" + Num(kLeft) + "\" y=\"" + Num(y0) + "\" width=\"" + Num(plot_w) +
         "\" height=\"" + Num(ph) + "\" fill=\"none\" stroke=\"black\" stroke-width=\"1\"/>\n";
    double xstep = 0;
    for (double v : AxisTicks(x_lo, x_hi, xspec.log, &xstep)) {
      const double px = tx(v);
      s += "<line x1=\"" + Num(px) + "\" y1=\"" + Num(y0 + ph) + "\" x2=\"" + Num(px) +
           "\" y2=\"" + Num(y0 + ph - 5) + "\" stroke=\"black\"/>\n";
      if (bottom) s += Text(px, y0 + ph + 16, TickLabel(v, xstep), 11, "middle");
    }
    double ystep = 0;
    for (double v : AxisTicks(y_lo, y_hi, p.y.log, &ystep)) {
      const double py = ty(v);
      s += "<line x1=\"" + Num(kLeft) + "\" y1=\"" + Num(py) + "\" x2=\"" + Num(kLeft + 5) +
           "\" y2=\"" + Num(py) + "\" stroke=\"black\"/>\n";
      s += Text(kLeft - 6, py + 4, TickLabel(v, ystep), 11, "end");
    }
    if (bottom) s += Text(kLeft + plot_w / 2, y0 + ph + 38, x_label, 13, "middle");
    s += Text(18, y0 + ph / 2, p.y.label, 13, "middle",
              " transform=\"rotate(-90 18 " + Num(y0 + ph / 2) + ")\"");

    // Notes (top-left) and legend.
    for (size_t n = 0; n < p.notes.size(); ++n) {
      s += Text(kLeft + 8, y0 + 16 + 15 * n, p.notes[n], 11);
    }
    struct Entry {
      std::string label, color;
      int kind;  // 0 line, 1 dashed line, 2 marker, 3 box
      Marker marker;
    };
    std::vector<Entry> entries;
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
    if (!entries.empty() && p.legend != LegendPosition::kNone) {
      size_t chars = 0;
      for (const auto& e : entries) chars = std::max(chars, e.label.size());
      const double lw = 36 + 6.4 * chars, lh = 8 + 16.0 * entries.size();
      const bool leftside = p.legend == LegendPosition::kTopLeft ||
                            p.legend == LegendPosition::kBottomLeft;
      const bool topside = p.legend == LegendPosition::kTopRight ||
                           p.legend == LegendPosition::kTopLeft;
      const double lx = leftside ? kLeft + 8 : kLeft + plot_w - lw - 8;
      const double ly = topside ? y0 + 8 + (leftside ? 15.0 * p.notes.size() : 0.0)
                                : y0 + ph - lh - 8;
      s += "<rect x=\"" + Num(lx) + "\" y=\"" + Num(ly) + "\" width=\"" + Num(lw) +
           "\" height=\"" + Num(lh) +
           "\" fill=\"white\" fill-opacity=\"0.85\" stroke=\"#999999\"/>\n";
      for (size_t k = 0; k < entries.size(); ++k) {
        const Entry& e = entries[k];
        const double yy = ly + 14 + 16.0 * k;
        if (e.kind <= 1) {
          s += "<line x1=\"" + Num(lx + 6) + "\" y1=\"" + Num(yy - 4) + "\" x2=\"" +
               Num(lx + 26) + "\" y2=\"" + Num(yy - 4) + "\" stroke=\"" + e.color +
               "\" stroke-width=\"1.8\"" + Dash(e.kind == 1) + "/>\n";
        } else if (e.kind == 2) {
          MarkerSvg(s, e.marker == Marker::kNone ? Marker::kCircle : e.marker, lx + 16, yy - 4,
                    e.color);
        } else {
          s += "<rect x=\"" + Num(lx + 8) + "\" y=\"" + Num(yy - 9) +
               "\" width=\"16\" height=\"10\" fill=\"" + e.color +
               "\" fill-opacity=\"0.25\" stroke=\"" + e.color + "\"/>\n";
        }
        s += Text(lx + 32, yy, e.label, 11);
      }
    }
    y0 += ph + kGap;
  }
  s += "</svg>\n";
  // Unique, deterministic ids (figures may be inlined together into one HTML page).
  char id[20];
  std::snprintf(id, sizeof id, "%016llx", static_cast<unsigned long long>(Fnv1a(s)));
  for (size_t pos = s.find(kIdPlaceholder); pos != std::string::npos;
       pos = s.find(kIdPlaceholder, pos)) {
    s.replace(pos, std::strlen(kIdPlaceholder), id);
  }
  return s;
}

void Figure::Save(const std::string& path) const { WriteFileAtomically(path, ToSvg()); }

std::string GridSvg(const std::vector<const Figure*>& figures, int columns,
                    const std::string& title) {
  columns = std::max(columns, 1);
  const double top = title.empty() ? 0.0 : 30.0;
  std::vector<double> row_y = {top};
  double width = 0;
  for (size_t r = 0; r * columns < figures.size(); ++r) {
    double w = 0, h = 0;
    for (size_t c = r * columns; c < std::min(figures.size(), (r + 1) * columns); ++c) {
      w += figures[c]->width();
      h = std::max<double>(h, figures[c]->height());
    }
    width = std::max(width, w);
    row_y.push_back(row_y.back() + h);
  }
  const std::string w = std::to_string(static_cast<int>(width)),
                    h = std::to_string(static_cast<int>(row_y.back()));
  std::string s = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + w + "\" height=\"" + h +
                  "\" viewBox=\"0 0 " + w + " " + h + "\" font-family=\"" + kFont + "\">\n";
  s += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  if (!title.empty()) s += Text(width / 2, 21, title, 16, "middle", " font-weight=\"bold\"");
  double x = 0;
  for (size_t i = 0; i < figures.size(); ++i) {
    if (i % columns == 0) x = 0;
    std::string inner = figures[i]->ToSvg();
    // Nested <svg>: positioned by x/y, its ids already unique (hash of its own content).
    inner.replace(0, 4, "<svg x=\"" + Num(x) + "\" y=\"" + Num(row_y[i / columns]) + "\"");
    s += inner;
    x += figures[i]->width();
  }
  return s + "</svg>\n";
}

}  // namespace sdhcal::plot
