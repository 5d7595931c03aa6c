// Small output helpers shared by the separation and comparison reports: CSV numbers, energy
// labels, the common HTML page frame (one style across the toolkit), sample colours and the
// overlay-with-ratio figure. File-name tags of energies are report_figures.h's EnergyTag.
#pragma once

#include <string>
#include <vector>

#include "analysis/compare_stats.h"
#include "plot/plot.h"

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

/// Colour and marker of sample number s in comparison figures (the palette in order).
const std::string& SampleColor(size_t s);
plot::Marker SampleMarker(size_t s);

/// One sample of an overlay figure: a value with its error per equal bin over [lo, hi).
struct OverlaySeries {
  std::string label;  ///< legend entry
  double lo = 0, hi = 1;
  std::vector<Measured> values;  ///< per bin (NaN drawn at 0); empty: the sample is missing
};

/// Samples overlaid with a ratio panel below (paper figs. 11–13 style, 600 × 540 px):
/// series[0] is the reference, drawn filled; the ratio panel's note reads
/// "sample / <reference_name>". Each series is a step histogram with error bars where the
/// value is finite and non-zero (side by side within the bin, by sample number), and the
/// bottom panel shows series[s] / series[0] bin by bin (Ratio, independent samples) for
/// s ≥ 1 where both values are finite and non-zero, if both have the same binning. Its y
/// range is the points ± errors clamped to [0, 3]. A missing series (no values) is not
/// drawn but keeps its colour and place. `x` gives the x label and shown range, `y` the top
/// panel's y axis.
plot::Figure OverlayRatioFigure(const std::string& title, const plot::Axis& x,
                                const plot::Axis& y, const std::vector<OverlaySeries>& series,
                                const std::string& reference_name);

}  // namespace sdhcal::report
