#include "report/report_figures.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "calib/selection.h"
#include "fit/gaussian_fit.h"
#include "core/event.h"

namespace sdhcal::report {
namespace {

constexpr const char* kStdColor = plot::kBlue;
constexpr const char* kHtColor = plot::kVermillion;
// Appended to a title when the figure carries stat ⊕ syst bars.
constexpr const char* kBarsNote = "; bars: stat, stat ⊕ syst (wide caps)";

plot::Graph MakeGraph(const std::string& label, const char* color, plot::Marker marker) {
  plot::Graph g;
  g.label = label;
  g.color = color;
  g.marker = marker;
  return g;
}

std::string Fmt(const char* format, double a, double b = 0, double c = 0, double d = 0) {
  char buf[160];
  std::snprintf(buf, sizeof buf, format, a, b, c, d);
  return buf;
}

// Samples a Gaussian over [lo, hi] in `n` steps.
plot::Curve GaussCurve(const fit::GaussianFit& g, double lo, double hi, const char* color,
                       bool dashed, const std::string& label) {
  plot::Curve c;
  c.color = color;
  c.dashed = dashed;
  c.label = label;
  const int n = 120;
  for (int i = 0; i <= n; ++i) {
    const double x = lo + (hi - lo) * i / n;
    c.x.push_back(x);
    c.y.push_back(fit::Gaussian(x, g.amplitude, g.mean, g.sigma));
  }
  return c;
}

}  // namespace

std::string EnergyTag(double energy_gev) {
  std::string s = FormatDouble(energy_gev);
  for (char& ch : s) {
    if (ch == '.') ch = 'p';
    if (ch == '-') ch = 'm';
  }
  return s + "gev";
}

plot::Figure LinearityFigure(const EnergyReport& report) {
  plot::Figure fig(std::string("Reconstructed energy and linearity (paper fig. 8)") +
                       (report.systematics.empty() ? "" : kBarsNote),
                   640, 640);
  plot::Panel& top = fig.AddPanel(2.0);
  top.x.label = "E_beam [GeV]";
  top.x.include_zero = true;
  top.y.label = "E_reco [GeV]";
  top.y.include_zero = true;
  top.legend = plot::LegendPosition::kTopLeft;
  top.dodge = true;  // both methods at every beam energy: side by side, neither hidden
  plot::Graph gs = MakeGraph("standard (eq. 3)", kStdColor, plot::Marker::kCircle);
  plot::Graph gh = MakeGraph("HT-weighted (eq. 2)", kHtColor, plot::Marker::kSquare);
  plot::Panel& lin = fig.AddPanel(1.0);
  lin.y.label = "(E − E_beam)/E_beam";  // short: the panel is low (definitions in the HTML)
  lin.legend = plot::LegendPosition::kNone;
  lin.dodge = true;
  plot::Graph ls = MakeGraph("", kStdColor, plot::Marker::kCircle);
  plot::Graph lh = MakeGraph("", kHtColor, plot::Marker::kSquare);
  plot::Panel& diff = fig.AddPanel(1.0);
  diff.y.label = "ΔE/E";
  plot::Graph dg = MakeGraph("", plot::kBlack, plot::Marker::kDiamond);
  double e_max = 0;
  for (const auto& p : report.points) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    gs.x.push_back(p.energy_gev);
    gs.y.push_back(p.standard.ok ? p.standard.mean : nan);
    gs.y_err.push_back(p.standard.mean_error);
    const PointQuantityArray total = p.TotalErrors();
    gs.y_err_outer.push_back(total[quantity::kEStd]);
    gh.y_err_outer.push_back(total[quantity::kEHt]);
    ls.y_err_outer.push_back(total[quantity::kLinearityStd]);
    lh.y_err_outer.push_back(total[quantity::kLinearityHt]);
    dg.y_err_outer.push_back(total[quantity::kDeltaE]);
    gh.x.push_back(p.energy_gev);
    gh.y.push_back(p.ht.ok ? p.ht.mean : nan);
    gh.y_err.push_back(p.ht.mean_error);
    ls.x.push_back(p.energy_gev);
    ls.y.push_back(p.linearity_std);
    ls.y_err.push_back(p.linearity_std_err);
    lh.x.push_back(p.energy_gev);
    lh.y.push_back(p.linearity_ht);
    lh.y_err.push_back(p.linearity_ht_err);
    dg.x.push_back(p.energy_gev);
    dg.y.push_back(p.delta_e);
    dg.y_err.push_back(p.delta_e_err);
    e_max = std::max(e_max, p.energy_gev);
  }
  plot::Curve diag;
  diag.x = {0, 1.1 * e_max};
  diag.y = {0, 1.1 * e_max};
  diag.color = plot::kGray;
  diag.dashed = true;
  diag.width = 1;
  diag.label = "E_reco = E_beam";
  top.curves.push_back(diag);
  top.graphs = {gs, gh};
  lin.graphs = {ls, lh};
  lin.hlines = {{0.0, plot::kGray, true}, {0.02, "#bbbbbb", true}, {-0.02, "#bbbbbb", true}};
  diff.graphs = {dg};
  diff.hlines = {{0.0, plot::kGray, true}};
  return fig;
}

