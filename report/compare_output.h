// Small output helpers shared by the separation and comparison reports: CSV numbers, energy
// labels and the common HTML page frame (one style across the toolkit). File-name tags of
// energies are report_figures.h's EnergyTag.
#pragma once

#include <string>

#include "report/compare_stats.h"

namespace sdhcal::report {

/// Shortest round-trip decimal, "nan" for NaN and "inf"/"-inf" for infinities.
std::string CsvNumber(double v);

/// "v ± e" with `digits` decimals (printf %.*f); "n/a" when v is NaN, no "± e" when e is NaN.
std::string FormatMeasured(Measured m, int digits);

/// Display form of a particle name: "pi-" → "π−", "e-" → "e−", "mu-" → "μ−", "pi+" → "π+",
/// "mu+" → "μ+"; others unchanged.
std::string ParticleLabel(const std::string& particle);

/// Display form of a beam energy: 10 → "10 GeV".
std::string EnergyLabel(double energy_gev);

/// The head of a self-contained HTML page (no scripts, no network) with the toolkit's
/// style, an <h1> with `title` (escaped), ready for the body.
std::string HtmlPageStart(const std::string& title);
/// Closes the page opened by HtmlPageStart.
std::string HtmlPageEnd();

}  // namespace sdhcal::report
