#include "report/energy_report.h"

#include <cstdio>
#include <filesystem>

#include "report/figure_file.h"
#include "report/report_figures.h"
#include "report/report_html.h"
#include "report/report_tables.h"
#include "report/systematics_table.h"

namespace sdhcal::report {

namespace {

// Systematic errors beside the statistical ones, and the significance of the HT gain in R.
std::string FormatSystematicsTable(const EnergyReport& report) {
  std::string out = "systematics (" + std::to_string(report.systematic_sources.size()) +
                    " sources, quadratic sum of the largest shift per source), in %:\n";
  char line[256];
  std::snprintf(line, sizeof line, "%8s | %19s %19s | %19s %19s | %19s %6s\n", "E_beam",
                "R_std/E stat syst", "lin_std stat syst", "R_ht/E stat syst", "lin_ht stat syst",
                "dR/R stat syst", "signif");
  out += line;
  for (const auto& p : report.points) {
    const PointQuantityArray v = p.Values(), st = p.StatErrors(), sy = p.syst,
                             tot = p.TotalErrors();
    const auto cell = [&](int q) {
      char c[48];
      std::snprintf(c, sizeof c, "%6.2f %5.2f %5.2f", 100 * v[q], 100 * st[q], 100 * sy[q]);
      return std::string(c);
    };
    std::snprintf(line, sizeof line, "%8.4g | %19s %19s | %19s %19s | %19s %6.1f\n",
                  p.energy_gev, cell(quantity::kRresStd).c_str(),
                  cell(quantity::kLinearityStd).c_str(), cell(quantity::kRresHt).c_str(),
                  cell(quantity::kLinearityHt).c_str(), cell(quantity::kDeltaR).c_str(),
                  v[quantity::kDeltaR] / tot[quantity::kDeltaR]);
    out += line;
  }
  const HtGainSignificance& g = report.ht_gain;
  std::snprintf(line, sizeof line,
                "HT gain in R (stat+syst): weighted mean dR/R = %.2f +- %.2f %% (%.1f sigma); "
                "%d of %zu energies beyond 2 sigma\n",
                100 * g.mean, 100 * g.mean_error, g.mean_significance, g.energies_beyond_2sigma,
                g.energy_gev.size());
  out += line;
  return out;
}

}  // namespace

std::string FormatSummaryTable(const EnergyReport& report) {
  std::string out;
  char line[256];
  std::snprintf(line, sizeof line, "%8s %7s | %16s %15s %8s | %16s %15s %8s | %15s %15s\n",
                "E_beam", "events", "E_std [GeV]", "R_std/E [%]", "lin [%]", "E_ht [GeV]",
                "R_ht/E [%]", "lin [%]", "dE/E [%]", "dR/R [%]");
  out += line;
  for (const auto& p : report.points) {
    if (!p.standard.ok || !p.ht.ok) {
      std::snprintf(line, sizeof line, "%8.4g %7lld | two-step fit failed (standard: %s, HT: %s)\n",
                    p.energy_gev, static_cast<long long>(p.events), p.standard.ok ? "ok" : "failed",
                    p.ht.ok ? "ok" : "failed");
      out += line;
      continue;
    }
    std::snprintf(line, sizeof line,
                  "%8.4g %7lld | %7.3f +- %5.3f %6.2f +- %5.2f %8.2f | %7.3f +- %5.3f %6.2f +- "
                  "%5.2f %8.2f | %6.2f +- %5.2f %6.2f +- %5.2f\n",
                  p.energy_gev, static_cast<long long>(p.events), p.standard.mean,
                  p.standard.mean_error, 100 * p.standard.relative,
                  100 * p.standard.relative_error, 100 * p.linearity_std, p.ht.mean,
                  p.ht.mean_error, 100 * p.ht.relative, 100 * p.ht.relative_error,
                  100 * p.linearity_ht, 100 * p.delta_e, 100 * p.delta_e_err, 100 * p.delta_r,
                  100 * p.delta_r_err);
    out += line;
  }
  auto curve = [&](const char* name, const fit::ResolutionCurveFit& c) {
    if (!c.ok) {  // in words: a failed fit has no values to print
      out += std::string(name) + ": the resolution-curve fit failed" +
             (c.message.empty() ? std::string() : " (" + c.message + ")") + "\n";
      return;
    }
    std::snprintf(line, sizeof line,
                  "%s: R/E = %.3f/sqrt(E) (+) %.4f (+) %.3f/E   (a +- %.3f, b +- %.4f, c +- %.3f, "
                  "chi2/ndf = %.2f/%d)\n",
                  name, c.a, c.b, c.c, c.a_error, c.b_error, c.c_error, c.chi2, c.ndf);
    out += line;
  };
  const bool syst = !report.systematics.empty();
  curve(syst ? "standard (stat+syst)" : "standard", report.curve_std);
  curve(syst ? "HT       (stat+syst)" : "HT      ", report.curve_ht);
  if (syst) out += FormatSystematicsTable(report);
  return out;
}

void WriteReportFiles(const EnergyReport& report, const calib::FeatureTable& table,
                      const calib::CalibrationConstants& standard,
                      const calib::CalibrationConstants& ht, const ReportConfig& config,
                      const std::string& output_dir) {
  std::filesystem::create_directories(output_dir);
  const std::filesystem::path dir(output_dir);
  WriteSummaryCsv((dir / "summary.csv").string(), report);
  WriteSummaryJson((dir / "summary.json").string(), report, standard, ht);
  WriteEnergiesCsv((dir / "energies.csv").string(), report);
  WriteSystematicsCsv((dir / "systematics.csv").string(), report);
  ReportFigures figures = MakeReportFigures(table, report, standard, ht, config);
  for (const auto& [name, figure] : figures.files) SaveFigure(figure, (dir / name).string());
  WriteIndexHtml((dir / "index.html").string(), report, standard, ht, config, figures);
}

EnergyReport WriteReport(const calib::FeatureTable& table,
                         const calib::CalibrationConstants& standard,
                         const calib::CalibrationConstants& ht, const ReportConfig& config,
                         const std::string& output_dir) {
  EnergyReport report = ComputeEnergyReport(table, standard, ht, config);
  WriteReportFiles(report, table, standard, ht, config, output_dir);
  return report;
}

}  // namespace sdhcal::report
