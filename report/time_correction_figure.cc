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
  plot::Figure fig("Mean Nhit against the time in spill, before and after the pol" +
                       std::to_string(tc.config.degree) + " " +
                       calib::TimeCorrectionFormName(tc.config.form) + " correction, on " +
                       measured_on,
                   720, 120 + 260 * std::max(1, panels));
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
  }
  return fig;
}

}  // namespace sdhcal::report
