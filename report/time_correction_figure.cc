#include "report/time_correction_figure.h"

#include <algorithm>
#include <cstdio>

#include "core/event.h"

namespace sdhcal::report {
namespace {

plot::Graph ProfileGraph(const std::vector<fit::ProfilePoint>& points, const std::string& label,
                         const char* color, plot::Marker marker) {
  plot::Graph g;
  g.label = label;
  g.color = color;
  g.marker = marker;
  g.marker_size = 2.6;
  for (const fit::ProfilePoint& p : points) {
    if (p.error <= 0) continue;  // not fitted: a bin of fewer than 2 events
    g.x.push_back(p.x);
    g.y.push_back(p.y);
    g.y_err.push_back(p.error);
  }
  return g;
}

}  // namespace

plot::Figure TimeCorrectionFigure(const calib::TimeCorrection& tc, const std::string& measured_on) {
  const int panels = static_cast<int>(tc.runs.size());
  plot::Figure fig("Time-in-spill correction (pol" + std::to_string(tc.config.degree) + ", " +
                       calib::TimeCorrectionFormName(tc.config.form) + ") on " + measured_on,
                   900, 120 + 280 * std::max(1, panels));
  for (const calib::RunTimeCurves& r : tc.runs) {
    plot::Panel& p = fig.AddPanel();
    p.x.label = "time in spill [s]";
    p.y.label = "mean Nhit";
    p.graphs.push_back(ProfileGraph(r.nhit_before, "before", plot::kVermillion, plot::Marker::kCircle));
    p.graphs.push_back(ProfileGraph(r.nhit_after, "after", plot::kBlue, plot::Marker::kSquare));
    plot::Curve f;
    f.label = "f1 + f2 + f3 (fit)";
    f.color = plot::kBlack;
    f.dashed = true;
    const int n = 100;
    for (int i = 0; i <= n; ++i) {
      const double t = r.fit_min_s + (r.fit_max_s - r.fit_min_s) * i / n;
      f.x.push_back(t);
      f.y.push_back(r.curves[0].Eval(t) + r.curves[1].Eval(t) + r.curves[2].Eval(t));
    }
    p.curves.push_back(std::move(f));
    char line[200];
    std::snprintf(line, sizeof line, "run %lld, %s GeV %s, %lld events",
                  static_cast<long long>(r.run), FormatDouble(r.energy_gev).c_str(),
                  r.particle.c_str(), static_cast<long long>(r.events));
    p.notes.push_back(line);
    std::snprintf(line, sizeof line, "slope before %.2f ± %.2f, after %.2f ± %.2f hits/s",
                  r.slope_before, r.slope_before_error, r.slope_after, r.slope_after_error);
    p.notes.push_back(line);
    std::snprintf(line, sizeof line, "after: chi2/ndf of a constant %.1f/%d", r.flat_chi2,
                  r.flat_ndf);
    p.notes.push_back(line);
    p.legend = plot::LegendPosition::kBottomLeft;
    // Room above the points for the three lines of notes, below them for the legend.
    double lo = 0, hi = 0;
    bool any = false;
    for (const plot::Graph& g : p.graphs) {
      for (size_t i = 0; i < g.y.size(); ++i) {
        lo = any ? std::min(lo, g.y[i] - g.y_err[i]) : g.y[i] - g.y_err[i];
        hi = any ? std::max(hi, g.y[i] + g.y_err[i]) : g.y[i] + g.y_err[i];
        any = true;
      }
    }
    if (any && hi > lo) {
      p.y.min = lo - 0.35 * (hi - lo);
      p.y.max = hi + 0.45 * (hi - lo);
    }
  }
  return fig;
}

}  // namespace sdhcal::report
