// Axis arithmetic of the SVG plots (report/plot.h): data ranges, axis limits, ticks and the
// data-to-pixel transform. Internal to report/; the public tick helpers are in plot.h.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "report/plot.h"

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

}  // namespace sdhcal::plot::axes
