// Output of `sdhcal compare` (paper §4, figs. 11–14): per beam energy the normalised
// distributions of the number of tracks, the track length (λ_I) and the angle ψ with a ratio
// panel against the first sample, and the three means against beam energy with the relative
// difference to the first sample. Every plotted series is also written as CSV.
#pragma once

#include <string>
#include <vector>

#include "analysis/compare.h"
#include "plot/plot.h"

namespace sdhcal::report {

/// File-name stem of an observable: "ntracks", "length", "angle".
std::string ObservableName(Observable o);

/// Fig. 11–13 style figure of one observable at one beam energy: a normalised histogram
/// with binomial error bars per sample, and below it the ratio of every other sample to
/// samples[0]. Samples lacking the energy are left out.
plot::Figure DistributionFigure(const CompareResult& result, Observable o, double energy_gev);
/// The CSV of that figure: sample,bin_lo,bin_hi,count,entries,fraction,fraction_err,ratio,
/// ratio_err (one row per sample and bin; "nan" where undefined).
std::string DistributionCsv(const CompareResult& result, Observable o, double energy_gev);

/// Fig. 14 style figure: the mean of the observable against beam energy per sample (error
/// σ/√n), and below it (mean − mean_ref)/mean_ref for every other sample.
plot::Figure MeansFigure(const CompareResult& result, Observable o);
/// The CSV of that figure: sample,energy_gev,events,entries,mean,mean_err,rel_diff,
/// rel_diff_err.
std::string MeansCsv(const CompareResult& result, Observable o);

/// Writes into `output_dir` (created if needed): means_<obs>.{svg,csv} for the three
/// observables, <obs>_<E>gev.{svg,csv} per beam energy, and index.html (tables of the means
/// and every figure inline).
void WriteCompareReport(const CompareResult& result, const std::string& output_dir);

/// Reads the inputs (ReadCompareSamples) and writes the report; returns the result. The
/// library entry point of `sdhcal compare`.
CompareResult RunCompare(const std::vector<CompareInput>& inputs, const CompareConfig& config,
                         const std::string& output_dir);

/// Means per sample and energy as fixed-width text for terminals.
std::string FormatCompareTable(const CompareResult& result);

}  // namespace sdhcal::report
