// Axis arithmetic of the SVG plots (plot/plot.h): data ranges, axis limits, ticks and the
// data-to-pixel transform. Internal to plot/; the public tick helpers are in plot.h.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include <string>

#include "plot/plot.h"

namespace sdhcal::plot::axes {

/// A data range: empty (lo > hi) until the first finite value is added.
struct Range {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void Add(double v) {
    if (!std::isfinite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  bool valid() const { return lo <= hi; }
};

/// Widens `r` by everything panel `p` draws along x (y); non-positive values are skipped on
/// a log axis.
void AddX(const Panel& p, Range& r, bool log);
void AddY(const Panel& p, Range& r, bool log);
/// Final [lo, hi] of an axis from its spec and the data range.
std::pair<double, double> Resolve(const Axis& a, Range data, bool exact_data);

/// Data value → pixel coordinate on one axis (linear or log10).
struct Transform {
  double lo, hi, p0, p1;  // data range → pixel range
  bool log;
  double operator()(double v) const {
    if (log) {
      const double l = std::log10(std::max(v, 1e-300));
      return p0 + (l - std::log10(lo)) / (std::log10(hi) - std::log10(lo)) * (p1 - p0);
    }
    return p0 + (v - lo) / (hi - lo) * (p1 - p0);
  }
};

/// Tick positions for [lo, hi]; *step is the linear tick step (0 on a log axis).
std::vector<double> AxisTicks(double lo, double hi, bool log, double* step);

/// The room the tick labels of one axis have.
struct LabelSpace {
  double length_px = 0;     ///< pixel length of the axis
  bool horizontal = true;   ///< labels side by side (x axis) or stacked (y axis, colour bar)
  int font_px = 11;         ///< label font size
};

/// Estimated width in px of `text` in the figures' font (TextWidth of plot/text_metrics.h).
double LabelWidth(const std::string& text, int font_px);

/// True if two neighbouring tick labels of `ticks` would touch or overlap: side by side, the
/// gap between their estimated extents is under 2 px; stacked, their boxes (ascent and
/// descent) come closer than 1 px.
bool LabelsCollide(const std::vector<double>& ticks, double step, double lo, double hi,
                   bool log, const LabelSpace& space);

/// AxisTicks, thinned until no two labels collide: fewer 1-2-5 ticks on a linear axis,
/// decades only on a log axis. Equal to AxisTicks whenever its labels already fit.
std::vector<double> LabelledTicks(double lo, double hi, bool log, const LabelSpace& space,
                                  double* step);

}  // namespace sdhcal::plot::axes
