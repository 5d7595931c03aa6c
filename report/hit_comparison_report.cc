#include "report/hit_comparison_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <utility>

#include "io/atomic_file.h"
#include "io/input_error.h"
#include "analysis/compare.h"
#include "plot/html_page.h"
#include "report/compare_output.h"
#include "report/figure_file.h"
#include "report/table_file.h"

namespace sdhcal::report {
namespace {

struct FigureText {
  const char* title;
  const char* x_label;
  const char* y_label;
  bool log_y;
};

const FigureText& Text(HitObservable o) {
  static const FigureText kText[kNumHitObservables] = {
      {"Number of hits per event", "Nhit", "fraction of events", false},
      {"Hits per threshold level", "threshold level (1, 2, 3)", "fraction of hits", true},
      {"Longitudinal profile", "layer k", "hits per event", false},
      {"Fired layers per event", "fired layers", "fraction of events", false},
      {"Mean hit layer of the event", "event's mean layer k", "fraction of events", false},
      {"Radial profile around the event's barycentre axis", "r [cm]",
       "hits per event per bin", true},
      {"Hits per fired layer", "Nhit / fired layers", "fraction of events", false},
      {"Threshold-2 fraction against layer", "layer k", "N2 / N in the layer", false},
      {"Threshold-3 fraction against layer", "layer k", "N3 / N in the layer", false},
  };
  return kText[static_cast<int>(o)];
}

// Values shown per bin: unit-area fractions with Poisson errors for the distributions, per
// event for the two profiles, N_t/N (binomial) against layer.
std::vector<Measured> Values(const HitObservables& h, HitObservable o) {
  switch (o) {
    case HitObservable::kLayerProfile: return h.LayerProfile();
    case HitObservable::kRadial: return h.RadialProfile();
    case HitObservable::kThreshold2VsLayer: return h.ThresholdFractionByLayer(2);
    case HitObservable::kThreshold3VsLayer: return h.ThresholdFractionByLayer(3);
    default: break;
  }
  const BinnedCounts& c = h.Histogram(o);
  std::vector<Measured> out(c.counts.size());
  if (c.entries == 0) return out;
  const double n = static_cast<double>(c.entries);
  for (size_t b = 0; b < c.counts.size(); ++b) {
    const double k = static_cast<double>(c.counts[b]);
    out[b] = {k / n, std::sqrt(k) / n};
  }
  return out;
}

// The bin range of `o` shown in its figure: the whole axis for the layer and radial ones,
// else the filled bins of every sample with one empty bin on each side.
std::pair<double, double> ShownRange(const std::vector<HitSample>& samples, HitObservable o,
                                     const BinnedCounts& axis) {
  switch (o) {
    case HitObservable::kNhit:
    case HitObservable::kFiredLayers:
    case HitObservable::kHitsPerFiredLayer: break;
    default: return {axis.lo, axis.hi};
  }
  int first = axis.bins(), last = -1;
  for (const HitSample& s : samples) {
    const BinnedCounts& c = s.observables.Histogram(o);
    for (int b = 0; b < c.bins(); ++b) {
      if (c.counts[b] == 0) continue;
      first = std::min(first, b);
      last = std::max(last, b);
    }
  }
  if (last < 0) return {axis.lo, axis.hi};
  return {axis.BinLo(std::max(0, first - 1)), axis.BinHi(std::min(axis.bins() - 1, last + 1))};
}

// Bin edges of the series of `o` (every sample has the same binning).
BinnedCounts Axis(const HitObservables& h, HitObservable o) {
  if (o == HitObservable::kThreshold2VsLayer || o == HitObservable::kThreshold3VsLayer) {
    return h.Histogram(HitObservable::kLayerProfile);
  }
  return h.Histogram(o);
}

std::string Cell(double v, const char* format) {
  if (!std::isfinite(v)) return "-";
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

// An HTML/text cell of a row's χ²/ndf: "χ²/ndf (ndf)".
std::string Chi2Text(const Chi2& c) {
  if (c.ndf == 0) return "-";
  return Cell(c.PerNdf(), "%.3g") + " (" + std::to_string(c.ndf) + ")";
}

}  // namespace

std::vector<HitSampleInput> ParseHitSamples(const std::string& text) {
  constexpr const char* kExpected = "NAME=FILE";
  std::vector<HitSampleInput> out;
  for (const LabelledItem& it : SplitSampleList(text, kExpected)) {
    if (it.value.empty()) throw BadSampleItem(it.item, "empty file name", kExpected);
    for (const HitSampleInput& seen : out) {
      if (seen.name == it.label) {
        throw BadSampleItem(it.item, "the name '" + it.label + "' is used twice", kExpected);
      }
    }
    out.push_back({it.label, it.value});
  }
  return out;
}

void HitComparisonConfig::Validate() const {
  if (max_events < 0) throw std::invalid_argument("max_events must be >= 0 (0: all)");
  if (nhit_above < -1) throw std::invalid_argument("nhit_above must be >= -1 (-1: all events)");
  observables.Validate();
}

std::vector<HitSample> ReadHitSamples(const std::vector<HitSampleInput>& inputs,
                                      const Geometry& geometry, const HitComparisonConfig& config,
                                      const HitReaderOptions& options) {
  config.Validate();
  std::vector<HitSample> out;
  out.reserve(inputs.size());
  for (const HitSampleInput& in : inputs) {
    uint64_t dropped = 0;
    HitObservables obs = ReadHitObservables(in.path, geometry, config.observables, options,
                                            config.max_events, &dropped, config.nhit_above);
    // A sample without a single event compares nothing (χ² of ndf 0): refused as reco
    // refuses it (issue 35), almost always a truncated transfer.
    if (obs.events() == 0) {
      throw InputError(in.path + (config.nhit_above >= 0
                                      ? ": no event with more than " +
                                            std::to_string(config.nhit_above) +
                                            " hits (--compare_hits_nhit_above)"
                                      : ": no events (header only, or a truncated file?)"));
    }
    out.push_back({in.name, in.path, std::move(obs), dropped});
  }
  return out;
}

std::string HitSummaryCsv(const std::vector<HitSummaryRow>& rows) {
  std::string out = "sample,observable,value,error,ratio,ratio_error,chi2,ndf,chi2_ndf,ks\n";
  for (const HitSummaryRow& r : rows) {
    out += r.sample + "," + r.observable + "," + CsvNumber(r.value.value) + "," +
           CsvNumber(r.value.error) + "," + CsvNumber(r.ratio.value) + "," +
           CsvNumber(r.ratio.error) + "," + CsvNumber(r.chi2.chi2) + "," +
           std::to_string(r.chi2.ndf) + "," + CsvNumber(r.chi2.PerNdf()) + "," +
           CsvNumber(r.ks) + "\n";
  }
  return out;
}

std::string FormatHitSummary(const std::vector<HitSummaryRow>& rows) {
  size_t name_width = 6;
  for (const HitSummaryRow& r : rows) name_width = std::max(name_width, r.sample.size());
  std::string s;
  char line[320];
  std::snprintf(line, sizeof line, "%-*s  %-26s %12s %10s %8s %8s %15s %7s\n",
                static_cast<int>(name_width), "sample", "observable", "value", "error", "ratio",
                "ratio_err", "chi2/ndf (ndf)", "KS");
  s += line;
  for (const HitSummaryRow& r : rows) {
    std::snprintf(line, sizeof line, "%-*s  %-26s %12s %10s %8s %8s %15s %7s\n",
                  static_cast<int>(name_width), r.sample.c_str(), r.observable.c_str(),
                  Cell(r.value.value, "%.6g").c_str(), Cell(r.value.error, "%.3g").c_str(),
                  Cell(r.ratio.value, "%.4f").c_str(), Cell(r.ratio.error, "%.4f").c_str(),
                  Chi2Text(r.chi2).c_str(), Cell(r.ks, "%.4f").c_str());
    s += line;
  }
  return s;
}

plot::Figure HitObservableFigure(const std::vector<HitSample>& samples, HitObservable o) {
  const FigureText& text = Text(o);
  std::vector<OverlaySeries> series;
  plot::Axis x{text.x_label};
  if (!samples.empty()) {
    const BinnedCounts axis = Axis(samples[0].observables, o);
    std::tie(x.min, x.max) = ShownRange(samples, o, axis);
  }
  for (const HitSample& s : samples) {
    const BinnedCounts axis = Axis(s.observables, o);
    series.push_back({s.name + " (" + std::to_string(s.observables.events()) + " events)",
                      axis.lo, axis.hi, Values(s.observables, o)});
  }
  plot::Axis y{text.y_label};
  y.log = text.log_y;
  y.include_zero = !text.log_y;
  return OverlayRatioFigure(text.title, x, y, series,
                            samples.empty() ? std::string() : samples[0].name);
}

namespace {

std::string IndexHtml(const std::vector<HitSample>& samples,
                      const std::vector<HitSummaryRow>& rows,
                      const std::vector<std::pair<std::string, std::string>>& figures) {
  std::string html = plot::HtmlPageStart(plot::HtmlPage("Hit-level comparison"));
  html += "<p>Samples: ";
  for (size_t s = 0; s < samples.size(); ++s) {
    html += (s ? ", " : "") + std::string("<b>") + plot::EscapeXml(samples[s].name) + "</b> (" +
            plot::EscapeXml(samples[s].path) + ")" + (s == 0 ? " — the reference" : "");
  }
  html +=
      ".</p>\n<p>Layers are 0-based; pad centres at x = (i + 0.5) · pitch. The radial "
      "distance r of a hit is measured from its event's barycentre axis: the line parallel "
      "to z through the unweighted mean (x̄, ȳ) of the event's pad centres; bins are one pad "
      "pitch wide. Distributions are normalised to unit area with Poisson errors √n/N; the "
      "longitudinal and radial profiles are hits per event. χ²/ndf compares the normalised "
      "shapes bin by bin, Σ (a/A − r/R)² / (a/A² + r/R²) over the bins where either sample "
      "has entries (ndf = bins − 1), or, for the threshold fractions against layer, the "
      "per-layer fractions with binomial errors (ndf = layers). KS is the largest difference "
      "of the binned cumulative distributions. Ratios are to the reference, with errors "
      "of independent samples. dropped_out_of_geometry counts the hits on pads outside the "
      "geometry that the reader skipped (--out_of_geometry=drop); they are in no "
      "observable.</p>\n<h2>Summary (summary.csv)</h2>\n<table>\n<tr><th>sample"
      "</th><th>observable</th><th>value</th><th>ratio</th><th>χ²/ndf (ndf)</th><th>KS</th>"
      "</tr>\n";
  for (const HitSummaryRow& r : rows) {
    html += "<tr><td>" + plot::EscapeXml(r.sample) + "</td><td>" + r.observable + "</td><td>" +
            FormatMeasured(r.value, r.value.value >= 100 ? 1 : 4) + "</td><td>" +
            FormatMeasured(r.ratio, 4) + "</td><td>" + Chi2Text(r.chi2) + "</td><td>" +
            Cell(r.ks, "%.4f") + "</td></tr>\n";
  }
  html += "</table>\n<h2>Figures</h2>\n<div class=\"figs\">\n";
  for (const auto& [stem, svg] : figures) {
    html += "<div>" + svg + "<p class=\"small\"><a href=\"" + stem + ".svg\">" + stem +
            ".svg</a></p></div>\n";
  }
  html += "</div>\n" + plot::HtmlPageEnd();
  return html;
}

}  // namespace

void WriteHitComparison(const std::vector<HitSample>& samples, const std::string& output_dir) {
  namespace fs = std::filesystem;
  const std::vector<HitSummaryRow> rows = HitSummary(samples);
  std::vector<std::pair<std::string, std::string>> files;  // name, content
  std::vector<std::pair<std::string, std::string>> figures;  // stem, SVG
  files.emplace_back("summary.csv", WithProvenance(HitSummaryCsv(rows)));
  for (int o = 0; o < kNumHitObservables; ++o) {
    const HitObservable obs = static_cast<HitObservable>(o);
    const std::string stem = HitObservableName(obs);
    figures.emplace_back(stem, HitObservableFigure(samples, obs).ToSvg());
    files.emplace_back(stem + ".svg", SvgWithProvenance(figures.back().second));
  }
  files.emplace_back("index.html", IndexHtml(samples, rows, figures));
  // Everything is rendered; now write all temporaries, then rename them all.
  fs::create_directories(output_dir);
  std::vector<std::unique_ptr<AtomicFile>> out;
  for (const auto& [name, content] : files) {
    out.push_back(std::make_unique<AtomicFile>((fs::path(output_dir) / name).string()));
    out.back()->Write(content);
  }
  for (auto& f : out) f->Commit();
}

}  // namespace sdhcal::report
