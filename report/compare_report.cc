#include "report/compare_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "core/event.h"
#include "io/atomic_file.h"
#include "report/figure_file.h"
#include "plot/html_page.h"
#include "report/compare_output.h"
#include "report/report_figures.h"
#include "report/table_file.h"

namespace sdhcal::report {
namespace {

struct ObservableText {
  const char* name;     // file stem
  const char* title;    // figure title
  const char* x_label;  // distribution x axis (with unit)
  const char* y_label;  // distribution y axis
  const char* mean_label;
  const char* entries;  // what an entry is
  const char* mean_title;
};

const ObservableText& Text(Observable o) {
  static const ObservableText kText[kNumObservables] = {
      {"ntracks", "Number of HT tracks", "number of HT tracks per event", "fraction of events",
       "mean number of HT tracks", "events", "Mean number of HT tracks per event"},
      {"length", "Track length", "track length [\u03bb_I]", "fraction of tracks",
       "mean track length [\u03bb_I]", "tracks", "Mean track length"},
      {"angle", "Track angle \u03c8 to the incoming hadron", "angle \u03c8 [\u00b0]",
       "fraction of tracks", "mean angle \u03c8 [\u00b0]", "tracks", "Mean track angle \u03c8"},
  };
  return kText[static_cast<int>(o)];
}

// The data of sample s at energy e for observable o, or nullptr when missing or empty.
const ObservableData* DataAt(const CompareResult& r, size_t s, double e, Observable o) {
  const SampleEnergy* cell = r.Find(s, e);
  if (!cell || cell->at(o).hist.entries == 0) return nullptr;
  return &cell->at(o);
}

// Shown x range of a distribution: the angle axis in full; counts and lengths up to the
// last bin with entries in any sample (at least 5 bins).
std::pair<double, double> ShownRange(const CompareResult& r, Observable o, double e) {
  const BinnedCounts* any = nullptr;
  int last = 0;
  for (size_t s = 0; s < r.labels.size(); ++s) {
    const ObservableData* d = DataAt(r, s, e, o);
    if (!d) continue;
    any = &d->hist;
    for (int b = 0; b < d->hist.bins(); ++b) {
      if (d->hist.counts[b] > 0) last = std::max(last, b);
    }
  }
  if (!any) return {0, 1};
  if (o == Observable::kAngle) return {any->lo, any->hi};
  return {any->lo, any->BinHi(std::min(any->bins() - 1, std::max(last + 1, 4)))};
}

}  // namespace

std::string ObservableName(Observable o) { return Text(o).name; }

plot::Figure DistributionFigure(const CompareResult& r, Observable o, double e) {
  const ObservableText& text = Text(o);
  const auto [x_lo, x_hi] = ShownRange(r, o, e);
  plot::Axis y{text.y_label};
  y.include_zero = true;
  std::vector<OverlaySeries> series(r.labels.size());
  for (size_t s = 0; s < r.labels.size(); ++s) {
    const ObservableData* d = DataAt(r, s, e, o);
    if (!d) continue;  // a missing sample keeps its colour
    series[s] = {r.labels[s] + " (" + std::to_string(d->hist.entries) + " " + text.entries + ")",
                 d->hist.lo, d->hist.hi, NormalisedWithRatio(d->hist, nullptr).fraction};
  }
  return OverlayRatioFigure(std::string(text.title) + ", " + EnergyLabel(e),
                            {text.x_label, x_lo, x_hi}, y, series,
                            r.labels.empty() ? std::string() : r.labels[0]);
}

std::string DistributionCsv(const CompareResult& r, Observable o, double e) {
  std::string out = "sample,bin_lo,bin_hi,count,entries,fraction,fraction_err,ratio,ratio_err\n";
  const ObservableData* ref = DataAt(r, 0, e, o);
  for (size_t s = 0; s < r.labels.size(); ++s) {
    const ObservableData* d = DataAt(r, s, e, o);
    if (!d) continue;
    const DistributionSeries series =
        NormalisedWithRatio(d->hist, s > 0 && ref ? &ref->hist : nullptr);
    for (size_t b = 0; b < series.lo.size(); ++b) {
      out += r.labels[s] + "," + CsvNumber(series.lo[b]) + "," + CsvNumber(series.hi[b]) + "," +
             std::to_string(series.counts[b]) + "," + std::to_string(d->hist.entries) + "," +
             CsvNumber(series.fraction[b].value) + "," + CsvNumber(series.fraction[b].error) +
             "," + CsvNumber(series.ratio[b].value) + "," + CsvNumber(series.ratio[b].error) +
             "\n";
    }
  }
  return out;
}

plot::Figure MeansFigure(const CompareResult& r, Observable o) {
  const ObservableText& text = Text(o);
  plot::Figure fig(text.mean_title, 600, 540);
  plot::Panel& top = fig.AddPanel(2.0);
  plot::Panel& bottom = fig.AddPanel(1.0);
  top.x = {"E_beam [GeV]"};
  top.x.include_zero = true;
  top.y = {text.mean_label};
  top.legend = o == Observable::kAngle ? plot::LegendPosition::kTopRight
                                       : plot::LegendPosition::kBottomRight;
  bottom.y = {"relative difference"};
  top.dodge = bottom.dodge = true;  // the samples share the beam energies
  if (!r.labels.empty()) {
    bottom.notes.push_back("(mean \u2212 " + r.labels[0] + ") / " + r.labels[0]);
  }
  bottom.hlines.push_back({0.0, plot::kGray, true});
  bottom.legend = plot::LegendPosition::kNone;
  for (size_t s = 0; s < r.labels.size(); ++s) {
    plot::Graph mean, diff;
    mean.label = r.labels[s];
    mean.color = diff.color = SampleColor(s);
    mean.marker = diff.marker = SampleMarker(s);
    mean.line = true;
    for (double e : r.energies) {
      const ObservableData* d = DataAt(r, s, e, o);
      if (!d) continue;
      const Measured m = d->mean.ToMeasured();
      mean.x.push_back(e);
      mean.y.push_back(m.value);
      mean.y_err.push_back(std::isfinite(m.error) ? m.error : 0.0);
      const ObservableData* ref = DataAt(r, 0, e, o);
      if (s == 0 || !ref) continue;
      const Measured rd = RelativeDifference(m, ref->mean.ToMeasured());
      if (!std::isfinite(rd.value)) continue;
      diff.x.push_back(e);
      diff.y.push_back(rd.value);
      diff.y_err.push_back(std::isfinite(rd.error) ? rd.error : 0.0);
    }
    top.graphs.push_back(mean);
    if (s > 0) bottom.graphs.push_back(diff);
  }
  return fig;
}

std::string MeansCsv(const CompareResult& r, Observable o) {
  std::string out = "sample,energy_gev,events,entries,mean,mean_err,rel_diff,rel_diff_err\n";
  for (size_t s = 0; s < r.labels.size(); ++s) {
    for (double e : r.energies) {
      const SampleEnergy* cell = r.Find(s, e);
      if (!cell) continue;
      const ObservableData& d = cell->at(o);
      const Measured m = d.mean.ToMeasured();
      const SampleEnergy* ref = r.Find(0, e);
      const Measured rd = s > 0 && ref ? RelativeDifference(m, ref->at(o).mean.ToMeasured())
                                       : Measured{};
      out += r.labels[s] + "," + CsvNumber(e) + "," + std::to_string(cell->events) + "," +
             std::to_string(d.mean.count()) + "," + CsvNumber(m.value) + "," +
             CsvNumber(m.error) + "," + CsvNumber(rd.value) + "," + CsvNumber(rd.error) + "\n";
    }
  }
  return out;
}

void WriteCompareReport(const CompareResult& r, const std::string& output_dir) {
  namespace fs = std::filesystem;
  fs::create_directories(output_dir);
  const auto at = [&](const std::string& name) { return (fs::path(output_dir) / name).string(); };
  const Observable all[] = {Observable::kTracks, Observable::kLength, Observable::kAngle};

  std::string html =
      plot::HtmlPageStart(plot::HtmlPage("HT track observables: sample comparison"));
  html += "<p>Samples: ";
  for (size_t s = 0; s < r.labels.size(); ++s) {
    html += (s ? ", " : "") + std::string("<b>") + plot::EscapeXml(r.labels[s]) + "</b>" +
            (s == 0 ? " (reference)" : "");
  }
  html += ". Paper §4, figs. 11–14: the number of Hough-transform track segments per event, "
          "their length in interaction lengths (steel only) and their angle ψ to the incoming "
          "hadron. Distributions are normalised to unit area; errors are statistical "
          "(binomial per bin, σ/√n for means) and propagated to the ratios and relative "
          "differences assuming independent samples. Every figure has a CSV of the same "
          "name.</p>\n";

  html += "<h2>Means</h2>\n<table>\n<tr><th>sample</th><th>E_beam [GeV]</th><th>events</th>"
          "<th>tracks/event</th><th>length [λ_I]</th><th>ψ [°]</th></tr>\n";
  for (size_t s = 0; s < r.labels.size(); ++s) {
    for (double e : r.energies) {
      const SampleEnergy* cell = r.Find(s, e);
      if (!cell) continue;
      html += "<tr><td>" + plot::EscapeXml(r.labels[s]) + "</td><td>" + FormatDouble(e) +
              "</td><td>" + std::to_string(cell->events) + "</td>";
      for (Observable o : all) {
        html += "<td>" + FormatMeasured(cell->at(o).mean.ToMeasured(), o == Observable::kAngle ? 2 : 3) +
                "</td>";
      }
      html += "</tr>\n";
    }
  }
  html += "</table>\n<h2>Means against beam energy (fig. 14)</h2>\n<div class=\"figs\">\n";
  for (Observable o : all) {
    const std::string stem = "means_" + ObservableName(o);
    const plot::Figure fig = MeansFigure(r, o);
    SaveFigure(fig, at(stem + ".svg"));
    WriteCsvTable(at(stem + ".csv"), MeansCsv(r, o));
    html += "<div>" + fig.ToSvg() + "<p class=\"small\"><a href=\"" + stem + ".svg\">" + stem +
            ".svg</a>, <a href=\"" + stem + ".csv\">" + stem + ".csv</a></p></div>\n";
  }
  html += "</div>\n";
  static const char* kFigureNames[] = {"fig. 11", "fig. 12", "fig. 13"};
  for (Observable o : all) {
    html += "<h2>" + plot::EscapeXml(Text(o).title) + " per beam energy (" +
            kFigureNames[static_cast<int>(o)] + ")</h2>\n<div class=\"figs\">\n";
    for (double e : r.energies) {
      const std::string stem = ObservableName(o) + "_" + EnergyTag(e);
      const plot::Figure fig = DistributionFigure(r, o, e);
      SaveFigure(fig, at(stem + ".svg"));
      WriteCsvTable(at(stem + ".csv"), DistributionCsv(r, o, e));
      html += "<div>" + fig.ToSvg() + "<p class=\"small\"><a href=\"" + stem + ".svg\">" +
              stem + ".svg</a>, <a href=\"" + stem + ".csv\">" + stem + ".csv</a></p></div>\n";
    }
    html += "</div>\n";
  }
  html += plot::HtmlPageEnd();
  WriteFileAtomically(at("index.html"), html);
}

CompareResult RunCompare(const std::vector<CompareInput>& inputs, const CompareConfig& config,
                         const std::string& output_dir) {
  const CompareResult r = ReadCompareSamples(inputs, config);
  WriteCompareReport(r, output_dir);
  return r;
}

std::string FormatCompareTable(const CompareResult& r) {
  std::string s;
  char line[256];
  std::snprintf(line, sizeof line, "%-20s %8s %8s  %-18s %-18s %-18s\n", "sample", "E [GeV]",
                "events", "tracks/event", "length [lambda_I]", "psi [deg]");
  s += line;
  for (size_t k = 0; k < r.labels.size(); ++k) {
    for (double e : r.energies) {
      const SampleEnergy* cell = r.Find(k, e);
      if (!cell) continue;
      std::snprintf(line, sizeof line, "%-20s %8s %8lld  %-18s %-18s %-18s\n",
                    r.labels[k].c_str(), FormatDouble(e).c_str(),
                    static_cast<long long>(cell->events),
                    FormatMeasured(cell->at(Observable::kTracks).mean.ToMeasured(), 3).c_str(),
                    FormatMeasured(cell->at(Observable::kLength).mean.ToMeasured(), 3).c_str(),
                    FormatMeasured(cell->at(Observable::kAngle).mean.ToMeasured(), 2).c_str());
      s += line;
    }
  }
  return s;
}

}  // namespace sdhcal::report
