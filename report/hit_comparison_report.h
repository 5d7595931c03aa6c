// Output of `sdhcal compare-hits`: the hit-level observables of several samples
// (report/hit_observables.h) as a table (summary.csv, and the same as text), one SVG per
// observable with every sample overlaid and a ratio panel against the first sample, and an
// index.html showing both. All outputs of one run are committed together.
#pragma once

#include <string>
#include <vector>

#include "core/geometry.h"
#include "io/hit_io.h"
#include "analysis/hit_observables.h"
#include "plot/plot.h"

namespace sdhcal::report {

/// One NAME=FILE item of --samples.
struct HitSampleInput {
  std::string name;
  std::string path;
};

/// Parses "NAME=FILE,NAME=FILE,..." (SplitSampleList). Throws std::invalid_argument naming
/// --samples and the bad item (no '=', empty name or file, a repeated name) or an empty list.
std::vector<HitSampleInput> ParseHitSamples(const std::string& text);

/// Settings of one comparison. Defaults are the command's flag defaults.
struct HitComparisonConfig {
  HitObservablesConfig observables;  ///< binning, the same for every sample
  int64_t max_events = 0;            ///< events read per sample (0: all)
  /// Only events with more hits than this (−1 = all); max_events counts the kept ones.
  int64_t nhit_above = -1;
  /// Throws std::invalid_argument naming the field (max_events < 0, a bad binning).
  void Validate() const;
};

/// Reads every sample in turn (ReadHitObservables); InputError names a bad file.
std::vector<HitSample> ReadHitSamples(const std::vector<HitSampleInput>& inputs,
                                      const Geometry& geometry, const HitComparisonConfig& config,
                                      const HitReaderOptions& options);

/// summary.csv: header `sample,observable,value,error,ratio,ratio_error,chi2,ndf,chi2_ndf,ks`,
/// one row per HitSummaryRow ("nan" where undefined).
std::string HitSummaryCsv(const std::vector<HitSummaryRow>& rows);
/// The same table as fixed-width text for terminals ("-" where undefined).
std::string FormatHitSummary(const std::vector<HitSummaryRow>& rows);

/// The figure of one observable: every sample overlaid (distributions normalised to unit
/// area with Poisson errors √n/N; profiles per event), and below the ratio to samples[0].
plot::Figure HitObservableFigure(const std::vector<HitSample>& samples, HitObservable o);

/// Writes into `output_dir` (created if needed) summary.csv, <observable>.svg for every
/// HitObservable (HitObservableName) and index.html. Every file is rendered first and
/// written to a temporary file; only when all are written are they renamed into place, so a
/// failure leaves none of them. Throws OutputError on a write failure.
void WriteHitComparison(const std::vector<HitSample>& samples, const std::string& output_dir);

}  // namespace sdhcal::report
