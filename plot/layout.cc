#include "plot/layout.h"

#include <algorithm>
#include <cmath>

namespace sdhcal::plot::layout {
namespace {

constexpr double kStep = 3.0;   ///< px between sampled data points
constexpr double kInset = 6.0;  ///< px between a block and the frame
constexpr double kGrid = 8.0;   ///< px between the positions tried after the named ones

bool InFrame(const svg::PanelBox& box, double x, double y) {
  return x >= box.left && x <= box.left + box.width && y >= box.top && y <= box.top + box.height;
}

// Samples the segment (x0, y0)-(x1, y1) every kStep px into `out` (inside the frame only).
void Segment(const svg::PanelBox& box, double x0, double y0, double x1, double y1,
             std::vector<Point>& out) {
  if (!std::isfinite(x0) || !std::isfinite(y0) || !std::isfinite(x1) || !std::isfinite(y1)) {
    return;
  }
  const int n = std::min(2000, std::max(1, static_cast<int>(std::hypot(x1 - x0, y1 - y0) / kStep)));
  for (int k = 0; k <= n; ++k) {
    const double x = x0 + (x1 - x0) * k / n, y = y0 + (y1 - y0) * k / n;
    if (InFrame(box, x, y)) out.push_back({x, y});
  }
}

double Clamp(double v, double lo, double hi) { return std::min(std::max(v, lo), hi); }

}  // namespace

bool Occupancy::Free(const TextBox& box, double gap) const {
  return std::none_of(taken_.begin(), taken_.end(),
                      [&](const TextBox& t) { return t.Overlaps(box, gap); });
}

bool Occupancy::TryTake(const TextBox& box, double gap) {
  if (!Free(box, gap)) return false;
  Take(box);
  return true;
}

std::vector<double> DodgeOffsets(const Panel& p, const svg::PanelBox& box) {
  const size_t n = p.graphs.size();
  std::vector<double> offset(n, 0.0);
  std::vector<size_t> crowded;  // graphs with a marker on an earlier graph's marker
  for (size_t a = 0; a < n; ++a) {
    const Graph& ga = p.graphs[a];
    if (ga.marker == Marker::kNone) continue;
    bool hit = false;
    for (size_t b = 0; b < a && !hit; ++b) {
      const Graph& gb = p.graphs[b];
      if (gb.marker == Marker::kNone) continue;
      const double size = 2 * std::max(ga.marker_size, gb.marker_size);
      for (size_t i = 0; i < ga.x.size() && !hit; ++i) {
        for (size_t j = 0; j < gb.x.size() && !hit; ++j) {
          hit = std::abs(box.tx(ga.x[i]) - box.tx(gb.x[j])) < size &&
                std::abs(box.ty(ga.y[i]) - box.ty(gb.y[j])) < size;
        }
      }
      if (hit && std::find(crowded.begin(), crowded.end(), b) == crowded.end()) {
        crowded.push_back(b);
      }
    }
    if (hit) crowded.push_back(a);
  }
  std::sort(crowded.begin(), crowded.end());
  // One marker size apart, but no more than the points' spacing allows: the crowded series
  // interleave evenly between neighbouring x values (e.g. the bins of a layer profile).
  double size = 0, spacing = 1e300;
  for (size_t g : crowded) {
    size = std::max(size, 2 * p.graphs[g].marker_size + 1);
    std::vector<double> px;
    for (double x : p.graphs[g].x) px.push_back(box.tx(x));
    std::sort(px.begin(), px.end());
    for (size_t i = 1; i < px.size(); ++i) {
      if (px[i] - px[i - 1] > 0.5) spacing = std::min(spacing, px[i] - px[i - 1]);
    }
  }
  if (!crowded.empty()) size = std::min(size, spacing / crowded.size());
  for (size_t k = 0; k < crowded.size(); ++k) {
    offset[crowded[k]] = (k - 0.5 * (crowded.size() - 1.0)) * size;
  }
  return offset;
}

std::vector<Point> DataPoints(const Panel& p, const svg::PanelBox& box) {
  std::vector<Point> out;
  const double top = box.top, bottom = box.top + box.height;
  for (const Hist& h : p.hists) {
    if (h.counts.empty()) continue;
    const double w = (h.hi - h.lo) / h.counts.size();
    double prev = box.ty.log ? bottom : Clamp(box.ty(0.0), top, bottom);
    for (size_t b = 0; b < h.counts.size(); ++b) {
      const double x0 = box.tx(h.lo + b * w), x1 = box.tx(h.lo + (b + 1) * w);
      const double y = (box.ty.log && h.counts[b] <= 0) ? bottom
                                                        : Clamp(box.ty(h.counts[b]), top, bottom);
      Segment(box, x0, prev, x0, y, out);
      Segment(box, x0, y, x1, y, out);
      prev = y;
      if (h.errors && h.counts[b] > 0) {
        const double e = std::sqrt(h.counts[b]), xc = 0.5 * (x0 + x1);
        Segment(box, xc, Clamp(box.ty(h.counts[b] - e), top, bottom), xc,
                Clamp(box.ty(h.counts[b] + e), top, bottom), out);
      }
    }
  }
  for (const Curve& c : p.curves) {
    for (size_t i = 1; i < c.x.size() && i < c.y.size(); ++i) {
      if (box.ty.log && (c.y[i] <= 0 || c.y[i - 1] <= 0)) continue;
      Segment(box, box.tx(c.x[i - 1]), box.ty(c.y[i - 1]), box.tx(c.x[i]), box.ty(c.y[i]), out);
    }
  }
  const std::vector<double> dx = DodgeOffsets(p, box);
  for (size_t g = 0; g < p.graphs.size(); ++g) {
    const Graph& gr = p.graphs[g];
    for (size_t i = 0; i < gr.x.size() && i < gr.y.size(); ++i) {
      if (!std::isfinite(gr.x[i]) || !std::isfinite(gr.y[i])) continue;
      const double px = box.tx(gr.x[i]) + dx[g], py = box.ty(gr.y[i]);
      if (gr.line && i > 0 && std::isfinite(gr.y[i - 1])) {
        Segment(box, box.tx(gr.x[i - 1]) + dx[g], box.ty(gr.y[i - 1]), px, py, out);
      }
      if (gr.marker != Marker::kNone) {
        const double r = gr.marker_size;
        for (const Point q : {Point{px, py}, Point{px - r, py}, Point{px + r, py},
                              Point{px, py - r}, Point{px, py + r}}) {
          if (InFrame(box, q.x, q.y)) out.push_back(q);
        }
      }
      double e = i < gr.y_err.size() ? gr.y_err[i] : 0.0;
      if (i < gr.y_err_outer.size() && std::isfinite(gr.y_err_outer[i])) {
        e = std::max(e, gr.y_err_outer[i]);
      }
      if (e > 0 && std::isfinite(e)) {
        Segment(box, px, Clamp(box.ty(gr.y[i] - e), top, bottom), px,
                Clamp(box.ty(gr.y[i] + e), top, bottom), out);
      }
      const double ex = i < gr.x_err.size() ? gr.x_err[i] : 0.0;
      if (ex > 0 && std::isfinite(ex)) {
        Segment(box, box.tx(gr.x[i] - ex) + dx[g], py, box.tx(gr.x[i] + ex) + dx[g], py, out);
      }
    }
  }
  return out;
}

bool PlaceBlock(const Block& b, LegendPosition preferred, const svg::PanelBox& box,
                const std::vector<Point>& data, const Occupancy& taken, TextBox* where) {
  const double l = box.left + kInset, r = box.left + box.width - kInset - b.width;
  const double t = box.top + kInset, btm = box.top + box.height - kInset - b.height;
  const double cx = box.left + 0.5 * (box.width - b.width);
  const double cy = box.top + 0.5 * (box.height - b.height);
  std::vector<Point> corners;  // top-left corners of the candidates, preferred first
  switch (preferred) {
    case LegendPosition::kTopLeft: corners = {{l, t}, {r, t}, {l, btm}, {r, btm}}; break;
    case LegendPosition::kBottomRight: corners = {{r, btm}, {l, btm}, {r, t}, {l, t}}; break;
    case LegendPosition::kBottomLeft: corners = {{l, btm}, {r, btm}, {l, t}, {r, t}}; break;
    default: corners = {{r, t}, {l, t}, {r, btm}, {l, btm}}; break;
  }
  for (const Point q : {Point{cx, t}, Point{cx, btm}, Point{l, cy}, Point{r, cy}}) {
    corners.push_back(q);
  }
  // Then every position on a grid of kGrid px, row by row from the top.
  const size_t named = corners.size();
  for (double y = t; y <= btm; y += kGrid) {
    for (double x = l; x <= r; x += kGrid) corners.push_back({x, y});
  }
  size_t best_count = data.size() + 1;
  bool found = false;
  for (size_t k = 0; k < corners.size(); ++k) {
    const Point q = corners[k];
    if (q.x < box.left || q.y < box.top) continue;  // the block is larger than the frame
    const TextBox cand{q.x, q.y, q.x + b.width, q.y + b.height};
    if (!taken.Free(cand)) continue;
    // Points are kStep apart along a line: a margin of kStep keeps a line crossing a
    // corner between two samples out too.
    const TextBox wide{cand.left - kStep, cand.top - kStep, cand.right + kStep,
                       cand.bottom + kStep};
    size_t n = 0;
    for (const Point& d : data) n += wide.Contains(d.x, d.y) ? 1 : 0;
    if (n > 0 && k >= named) continue;  // grid positions only count when free
    if (n < best_count) {
      best_count = n;
      *where = cand;
      found = true;
    }
    if (n == 0) return true;
  }
  if (!found) *where = TextBox{l, t, l + b.width, t + b.height};
  return false;
}

std::vector<std::string> WrapTitle(const std::string& title, double max_px, double font_px) {
  if (TextWidth(title, font_px, true) <= max_px) return {title};
  // Break points: after "; " first, then ", ", then a space; the one nearest the middle.
  for (const char* sep : {"; ", ", ", " "}) {
    size_t best = std::string::npos;
    double best_dist = 1e300;
    const size_t len = std::char_traits<char>::length(sep);
    for (size_t pos = title.find(sep); pos != std::string::npos; pos = title.find(sep, pos + 1)) {
      const double d = std::abs(static_cast<double>(pos) - 0.5 * title.size());
      const std::string a = title.substr(0, pos + (len > 1 ? 1 : 0));
      const std::string b = title.substr(pos + len);
      if (TextWidth(a, font_px, true) <= max_px && TextWidth(b, font_px, true) <= max_px &&
          d < best_dist) {
        best = pos;
        best_dist = d;
      }
    }
    if (best != std::string::npos) {
      std::string first = title.substr(0, best + (len > 1 ? 1 : 0));
      while (!first.empty() && first.back() == ' ') first.pop_back();
      return {first, title.substr(best + len)};
    }
  }
  // No break fits both lines: the first line as long as it fits, the rest shortened.
  size_t cut = 0;
  for (size_t pos = title.find(' '); pos != std::string::npos; pos = title.find(' ', pos + 1)) {
    if (TextWidth(title.substr(0, pos), font_px, true) <= max_px) cut = pos;
  }
  if (cut == 0) return {ShortenToWidth(title, max_px, font_px, true)};
  return {title.substr(0, cut), ShortenToWidth(title.substr(cut + 1), max_px, font_px, true)};
}

}  // namespace sdhcal::plot::layout
