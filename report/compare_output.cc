#include "report/compare_output.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/event.h"
#include "plot/plot.h"

namespace sdhcal::report {

std::string CsvNumber(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return FormatDouble(v);
}

std::string FormatMeasured(Measured m, int digits) {
  if (std::isnan(m.value)) return "n/a";
  char buf[96];
  if (std::isnan(m.error)) {
    std::snprintf(buf, sizeof buf, "%.*f", digits, m.value);
  } else {
    std::snprintf(buf, sizeof buf, "%.*f ± %.*f", digits, m.value, digits, m.error);
  }
  return buf;
}

std::string ParticleLabel(const std::string& particle) {
  if (particle == "pi-") return "\u03c0\u2212";
  if (particle == "pi+") return "\u03c0+";
  if (particle == "e-") return "e\u2212";
  if (particle == "e+") return "e+";
  if (particle == "mu-") return "\u03bc\u2212";
  if (particle == "mu+") return "\u03bc+";
  return particle;
}

std::string EnergyLabel(double energy_gev) { return FormatDouble(energy_gev) + " GeV"; }

const std::string& SampleColor(size_t s) { return plot::Palette()[s % plot::Palette().size()]; }

plot::Marker SampleMarker(size_t s) {
  static const plot::Marker kMarkers[] = {plot::Marker::kCircle, plot::Marker::kSquare,
                                          plot::Marker::kTriangle, plot::Marker::kDiamond};
  return kMarkers[s % 4];
}

namespace {

// Ratio-panel y range: the points ± errors, clamped to [0, 3] (a few near-empty bins must
// not squash the panel).
void RatioRange(plot::Panel* p) {
  double lo = 1, hi = 1;
  for (const auto& g : p->graphs) {
    for (size_t i = 0; i < g.y.size(); ++i) {
      if (!std::isfinite(g.y[i])) continue;
      lo = std::min(lo, g.y[i] - g.y_err[i]);
      hi = std::max(hi, g.y[i] + g.y_err[i]);
    }
  }
  const double pad = 0.05 * (hi - lo) + 0.02;
  p->y.min = std::max(0.0, lo - pad);
  p->y.max = std::min(3.0, hi + pad);
}

bool Drawn(const Measured& m) { return std::isfinite(m.value) && m.value != 0; }

}  // namespace

plot::Figure OverlayRatioFigure(const std::string& title, const plot::Axis& x,
                                const plot::Axis& y, const std::vector<OverlaySeries>& series,
                                const std::string& reference_name) {
  plot::Figure fig(title, 600, 540);
  plot::Panel& top = fig.AddPanel(2.3);
  plot::Panel& bottom = fig.AddPanel(1.0);
  top.x = x;
  top.y = y;
  bottom.x = top.x;
  // The ratio's definition in its axis title: a note inside the fixed 0-3 range would sit
  // on the points.
  bottom.y = {series.empty() ? std::string("ratio") : "ratio to " + reference_name};
  bottom.hlines.push_back({1.0, plot::kGray, true});
  bottom.legend = plot::LegendPosition::kNone;
  const OverlaySeries* ref = series.empty() || series[0].values.empty() ? nullptr : &series[0];
  const double n_samples = static_cast<double>(series.size());
  for (size_t s = 0; s < series.size(); ++s) {
    const OverlaySeries& in = series[s];
    if (in.values.empty()) continue;
    const bool with_ratio = s > 0 && ref && ref->lo == in.lo && ref->hi == in.hi &&
                            ref->values.size() == in.values.size();
    plot::Hist h;
    h.lo = in.lo;
    h.hi = in.hi;
    h.color = SampleColor(s);
    h.filled = s == 0;
    h.label = in.label;
    plot::Graph errors, ratio;
    errors.color = ratio.color = SampleColor(s);
    errors.marker = plot::Marker::kNone;
    ratio.marker = SampleMarker(s);
    // Error bars and ratio points of the samples side by side within the bin (±15 % of
    // its width) so that they do not hide each other.
    const double shift = n_samples > 1 ? 0.3 * (s / (n_samples - 1) - 0.5) : 0.0;
    const double ratio_shift =  // among the samples of the ratio panel (all but the first)
        n_samples > 2 ? 0.3 * ((s - 1.0) / (n_samples - 2) - 0.5) : 0.0;
    const double bins = static_cast<double>(in.values.size());
    // Narrow bins: markers small enough that the ±15 % shifts keep them apart (a bin is
    // about the frame's 504 px over the bins: the x range is the histograms').
    ratio.marker_size = std::min(ratio.marker_size, 0.5 * 504 / std::max(bins, 1.0));
    for (size_t b = 0; b < in.values.size(); ++b) {
      const double bin_lo = in.lo + (in.hi - in.lo) * static_cast<double>(b) / bins;
      const double bin_hi = in.lo + (in.hi - in.lo) * static_cast<double>(b + 1) / bins;
      const double mid = 0.5 * (bin_lo + bin_hi), width = bin_hi - bin_lo;
      const Measured& v = in.values[b];
      h.counts.push_back(std::isfinite(v.value) ? v.value : 0.0);
      if (!Drawn(v)) continue;
      errors.x.push_back(mid + shift * width);
      errors.y.push_back(v.value);
      errors.y_err.push_back(std::isfinite(v.error) ? v.error : 0.0);
      if (!with_ratio || !Drawn(ref->values[b])) continue;
      const Measured r = Ratio(v, ref->values[b]);
      if (!std::isfinite(r.value)) continue;
      ratio.x.push_back(mid + ratio_shift * width);
      ratio.y.push_back(r.value);
      ratio.y_err.push_back(r.error);
    }
    top.hists.push_back(h);
    top.graphs.push_back(errors);
    if (s > 0) bottom.graphs.push_back(ratio);
  }
  RatioRange(&bottom);
  return fig;
}

}  // namespace sdhcal::report
