#include "plot/plot_axes.h"

#include <algorithm>
#include <cstdio>

#include "plot/text_metrics.h"

namespace sdhcal::plot {
namespace axes {

void AddX(const Panel& p, Range& r, bool log) {
  auto add = [&](double v) {
    if (!log || v > 0) r.Add(v);
  };
  for (const auto& h : p.hists) {
    add(h.lo);
    add(h.hi);
  }
  for (const auto& c : p.curves) {
    for (double v : c.x) add(v);
  }
  for (const auto& g : p.graphs) {
    for (size_t i = 0; i < g.x.size(); ++i) {
      const double e = i < g.x_err.size() ? g.x_err[i] : 0.0;
      add(g.x[i] - e);
      add(g.x[i] + e);
    }
  }
  if (p.heatmap) {
    add(p.heatmap->x_lo);
    add(p.heatmap->x_hi);
  }
}

void AddY(const Panel& p, Range& r, bool log) {
  auto add = [&](double v) {
    if (!log || v > 0) r.Add(v);
  };
  for (const auto& h : p.hists) {
    if (!log) add(0.0);
    for (double c : h.counts) add(h.errors && c > 0 ? c + std::sqrt(c) : c);
  }
  for (const auto& c : p.curves) {
    for (double v : c.y) add(v);
  }
  for (const auto& g : p.graphs) {
    for (size_t i = 0; i < g.y.size(); ++i) {
      const double e = std::max(i < g.y_err.size() ? g.y_err[i] : 0.0,
                                i < g.y_err_outer.size() ? g.y_err_outer[i] : 0.0);
      add(g.y[i] - e);
      add(g.y[i] + e);
    }
  }
  for (const auto& l : p.hlines) add(l.y);
  if (p.heatmap) {
    add(p.heatmap->y_lo);
    add(p.heatmap->y_hi);
  }
}

std::pair<double, double> Resolve(const Axis& a, Range data, bool exact_data) {
  double lo = a.min, hi = a.max;
  if (a.include_zero && !a.log) data.Add(0.0);
  if (!data.valid()) data = Range{a.log ? 1.0 : 0.0, a.log ? 10.0 : 1.0};
  if (a.log) {
    double llo = std::log10(std::isnan(lo) ? data.lo : lo);
    double lhi = std::log10(std::isnan(hi) ? data.hi : hi);
    if (lhi <= llo) lhi = llo + 1;
    const double pad = exact_data ? 0.0 : 0.05 * (lhi - llo);
    if (std::isnan(lo)) llo -= pad;
    if (std::isnan(hi)) lhi += pad;
    return {std::pow(10.0, llo), std::pow(10.0, lhi)};
  }
  double dlo = std::isnan(lo) ? data.lo : lo, dhi = std::isnan(hi) ? data.hi : hi;
  if (dhi <= dlo) {
    const double w = dlo == 0 ? 1.0 : 0.1 * std::abs(dlo);
    dlo -= w;
    dhi += w;
  }
  const double pad = exact_data ? 0.0 : 0.05 * (dhi - dlo);
  if (std::isnan(lo)) lo = (a.include_zero && data.lo >= 0 && dlo == 0) ? 0.0 : dlo - pad;
  if (std::isnan(hi)) hi = dhi + pad;
  return {lo, hi};
}

std::vector<double> AxisTicks(double lo, double hi, bool log, double* step) {
  if (!log) {
    auto t = NiceTicks(lo, hi);
    *step = t.size() > 1 ? t[1] - t[0] : 1.0;
    return t;
  }
  std::vector<double> t;
  const int k0 = static_cast<int>(std::floor(std::log10(lo))),
            k1 = static_cast<int>(std::ceil(std::log10(hi)));
  const bool sub = k1 - k0 <= 2;
  for (int k = k0; k <= k1; ++k) {
    for (double m : sub ? std::vector<double>{1, 2, 5} : std::vector<double>{1}) {
      const double v = m * std::pow(10.0, k);
      if (v >= lo * (1 - 1e-9) && v <= hi * (1 + 1e-9)) t.push_back(v);
    }
  }
  *step = 0;  // log labels use %g
  return t;
}

double LabelWidth(const std::string& text, int font_px) { return TextWidth(text, font_px); }

bool LabelsCollide(const std::vector<double>& ticks, double step, double lo, double hi,
                   bool log, const LabelSpace& space) {
  const Transform t{lo, hi, 0, space.length_px, log};
  for (size_t i = 1; i < ticks.size(); ++i) {
    const double distance = std::abs(t(ticks[i]) - t(ticks[i - 1]));
    const double needed =
        space.horizontal ? 0.5 * (LabelWidth(TickLabel(ticks[i - 1], step), space.font_px) +
                                  LabelWidth(TickLabel(ticks[i], step), space.font_px)) + 2
                         : (kAscentEm + kDescentEm) * space.font_px + 1;
    if (distance < needed) return true;
  }
  return false;
}

std::vector<double> LabelledTicks(double lo, double hi, bool log, const LabelSpace& space,
                                  double* step) {
  std::vector<double> ticks = AxisTicks(lo, hi, log, step);
  if (log) {
    if (!LabelsCollide(ticks, *step, lo, hi, log, space)) return ticks;
    std::vector<double> decades;
    for (double v : ticks) {
      const double l = std::log10(v);
      if (std::abs(l - std::round(l)) < 1e-9) decades.push_back(v);
    }
    return decades;
  }
  for (int target = 5; target >= 1 && LabelsCollide(ticks, *step, lo, hi, log, space);
       --target) {
    ticks = NiceTicks(lo, hi, target);
    *step = ticks.size() > 1 ? ticks[1] - ticks[0] : 1.0;
  }
  return ticks;
}

}  // namespace axes

std::vector<double> NiceTicks(double lo, double hi, int target) {
  std::vector<double> ticks;
  if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi)) return ticks;
  const double raw = (hi - lo) / std::max(target, 1);
  int exponent = static_cast<int>(std::floor(std::log10(raw)));
  double mantissa = 1;
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    mantissa = m;
    if (m * std::pow(10.0, exponent) >= raw) break;
  }
  if (mantissa == 10) {
    mantissa = 1;
    ++exponent;
  }
  // Tick k is k · mantissa · 10^exponent, computed so that e.g. 0.15 is the double nearest
  // to 0.15 (an integer divided by an exact power of ten).
  const double pow10 = std::pow(10.0, std::abs(exponent));
  auto tick = [&](long k) {
    const double units = static_cast<double>(k) * mantissa;
    return exponent >= 0 ? units * pow10 : units / pow10;
  };
  const double step = tick(1);
  for (long k = static_cast<long>(std::ceil(lo / step - 1e-9));; ++k) {
    const double v = tick(k);
    if (v > hi + 1e-9 * step) break;
    ticks.push_back(v == 0 ? 0.0 : v);
    if (ticks.size() > 1000) break;
  }
  return ticks;
}

std::string TickLabel(double value, double step) {
  char buf[32];
  if (step > 0) {
    const int decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
    if (decimals <= 6 && std::abs(value) < 1e7) {
      std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
      return buf;
    }
  }
  std::snprintf(buf, sizeof buf, "%g", value);
  return buf;
}

}  // namespace sdhcal::plot
