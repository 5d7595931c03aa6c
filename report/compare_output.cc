#include "report/compare_output.h"

#include <cmath>
#include <cstdio>

#include "reco/event.h"
#include "report/plot.h"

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

std::string HtmlPageStart(const std::string& title) {
  return "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\"/>\n<title>" +
         plot::EscapeXml(title) +
         "</title>\n<style>\n"
         "body{font-family:'DejaVu Sans',Helvetica,Arial,sans-serif;margin:2em;"
         "max-width:1500px;color:#222}\n"
         "table{border-collapse:collapse;margin:0.6em 0}td,th{border:1px solid #bbb;"
         "padding:3px 8px;text-align:right;font-size:13px}th{background:#eef}\n"
         ".small{font-size:12px;color:#555}.figs{display:flex;flex-wrap:wrap;gap:12px}\n"
         ".figs div{border:1px solid #ddd;padding:4px}h2{border-bottom:1px solid #ccc}\n"
         "</style>\n</head>\n<body>\n<h1>" +
         plot::EscapeXml(title) + "</h1>\n";
}

std::string HtmlPageEnd() { return "</body>\n</html>\n"; }

}  // namespace sdhcal::report
