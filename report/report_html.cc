#include "report/report_html.h"

#include <cmath>
#include <cstdio>

#include "io/atomic_file.h"
#include "plot/html_page.h"
#include "plot/plot.h"

namespace sdhcal::report {
namespace {

std::string F(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

std::string PlusMinus(double v, double e, const char* format) {
  if (!std::isfinite(v)) return "fit failed";
  return F(format, v) + " ± " + F(format, e);
}

// "v ± stat ± syst" (the last term only when the systematics were computed).
std::string PlusMinusSyst(double v, double stat, double syst, const char* format) {
  std::string s = PlusMinus(v, stat, format);
  if (std::isfinite(v) && std::isfinite(syst)) s += " ± " + F(format, syst);
  return s;
}

std::string Td(const std::string& s) { return "<td>" + s + "</td>"; }

// Which variations make the systematics and whether the HT gain in R survives them.
std::string SystematicsSection(const EnergyReport& report) {
  if (report.systematics.empty()) {
    return "<p class=\"small\">Systematics not computed (--systematics=false): errors are "
           "statistical only.</p>\n";
  }
  std::string sources;
  for (const std::string& src : report.systematic_sources) {
    std::string names;
    for (const VariationRow& r : report.systematics) {
      if (r.source != src || r.energy_gev != report.points.front().energy_gev) continue;
      names += (names.empty() ? "" : ", ") + plot::EscapeXml(r.variation);
    }
    sources += "<li>" + plot::EscapeXml(src) + ": " + names + "</li>\n";
  }
  const HtGainSignificance& g = report.ht_gain;
  std::string per_energy;
  for (size_t i = 0; i < g.energy_gev.size(); ++i) {
    per_energy += (i ? ", " : "") + F("%g GeV: ", g.energy_gev[i]) + F("%.1f σ", g.significance[i]);
  }
  const bool significant = std::abs(g.mean_significance) >= 2 && g.energies_beyond_2sigma > 0;
  return "<h2>Systematic uncertainties</h2>\n<p>Each quantity's systematic error is the quadratic "
         "sum over the sources below of each source's largest |shift| from the nominal result "
         "(every variation at every energy is in systematics.csv). Selection variations keep the "
         "constants and change only the evaluated events; shifts include the statistical "
         "fluctuation of the changed sample or binning, so the estimate is conservative.</p>\n<ul>\n" +
         sources + "</ul>\n<p><b>HT gain in R (stat ⊕ syst):</b> weighted mean ΔR/R = " +
         F("%.2f", 100 * g.mean) + " ± " + F("%.2f", 100 * g.mean_error) + " % (" +
         F("%.1f", g.mean_significance) + " σ, energies treated as independent); " +
         std::to_string(g.energies_beyond_2sigma) + " of " + std::to_string(g.energy_gev.size()) +
         " energies beyond 2 σ (" + per_energy + "). " +
         (significant ? "The gain is significant." : "The gain is not significant.") + "</p>\n";
}

std::string ConstantsTable(const calib::CalibrationConstants& c) {
  std::string s = "<table><tr><th>parameter</th><th>value [GeV/hit]</th><th>error</th></tr>\n";
  for (size_t k = 0; k < c.names.size(); ++k) {
    s += "<tr>" + Td(c.names[k]) + Td(F("%.6g", c.values[k])) + Td(F("%.3g", c.errors[k])) +
         "</tr>\n";
  }
  s += "</table>\n<p class=\"small\">" + plot::EscapeXml(calib::ModelFormula(c.model)) +
       "; n_scale = " + F("%g", c.n_scale) + ". χ²/ndf = " + F("%.4g", c.chi2) + "/" +
       std::to_string(c.ndf) + " on " + std::to_string(c.events_training) +
       " training events (" + calib::SplitName(c.train) + " event numbers), loss " +
       calib::LossName(c.loss) + ". " + plot::EscapeXml(c.solver) + ".</p>\n";
  if (!c.linearity.enabled()) {
    s += "<p class=\"small\">No linearity correction: E_reco is the model itself.</p>\n";
    return s;
  }
  const calib::LinearityCorrection& l = c.linearity;
  std::string coeffs, peaks;
  for (size_t i = 0; i < l.coefficients.size(); ++i) {
    coeffs += (i ? ", " : "") + F("%.6g", l.coefficients[i]);
  }
  for (const calib::LinearityPoint& p : l.points) {
    peaks += (peaks.empty() ? "" : ", ") + F("%g GeV: ", p.energy_gev) +
             F("%+.2f %%", 100 * (p.peak_gev / p.energy_gev - 1));
  }
  s += "<p class=\"small\">Linearity correction of degree " + std::to_string(l.degree) +
       ": E_reco = E_model · k(x), x = ln(E_model / " + F("%.4g", l.e_ref_gev) +
       " GeV), k(x) = Σ k_i x^i with k_i = " + coeffs + " on the peaks' range [" +
       F("%.4g", l.x_min) + ", " + F("%.4g", l.x_max) +
       "] and along its tangent up to 0.5 beyond, constant further out. Training-half peaks of the model before it: " + peaks +
       ".</p>\n";
  return s;
}

}  // namespace

std::string IndexHtml(const EnergyReport& report, const calib::CalibrationConstants& standard,
                      const calib::CalibrationConstants& ht, const ReportConfig& config,
                      const ReportFigures& figures) {
  plot::HtmlPage page("sdhcal energy report");
  page.heading = "SDHCAL energy reconstruction: standard vs HT-weighted";
  page.max_width_px = 1400;
  page.meta_self_closing = false;
  // A value with its errors stays on one line; the wide table scrolls instead.
  page.extra_css = "td{white-space:nowrap}.wide{overflow-x:auto}";
  std::string s = plot::HtmlPageStart(page);
  s += "<p>Standard estimate E = α(N)N1 + β(N)N2 + γ(N)N3 (paper eq. 3) and the HT-weighted "
       "estimate E = α′(N)N′1 + β′(N)N′2 + γ′(N)N′3 + c·N_HT (eq. 2), evaluated on the " +
       report.evaluation_half + " event numbers (" + std::to_string(report.events_evaluated) +
       " events; " + std::to_string(report.events_selected) + " of " +
       std::to_string(report.events_read) +
       " pass the selection). E_reco and R are the mean and σ of the second fit of the "
       "two-step Gaussian recipe (full range, then ±" +
       F("%g", config.two_step.window_sigmas) +
       " σ). Errors: fit errors for E, R, R/E; bootstrap over events (" +
       std::to_string(config.bootstrap) + " replicas) for ΔE/E and ΔR/R.</p>\n";
  if (config.time_correction) {  // the counts are not the features' as read: say so
    const calib::TimeCorrectionConfig& t = *config.time_correction;
    s += "<p class=\"small\">N1, N2, N3 corrected for the time in spill (beam intensity): pol" +
         std::to_string(t.degree) + ", " + calib::TimeCorrectionFormName(t.form) + " form, fitted over " +
         F("%.2f", t.fit_min_s) + "–" + F("%.2f", t.fit_max_s) +
         " s (docs/CALIBRATION.md, \"Time in spill\"); source time_correction below.</p>\n";
  }

  s += "<h2>Summary per beam energy</h2>\n<div class=\"wide\"><table>\n"
       "<tr><th>E_beam [GeV]</th><th>events</th>"
       "<th>E_std [GeV]</th><th>R_std/E [%]</th><th>linearity std [%]</th>"
       "<th>E_HT [GeV]</th><th>R_HT/E [%]</th><th>linearity HT [%]</th>"
       "<th>ΔE/E [%]</th><th>ΔR/R [%]<br/>(of R)</th><th>Δ(R/E)/(R/E) [%]<br/>(of R/E)</th>"
       "</tr>\n";
  for (const auto& p : report.points) {
    const PointQuantityArray v = p.Values(), st = p.StatErrors(), sy = p.syst;
    const auto cell = [&](int q, double scale, const char* format) {
      return Td(PlusMinusSyst(scale * v[q], scale * st[q], scale * sy[q], format));
    };
    s += "<tr>" + Td(F("%g", p.energy_gev)) + Td(std::to_string(p.events)) +
         cell(quantity::kEStd, 1, "%.3f") + cell(quantity::kRresStd, 100, "%.2f") +
         cell(quantity::kLinearityStd, 100, "%.2f") + cell(quantity::kEHt, 1, "%.3f") +
         cell(quantity::kRresHt, 100, "%.2f") + cell(quantity::kLinearityHt, 100, "%.2f") +
         cell(quantity::kDeltaE, 100, "%.2f") + cell(quantity::kDeltaR, 100, "%.2f") +
         cell(quantity::kDeltaRres, 100, "%.2f") + "</tr>\n";
  }
  s += "</table></div>\n<p class=\"small\">Values ± stat" +
       std::string(report.systematics.empty() ? "" : " ± syst") +
       ". Two different relative differences, HT against standard: ΔR/R = (R_HT − R_std)/R_std "
       "compares the fitted widths R (in GeV); Δ(R/E)/(R/E) compares the resolutions R/E_reco, "
       "so it also moves with E_reco (the demo's closing lines print this one). Also in "
       "summary.csv, summary.json; per-event energies in energies.csv.</p>\n" +
       SystematicsSection(report);

  s += "<h2>Resolution curves R/E = a/√E ⊕ b ⊕ c/E</h2>\n<p class=\"small\">Fitted with " +
       std::string(report.systematics.empty() ? "statistical" : "stat ⊕ syst") +
       " errors.</p>\n<table><tr><th>method</th>"
       "<th>a [√GeV]</th><th>b</th><th>c [GeV]</th><th>χ²/ndf</th></tr>\n";
  auto curve_row = [&](const char* name, const fit::ResolutionCurveFit& c) {
    if (!c.ok) {  // in words: a failed fit has no parameters
      s += "<tr>" + Td(name) + "<td colspan=\"4\">the fit failed" +
           (c.message.empty() ? std::string() : ": " + plot::EscapeXml(c.message)) +
           "</td></tr>\n";
      return;
    }
    s += "<tr>" + Td(name) + Td(PlusMinus(c.a, c.a_error, "%.3f")) +
         Td(PlusMinus(c.b, c.b_error, "%.4f")) + Td(PlusMinus(c.c, c.c_error, "%.3f")) +
         Td(F("%.2f", c.chi2) + "/" + std::to_string(c.ndf)) +
         "</tr>\n";
  };
  curve_row("standard", report.curve_std);
  curve_row("HT-weighted", report.curve_ht);
  s += "</table>\n";

  s += "<h2>Figures</h2>\n<div class=\"figs\">\n";
  for (const auto& [name, figure] : figures.files) {
    if (name.rfind("ereco_", 0) == 0) continue;
    s += "<div>" + figure.ToSvg() + "<p class=\"small\">" + name + "</p></div>\n";
  }
  s += "</div>\n<h2>E_reco distributions with both Gaussian fits</h2>\n<div class=\"figs\">\n";
  for (const auto& [name, figure] : figures.files) {
    if (name.rfind("ereco_", 0) != 0) continue;
    s += "<div>" + figure.ToSvg() + "<p class=\"small\">" + name + "</p></div>\n";
  }
  s += "</div>\n<h2>Calibration constants</h2>\n<h3>Standard (9 parameters)</h3>\n" +
       ConstantsTable(standard) + "<h3>HT-weighted (10 parameters)</h3>\n" + ConstantsTable(ht);
  const auto& sel = standard.selection;
  s += "<h2>Event selection</h2>\n<p>particle: " +
       plot::EscapeXml(sel.particle.empty() ? std::string("any") : sel.particle) +
       "; at least " + std::to_string(sel.min_tracks) + " HT track(s); shower start " +
       (sel.require_shower_start ? "required" : "not required") +
       (sel.max_shower_start >= 0 ? " (at layer ≤ " + std::to_string(sel.max_shower_start) + ")"
                                  : std::string()) +
       "; N_HT/Nhit ≤ " + F("%g", sel.max_track_hit_fraction) + "; fiducial cut " +
       (report.fiducial_applied ? "applied (" + plot::EscapeXml(sel.centre_x_column) + ", " +
                                      plot::EscapeXml(sel.centre_y_column) + " in [" +
                                      F("%g", sel.fiducial_min_cm) + ", " +
                                      F("%g", sel.fiducial_max_cm) + "] cm)"
                                : std::string("not applied (no shower-centre columns)")) +
       ".</p>\n" + plot::HtmlPageEnd();
  return s;
}

void WriteIndexHtml(const std::string& path, const EnergyReport& report,
                    const calib::CalibrationConstants& standard,
                    const calib::CalibrationConstants& ht, const ReportConfig& config,
                    const ReportFigures& figures) {
  WriteFileAtomically(path, IndexHtml(report, standard, ht, config, figures));
}

}  // namespace sdhcal::report