plot::Figure ResolutionFigure(const EnergyReport& report, const ReportConfig& config) {
  plot::Figure fig(std::string("Energy resolution (paper fig. 9)") +
                       (report.systematics.empty() ? "" : kBarsNote),
                   640, 560);
  plot::Panel& top = fig.AddPanel(2.0);
  top.x.label = "E_beam [GeV]";
  top.x.include_zero = true;
  top.y.label = "R/E_reco";
  top.y.include_zero = true;
  top.dodge = true;
  plot::Graph gs = MakeGraph("standard", kStdColor, plot::Marker::kCircle);
  plot::Graph gh = MakeGraph("HT-weighted", kHtColor, plot::Marker::kSquare);
  plot::Panel& diff = fig.AddPanel(1.0);
  // R, not R/E: the relative change of the fitted σ (the table's ΔR/R column).
  diff.y.label = "ΔR/R = (R_HT − R_std)/R_std";
  plot::Graph dg = MakeGraph("", plot::kBlack, plot::Marker::kDiamond);
  double e_lo = 1e9, e_hi = 0;
  for (const auto& p : report.points) {
    gs.x.push_back(p.energy_gev);
    gs.y.push_back(p.standard.ok ? p.standard.relative : std::numeric_limits<double>::quiet_NaN());
    gs.y_err.push_back(p.standard.relative_error);
    const PointQuantityArray total = p.TotalErrors();
    gs.y_err_outer.push_back(total[quantity::kRresStd]);
    gh.y_err_outer.push_back(total[quantity::kRresHt]);
    dg.y_err_outer.push_back(total[quantity::kDeltaR]);
    gh.x.push_back(p.energy_gev);
    gh.y.push_back(p.ht.ok ? p.ht.relative : std::numeric_limits<double>::quiet_NaN());
    gh.y_err.push_back(p.ht.relative_error);
    dg.x.push_back(p.energy_gev);
    dg.y.push_back(p.delta_r);
    dg.y_err.push_back(p.delta_r_err);
    e_lo = std::min(e_lo, p.energy_gev);
    e_hi = std::max(e_hi, p.energy_gev);
  }
  // The fitted curve with its parameters and errors, drawn over the measured energies only.
  auto curve = [&](const fit::ResolutionCurveFit& c, const char* color, const char* name) {
    plot::Curve k;
    k.color = color;
    k.label = std::string(name) + ": " + Fmt("(%.2f ± %.2f)/√E ⊕ ", c.a, c.a_error) +
              Fmt("(%.3f ± %.3f) ⊕ ", c.b, c.b_error) + Fmt("(%.2f ± %.2f)/E", c.c, c.c_error);
    for (int i = 0; i <= 100; ++i) {
      const double e = e_lo + (e_hi - e_lo) * i / 100;
      k.x.push_back(e);
      k.y.push_back(fit::ResolutionCurve(c.a, c.b, c.c, e));
    }
    return k;
  };
  const fit::ResolutionCurveFit* fits[2] = {&report.curve_std, &report.curve_ht};
  const char* fit_names[2] = {"std", "HT"};
  const char* fit_colors[2] = {kStdColor, kHtColor};
  for (int m = 0; m < 2; ++m) {
    if (fits[m]->ok) {
      top.curves.push_back(curve(*fits[m], fit_colors[m], fit_names[m]));
    } else {
      top.notes.push_back(std::string(fit_names[m]) + ": the curve fit failed" +
                          (fits[m]->message.empty() ? "" : " (" + fits[m]->message + ")"));
    }
  }
  top.graphs = {gs, gh};
  if (!config.reference_resolution.empty()) {
    plot::Graph ref = MakeGraph(config.reference_label, plot::kBlack, plot::Marker::kTriangle);
    for (const auto& [e, r] : config.reference_resolution) {
      ref.x.push_back(e);
      ref.y.push_back(r);
    }
    top.graphs.push_back(ref);
  }
  if (!report.systematics.empty()) {
    dg.label = Fmt("mean %.1f ± %.1f %% (stat ⊕ syst): %.1f σ", 100 * report.ht_gain.mean,
                   100 * report.ht_gain.mean_error, report.ht_gain.mean_significance);
  }
  diff.graphs = {dg};
  diff.hlines = {{0.0, plot::kGray, true}};
  return fig;
}

