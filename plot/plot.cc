#include "plot/plot.h"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string_view>

#include "plot/layout.h"
#include "plot/plot_axes.h"
#include "plot/svg_elements.h"
#include "plot/svg_legend.h"
#include "plot/text_metrics.h"

namespace sdhcal::plot {
namespace {

using axes::Range;
using svg::Num;
using svg::Text;

constexpr double kLeft = 74, kRightPlain = 22, kRightColorBar = 92, kTopPlain = 14,
                 kBottom = 50, kGap = 8;
constexpr double kTitleFont = 15, kTitlePitch = 18;  ///< px: the title's size and line pitch
constexpr int kMaxHeadroomSteps = 6;  ///< y headroom tries (each +15 % of the range)
constexpr const char* kFont = "DejaVu Sans, Helvetica, Arial, sans-serif";
constexpr const char* kIdPlaceholder = "@ID@";

uint64_t Fnv1a(std::string_view s) {
  uint64_t h = 1469598103934665603ull;
  for (unsigned char c : s) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

// The <svg> root and its white background.
std::string SvgOpen(int width, int height) {
  const std::string w = std::to_string(width), h = std::to_string(height);
  return "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + w + "\" height=\"" + h +
         "\" viewBox=\"0 0 " + w + " " + h + "\" font-family=\"" + kFont + "\">\n" +
         "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
}

// One panel: the clipped data elements, then the colour bar, frame, ticks, notes, legend.
void AppendPanel(std::string& s, const Panel& p, size_t index, const svg::PanelBox& box,
                 const Axis& x, const std::string& x_title, bool bottom,
                 const svg::PanelBlocks& blocks, layout::Occupancy& taken) {
  const std::string clip = std::string("clip-") + kIdPlaceholder + "-" + std::to_string(index);
  const double m = svg::kClipMargin;
  s += "<clipPath id=\"" + clip + "\"><rect x=\"" + Num(box.left - m) + "\" y=\"" +
       Num(box.top - m) + "\" width=\"" + Num(box.width + 2 * m) + "\" height=\"" +
       Num(box.height + 2 * m) + "\"/></clipPath>\n";
  s += "<g clip-path=\"url(#" + clip + ")\">\n";
  if (p.heatmap) svg::AppendHeatMapCells(s, *p.heatmap, box);
  svg::AppendHists(s, p.hists, box);
  svg::AppendCurves(s, p.curves, box);
  svg::AppendHLines(s, p.hlines, box);
  svg::AppendGraphs(s, p.graphs, box,
                    p.dodge ? layout::DodgeOffsets(p, box) : std::vector<double>{});
  s += "</g>\n";
  if (p.heatmap) svg::AppendColorBar(s, *p.heatmap, box, taken);
  svg::AppendFrame(s, x, p.y, x_title, bottom, box, taken);
  svg::AppendNotesAndLegend(s, p, blocks, box.width - 12);
}

// Places the notes and the legend of `p` where they cover no data, raising an automatic
// y maximum by steps of 15 % of the range while no place is free. Returns the blocks and
// updates *box (its y range) to the one used.
svg::PanelBlocks PlaceBlocks(const Panel& p, svg::PanelBox* box, const layout::Occupancy& taken) {
  svg::PanelBlocks blocks;
  const double max_w = box->width - 12;
  const layout::Block notes{svg::NotesWidth(p, max_w), svg::NotesHeight(p)};
  const bool want_legend = p.legend != LegendPosition::kNone && svg::LegendHeight(p) > 0;
  const layout::Block legend{svg::LegendWidth(p, max_w), svg::LegendHeight(p)};
  blocks.notes = !p.notes.empty();
  blocks.legend = want_legend;
  if (!blocks.notes && !blocks.legend) return blocks;
  const bool can_grow = std::isnan(p.y.max) && !p.heatmap.has_value();
  const svg::PanelBox start = *box;
  for (int step = 0; step <= kMaxHeadroomSteps; ++step) {
    svg::PanelBox b = start;
    if (step > 0) {
      const double f = 1 + 0.15 * step;
      if (b.ty.log) {
        const double l0 = std::log10(b.ty.lo), l1 = std::log10(b.ty.hi);
        b.ty.hi = std::pow(10.0, l0 + f * (l1 - l0));
      } else {
        b.ty.hi = b.ty.lo + f * (b.ty.hi - b.ty.lo);
      }
      b.y_hi = b.ty.hi;
    }
    const std::vector<layout::Point> data = layout::DataPoints(p, b);
    layout::Occupancy here = taken;
    bool ok = true;
    if (blocks.notes) {
      ok &= layout::PlaceBlock(notes, LegendPosition::kTopLeft, b, data, here, &blocks.notes_box);
      here.Take(blocks.notes_box);
    }
    if (blocks.legend) {
      ok &= layout::PlaceBlock(legend, p.legend, b, data, here, &blocks.legend_box);
    }
    *box = b;
    if (ok || !can_grow) break;
  }
  return blocks;
}

// Replaces the id placeholder by a hash of the document: unique, deterministic ids (figures
// may be inlined together into one HTML page).
void StampIds(std::string& s) {
  char id[20];
  std::snprintf(id, sizeof id, "%016llx", static_cast<unsigned long long>(Fnv1a(s)));
  for (size_t pos = s.find(kIdPlaceholder); pos != std::string::npos;
       pos = s.find(kIdPlaceholder, pos)) {
    s.replace(pos, std::strlen(kIdPlaceholder), id);
  }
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
  const bool any_heatmap = std::any_of(panels_.begin(), panels_.end(),
                                       [](const Panel& p) { return p.heatmap.has_value(); });
  const double right = any_heatmap ? kRightColorBar : kRightPlain;
  layout::Occupancy taken;
  std::string s = SvgOpen(width_, height_);
  // The title: bold, wrapped onto two lines (then shortened) to fit the width.
  const std::vector<std::string> title_lines =
      title_.empty() ? std::vector<std::string>{}
                     : layout::WrapTitle(title_, width_ - 16, kTitleFont);
  for (size_t k = 0; k < title_lines.size(); ++k) {
    const double baseline = 22 + kTitlePitch * k;
    taken.Take(TextBoxAt(width_ / 2.0, baseline, title_lines[k], kTitleFont, "middle", true));
    s += Text(width_ / 2.0, baseline, title_lines[k], kTitleFont, "middle",
              " font-weight=\"bold\"");
  }
  const double top =
      title_lines.empty() ? kTopPlain : 22 + kTitlePitch * (title_lines.size() - 1) + 14;
  const double plot_w = width_ - kLeft - right;
  if (panels_.empty()) return s + "</svg>\n";

  // Shared x range.
  const Axis& xspec = panels_.front().x;
  Range xdata;
  bool x_exact = false;
  for (const auto& p : panels_) {
    axes::AddX(p, xdata, xspec.log);
    x_exact |= p.heatmap.has_value() || !p.hists.empty();
  }
  const auto [x_lo, x_hi] = axes::Resolve(xspec, xdata, x_exact);
  const std::string x_title = panels_.back().x.label.empty() ? xspec.label : panels_.back().x.label;

  double total_weight = 0;
  for (const auto& p : panels_) total_weight += p.height_weight;
  const double avail = height_ - top - kBottom - kGap * (panels_.size() - 1);
  double y0 = top;
  for (size_t pi = 0; pi < panels_.size(); ++pi) {
    const Panel& p = panels_[pi];
    const double ph = avail * p.height_weight / total_weight;
    Range ydata;
    axes::AddY(p, ydata, p.y.log);
    const auto [y_lo, y_hi] = axes::Resolve(p.y, ydata, p.heatmap.has_value());
    svg::PanelBox box{{x_lo, x_hi, kLeft, kLeft + plot_w, xspec.log},
                      {y_lo, y_hi, y0 + ph, y0, p.y.log},
                      kLeft, y0, plot_w, ph, y_lo, y_hi, p.y.log};
    const svg::PanelBlocks blocks = PlaceBlocks(p, &box, taken);
    if (blocks.notes) taken.Take(blocks.notes_box);
    if (blocks.legend) taken.Take(blocks.legend_box);
    AppendPanel(s, p, pi, box, xspec, x_title, pi + 1 == panels_.size(), blocks, taken);
    y0 += ph + kGap;
  }
  s += "</svg>\n";
  StampIds(s);
  return s;
}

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
  std::string s = SvgOpen(static_cast<int>(width), static_cast<int>(row_y.back()));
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