plot::Figure EvolutionFigure(const calib::CalibrationConstants& standard,
                             const calib::CalibrationConstants& ht, double nhit_max) {
  plot::Figure fig("Threshold weights against Nhit (paper fig. 7)", 640, 480);
  plot::Panel& p = fig.AddPanel();
  p.x.label = "N_hit";
  p.x.min = 0;
  p.x.max = nhit_max;
  p.y.label = "weight [GeV per hit]";
  p.y.include_zero = true;
  const char* colors[4] = {plot::kGreen, plot::kBlue, plot::kRed, plot::kMagenta};
  const char* primed[4] = {"α′ (HT)", "β′ (HT)", "γ′ (HT)", "c (HT)"};
  const char* plain[3] = {"α (standard)", "β (standard)", "γ (standard)"};
  plot::Curve hc[4], sc[3];
  for (int k = 0; k < 4; ++k) {
    hc[k].color = colors[k];
    hc[k].label = primed[k];
  }
  for (int k = 0; k < 3; ++k) {
    sc[k].color = colors[k];
    sc[k].dashed = true;
    sc[k].width = 1.2;
    sc[k].label = plain[k];
  }
  const int n = 200;
  for (int i = 0; i <= n; ++i) {
    const double nh = nhit_max * i / n;
    const auto w = calib::WeightsAt(ht.model, ht.values, ht.n_scale, nh);
    const auto s = calib::WeightsAt(standard.model, standard.values, standard.n_scale, nh);
    const double hv[4] = {w.alpha, w.beta, w.gamma, w.c};
    const double sv[3] = {s.alpha, s.beta, s.gamma};
    for (int k = 0; k < 4; ++k) {
      hc[k].x.push_back(nh);
      hc[k].y.push_back(hv[k]);
    }
    for (int k = 0; k < 3; ++k) {
      sc[k].x.push_back(nh);
      sc[k].y.push_back(sv[k]);
    }
  }
  for (auto& c : hc) p.curves.push_back(c);
  for (auto& c : sc) p.curves.push_back(c);
  p.legend = plot::LegendPosition::kTopLeft;
  return fig;
}

plot::Figure EnergyDistributionFigure(const EnergyPoint& point) {
  plot::Figure fig(Fmt("E_reco at E_beam = %g GeV (%g events)", point.energy_gev,
                       static_cast<double>(point.events)),
                   640, 560);
  const fit::TwoStepResult* results[2] = {&point.standard, &point.ht};
  const char* names[2] = {"standard", "HT-weighted"};
  const char* colors[2] = {kStdColor, kHtColor};
  for (int m = 0; m < 2; ++m) {
    const fit::TwoStepResult& r = *results[m];
    plot::Panel& p = fig.AddPanel();
    p.x.label = "E_reco [GeV]";
    const double bin = r.histogram.counts.empty()
                           ? 0.0
                           : (r.histogram.hi - r.histogram.lo) / r.histogram.counts.size();
    p.y.label = Fmt("events / %.3g GeV", bin);
    plot::Hist h;
    h.lo = r.histogram.lo;
    h.hi = r.histogram.hi;
    h.counts = r.histogram.counts;
    h.color = colors[m];
    h.filled = true;
    h.errors = true;
    h.label = std::string(names[m]) + " (bars: √N)";
    p.hists.push_back(h);
    if (r.first.ok || r.first.sigma > 0) {
      p.curves.push_back(
          GaussCurve(r.first, r.histogram.lo, r.histogram.hi, plot::kGray, true, "fit 1: full range"));
    }
    if (!r.ok) {
      // In words: a failed fit has no result to show (its numbers would be the first fit's).
      p.notes.push_back(std::string(names[m]) + ": the two-step fit failed" +
                        (r.second.message.empty() && r.first.message.empty()
                             ? std::string()
                             : " (" + r.second.message + r.first.message + ")"));
      continue;
    }
    p.curves.push_back(GaussCurve(r.second, r.second.range_lo, r.second.range_hi, plot::kBlack,
                                  false, "fit 2: ±1.5 σ"));
    p.notes.push_back(std::string(names[m]) + Fmt(": E = %.3f ± %.3f GeV", r.mean, r.mean_error));
    p.notes.push_back(Fmt("R = %.3f ± %.3f GeV, R/E = %.2f ± %.2f %%", r.sigma, r.sigma_error,
                          100 * r.relative, 100 * r.relative_error));
    p.notes.push_back(Fmt("fit 2: χ²/ndf = %.1f/%g", r.second.chi2,
                          static_cast<double>(r.second.ndf)));
  }
  return fig;
}

ReportFigures MakeReportFigures(const calib::FeatureTable& table, const EnergyReport& report,
                                const calib::CalibrationConstants& standard,
                                const calib::CalibrationConstants& ht,
                                const ReportConfig& config) {
  ReportFigures out;
  out.files.emplace_back("linearity.svg", LinearityFigure(report));
  out.files.emplace_back("resolution.svg", ResolutionFigure(report, config));
  double nmax = config.evolution_nhit_max;
  if (!(nmax > 0)) {
    for (const auto& f : table.rows) nmax = std::max(nmax, calib::ModelN(ht.model, f));
    if (!(nmax > 0)) nmax = 2000;
  }
  out.files.emplace_back("evolution.svg", EvolutionFigure(standard, ht, nmax));
  if (config.per_energy_figures) {
    for (const auto& p : report.points) {
      out.files.emplace_back("ereco_" + EnergyTag(p.energy_gev) + ".svg",
                             EnergyDistributionFigure(p));
    }
  }
  return out;
}

}  // namespace sdhcal::report
