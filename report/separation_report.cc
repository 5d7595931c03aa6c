#include "report/separation_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "core/event.h"
#include "io/atomic_file.h"
#include "io/provenance_json.h"
#include "plot/html_page.h"
#include "plot/plot.h"
#include "report/compare_output.h"
#include "report/figure_file.h"
#include "report/table_file.h"

namespace sdhcal::report {
namespace {

using Json = nlohmann::ordered_json;

Json JsonNumber(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }

Json FractionJson(const Fraction& f) {
  return Json{{"pass", f.pass},
              {"total", f.total},
              {"value", JsonNumber(f.value)},
              {"error", JsonNumber(f.error)},
              {"wilson_lower", JsonNumber(f.lower)},
              {"wilson_upper", JsonNumber(f.upper)}};
}

std::string Percent(double v, int digits = 1) {
  if (!std::isfinite(v)) return "n/a";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", digits, 100 * v);
  return buf;
}

// "v ± e %"; at 0 or 100 % (no binomial error) the 68 % Wilson bound instead.
std::string PercentWithError(const Fraction& f) {
  if (!std::isfinite(f.value)) return "n/a";
  if (f.pass == f.total) return Percent(f.value) + " % (> " + Percent(f.lower, 2) + " %)";
  if (f.pass == 0) return Percent(f.value) + " % (< " + Percent(f.upper, 2) + " %)";
  return Percent(f.value) + " ± " + Percent(f.error) + " %";
}

std::string FractionCsv(const Fraction& f) {
  return CsvNumber(f.value) + "," + CsvNumber(f.error) + "," + CsvNumber(f.lower) + "," +
         CsvNumber(f.upper);
}

std::string SeparationCsv(const SeparationResult& r, const SeparationConfig& c) {
  std::string s =
      "energy_gev,min_tracks,electron_events,electron_rejection,electron_rejection_err,"
      "electron_rejection_lo,electron_rejection_hi,hadron_events,hadron_efficiency,"
      "hadron_efficiency_err,hadron_efficiency_lo,hadron_efficiency_hi,"
      "paper_electron_rejection,paper_hadron_efficiency_min\n";
  for (const SeparationPoint& p : r.points) {
    const SeparationReference* paper = PaperReference(c, r.min_tracks, p.energy_gev);
    s += CsvNumber(p.energy_gev) + "," + std::to_string(r.min_tracks) + "," +
         std::to_string(p.electron_rejection.total) + "," + FractionCsv(p.electron_rejection) +
         "," + std::to_string(p.hadron_efficiency.total) + "," +
         FractionCsv(p.hadron_efficiency) + "," +
         CsvNumber(paper ? paper->electron_rejection : kNaN) + "," +
         CsvNumber(paper ? paper->hadron_efficiency : kNaN) + "\n";
  }
  return s;
}

std::string SamplesCsv(const SeparationResult& r) {
  std::string s =
      "particle,energy_gev,events,mean_tracks,mean_tracks_err,min_tracks,with_tracks,"
      "fraction,fraction_err,fraction_lo,fraction_hi\n";
  for (const TrackCountSample& t : r.samples) {
    const Measured m = t.MeanTracks();
    const Fraction f = FractionWithTracks(t, r.min_tracks);
    s += t.particle + "," + CsvNumber(t.energy_gev) + "," + std::to_string(t.events) + "," +
         CsvNumber(m.value) + "," + CsvNumber(m.error) + "," + std::to_string(r.min_tracks) +
         "," + std::to_string(f.pass) + "," + FractionCsv(f) + "\n";
  }
  return s;
}

std::string ScanCsv(const SeparationResult& r) {
  std::string s =
      "energy_gev,min_tracks,electron_rejection,electron_rejection_err,hadron_efficiency,"
      "hadron_efficiency_err\n";
  for (size_t k = 0; k < r.scan.size(); ++k) {
    for (const SeparationPoint& p : r.scan[k]) {
      s += CsvNumber(p.energy_gev) + "," + std::to_string(k + 1) + "," +
           CsvNumber(p.electron_rejection.value) + "," + CsvNumber(p.electron_rejection.error) +
           "," + CsvNumber(p.hadron_efficiency.value) + "," +
           CsvNumber(p.hadron_efficiency.error) + "\n";
    }
  }
  return s;
}

std::string TrackCountsCsv(const SeparationResult& r) {
  std::string s = "particle,energy_gev,ntracks,events,fraction,fraction_err\n";
  for (const TrackCountSample& t : r.samples) {
    for (size_t n = 0; n < t.counts.size(); ++n) {
      const Fraction f = BinomialFraction(t.counts[n], t.events);
      s += t.particle + "," + CsvNumber(t.energy_gev) + "," + std::to_string(n) + "," +
           std::to_string(t.counts[n]) + "," + CsvNumber(f.value) + "," + CsvNumber(f.error) +
           "\n";
    }
  }
  return s;
}

Json SeparationJson(const SeparationResult& r, const SeparationConfig& c) {
  Json j;
  j["selection"] = "at least " + std::to_string(r.min_tracks) + " HT track(s) tags a hadron";
  j["min_tracks"] = r.min_tracks;
  j["electron"] = c.electron;
  j["hadron"] = c.hadron;
  j["points"] = Json::array();
  for (const SeparationPoint& p : r.points) {
    const SeparationReference* paper = PaperReference(c, r.min_tracks, p.energy_gev);
    Json point{{"energy_gev", p.energy_gev},
               {"electron_rejection", FractionJson(p.electron_rejection)},
               {"hadron_efficiency", FractionJson(p.hadron_efficiency)}};
    point["paper"] = paper ? Json{{"electron_rejection", paper->electron_rejection},
                                  {"hadron_efficiency_min", paper->hadron_efficiency}}
                           : Json(nullptr);
    j["points"].push_back(point);
  }
  j["samples"] = Json::array();
  for (const TrackCountSample& t : r.samples) {
    const Measured m = t.MeanTracks();
    j["samples"].push_back(Json{{"particle", t.particle},
                                {"energy_gev", t.energy_gev},
                                {"events", t.events},
                                {"mean_tracks", JsonNumber(m.value)},
                                {"mean_tracks_error", JsonNumber(m.error)},
                                {"with_min_tracks", FractionJson(FractionWithTracks(t, r.min_tracks))},
                                {"track_counts", t.counts}});
  }
  AddProvenanceJson(j);
  return j;
}

// Energies of the fig. 10 figure: the configured ones present for both species, or all.
std::vector<double> FigureEnergies(const SeparationResult& r, const SeparationConfig& c) {
  std::vector<double> out;
  for (const SeparationPoint& p : r.points) {
    const bool wanted = c.figure_energies_gev.empty() ||
                        std::find(c.figure_energies_gev.begin(), c.figure_energies_gev.end(),
                                  p.energy_gev) != c.figure_energies_gev.end();
    if (wanted) out.push_back(p.energy_gev);
  }
  return out;
}

// A normalised track-count histogram with binomial error bars at the bin centres.
void AddCountSeries(const TrackCountSample& t, int max_n, const std::string& label,
                    const std::string& color, bool filled, plot::Panel* p) {
  plot::Hist h;
  h.lo = -0.5;
  h.hi = max_n + 0.5;
  h.label = label;
  h.color = color;
  h.filled = filled;
  plot::Graph errors;
  errors.color = color;
  errors.marker = plot::Marker::kNone;
  for (int n = 0; n <= max_n; ++n) {
    const int64_t k = n < static_cast<int>(t.counts.size()) ? t.counts[n] : 0;
    const Fraction f = BinomialFraction(k, t.events);
    h.counts.push_back(f.value);
    if (k > 0) {
      errors.x.push_back(n);
      errors.y.push_back(f.value);
      errors.y_err.push_back(f.error);
    }
  }
  p->hists.push_back(h);
  p->graphs.push_back(errors);
}

plot::Figure TrackCountFigure(const SeparationResult& r, const SeparationConfig& c) {
  const std::vector<double> energies = FigureEnergies(r, c);
  const int n_panels = std::max<int>(1, energies.size());
  plot::Figure fig("Number of HT tracks in e\u2212 and \u03c0\u2212 showers", 640,
                   120 + 190 * n_panels);
  int max_n = 4;
  for (double e : energies) {
    for (const std::string& particle : {c.electron, c.hadron}) {
      const TrackCountSample* t = r.Find(particle, e);
      if (t) max_n = std::max<int>(max_n, static_cast<int>(t->counts.size()) - 1);
    }
  }
  for (size_t k = 0; k < energies.size(); ++k) {
    plot::Panel& p = fig.AddPanel();
    p.x = {"number of HT tracks", -0.5, max_n + 0.5};
    p.y = {"fraction of events"};
    p.y.log = true;
    const TrackCountSample* h = r.Find(c.hadron, energies[k]);
    const TrackCountSample* e = r.Find(c.electron, energies[k]);
    AddCountSeries(*h, max_n, ParticleLabel(c.hadron) + " (" + std::to_string(h->events) +
                   " events)", plot::kBlue, true, &p);
    AddCountSeries(*e, max_n, ParticleLabel(c.electron) + " (" + std::to_string(e->events) +
                   " events)", plot::kVermillion, false, &p);
    // The lowest non-zero fraction sets the log range (an empty bin stays at the bottom).
    double lowest = 1;
    for (const TrackCountSample* t : {h, e}) {
      for (int64_t n : t->counts) {
        if (n > 0) lowest = std::min(lowest, static_cast<double>(n) / t->events);
      }
    }
    p.y.min = std::pow(10.0, std::floor(std::log10(lowest / 2)));
    p.y.max = 6;  // headroom for the notes and the legend above 1
    const SeparationPoint& pt = r.points[std::find_if(r.points.begin(), r.points.end(),
                                                      [&](const SeparationPoint& q) {
                                                        return q.energy_gev == energies[k];
                                                      }) -
                                         r.points.begin()];
    p.notes.push_back(EnergyLabel(energies[k]));
    p.notes.push_back("\u2265 " + std::to_string(r.min_tracks) + " track(s): " +
                      ParticleLabel(c.electron) + " rejection " +
                      Percent(pt.electron_rejection.value) + " %, " + ParticleLabel(c.hadron) +
                      " efficiency " + Percent(pt.hadron_efficiency.value) + " %");
  }
  if (energies.empty()) {
    plot::Panel& p = fig.AddPanel();
    p.x = {"number of HT tracks", -0.5, 4.5};
    p.y = {"fraction of events", 0, 1};
    p.notes.push_back("no energy with both " + c.electron + " and " + c.hadron + " samples");
  }
  return fig;
}

plot::Figure SelectionFigure(const SeparationResult& r, const SeparationConfig& c) {
  plot::Figure fig("Selection \u2265 " + std::to_string(r.min_tracks) + " HT track(s)", 640,
                   420);
  plot::Panel& p = fig.AddPanel();
  p.x = {"E_beam [GeV]"};
  p.x.include_zero = true;
  p.y = {"fraction"};
  p.dodge = true;  // measured and paper points share the beam energies
  plot::Graph rej, eff;
  rej.label = ParticleLabel(c.electron) + " rejection (measured)";
  rej.color = plot::kVermillion;
  rej.marker = plot::Marker::kCircle;
  rej.line = true;
  eff.label = ParticleLabel(c.hadron) + " efficiency (measured)";
  eff.color = plot::kBlue;
  eff.marker = plot::Marker::kSquare;
  eff.line = true;
  for (const SeparationPoint& pt : r.points) {
    rej.x.push_back(pt.energy_gev);
    rej.y.push_back(pt.electron_rejection.value);
    rej.y_err.push_back(pt.electron_rejection.error);
    eff.x.push_back(pt.energy_gev);
    eff.y.push_back(pt.hadron_efficiency.value);
    eff.y_err.push_back(pt.hadron_efficiency.error);
  }
  p.graphs.push_back(eff);
  p.graphs.push_back(rej);
  if (r.min_tracks == 1 && !c.paper.empty()) {
    plot::Graph prej, peff;
    prej.label = ParticleLabel(c.electron) + " rejection (paper \u00a73.3)";
    prej.color = plot::kVermillion;
    prej.marker = plot::Marker::kTriangle;
    peff.label = ParticleLabel(c.hadron) + " efficiency, lower bound (paper)";
    peff.color = plot::kBlue;
    peff.marker = plot::Marker::kTriangle;
    for (const SeparationReference& ref : c.paper) {
      prej.x.push_back(ref.energy_gev);
      prej.y.push_back(ref.electron_rejection);
      peff.x.push_back(ref.energy_gev);
      peff.y.push_back(ref.hadron_efficiency);
    }
    p.graphs.push_back(peff);
    p.graphs.push_back(prej);
  }
  double lowest = 1;
  for (const auto& g : p.graphs) {
    for (size_t i = 0; i < g.y.size(); ++i) {
      const double e = i < g.y_err.size() ? g.y_err[i] : 0.0;
      if (std::isfinite(g.y[i])) lowest = std::min(lowest, g.y[i] - e);
    }
  }
  p.y.min = std::min(0.9, std::floor(lowest * 20 - 1) / 20);
  p.y.max = 1.0;  // a fraction: the axis ends at 1 (markers on the frame are drawn whole)
  p.legend = plot::LegendPosition::kBottomRight;
  return fig;
}

std::string HtmlTables(const SeparationResult& r, const SeparationConfig& c) {
  std::string s =
      "<h2>Selection: at least " + std::to_string(r.min_tracks) +
      " HT track(s) tags a hadron</h2>\n<table>\n<tr><th>E_beam [GeV]</th><th>" +
      plot::EscapeXml(c.electron) + " events</th><th>" + plot::EscapeXml(c.electron) +
      " rejection</th><th>paper</th><th>" + plot::EscapeXml(c.hadron) + " events</th><th>" +
      plot::EscapeXml(c.hadron) + " efficiency</th><th>paper</th></tr>\n";
  for (const SeparationPoint& p : r.points) {
    const SeparationReference* paper = PaperReference(c, r.min_tracks, p.energy_gev);
    s += "<tr><td>" + FormatDouble(p.energy_gev) + "</td><td>" +
         std::to_string(p.electron_rejection.total) + "</td><td>" +
         plot::EscapeXml(PercentWithError(p.electron_rejection)) + "</td><td>" +
         (paper ? Percent(paper->electron_rejection, 0) + " %" : std::string("")) +
         "</td><td>" + std::to_string(p.hadron_efficiency.total) + "</td><td>" +
         plot::EscapeXml(PercentWithError(p.hadron_efficiency)) + "</td><td>" +
         (paper ? "&gt; " + Percent(paper->hadron_efficiency, 0) + " %" : std::string("")) +
         "</td></tr>\n";
  }
  s += "</table>\n<p class=\"small\">Errors are binomial, √(p(1−p)/n); the 68 % Wilson "
       "intervals are in separation.csv. The paper's numbers (§3.3) are for the 2012 beam test "
       "data and the ≥ 1 track selection.</p>\n";

  s += "<h2>Rejection and efficiency against the cut N</h2>\n<table>\n<tr><th>E_beam [GeV]"
       "</th>";
  for (size_t k = 0; k < r.scan.size(); ++k) {
    s += "<th>N ≥ " + std::to_string(k + 1) + ": rej. / eff. [%]</th>";
  }
  s += "</tr>\n";
  for (size_t i = 0; i < r.points.size(); ++i) {
    s += "<tr><td>" + FormatDouble(r.points[i].energy_gev) + "</td>";
    for (const auto& row : r.scan) {
      s += "<td>" + Percent(row[i].electron_rejection.value) + " / " +
           Percent(row[i].hadron_efficiency.value) + "</td>";
    }
    s += "</tr>\n";
  }
  s += "</table>\n<h2>Samples</h2>\n<table>\n<tr><th>particle</th><th>E_beam [GeV]</th>"
       "<th>events</th><th>mean tracks</th><th>with ≥ " +
       std::to_string(r.min_tracks) + " track(s)</th></tr>\n";
  for (const TrackCountSample& t : r.samples) {
    s += "<tr><td>" + plot::EscapeXml(t.particle.empty() ? "(none)" : t.particle) +
         "</td><td>" + FormatDouble(t.energy_gev) + "</td><td>" + std::to_string(t.events) +
         "</td><td>" + FormatMeasured(t.MeanTracks(), 3) + "</td><td>" +
         plot::EscapeXml(PercentWithError(FractionWithTracks(t, r.min_tracks))) + "</td></tr>\n";
  }
  s += "</table>\n";
  return s;
}

}  // namespace

SeparationResult WriteSeparationReport(const std::vector<EventFeatures>& features,
                                       const SeparationConfig& config,
                                       const std::string& output_dir) {
  namespace fs = std::filesystem;
  const SeparationResult r = ComputeSeparation(features, config);
  fs::create_directories(output_dir);
  const auto at = [&](const std::string& name) { return (fs::path(output_dir) / name).string(); };
  WriteCsvTable(at("separation.csv"), SeparationCsv(r, config));
  WriteFileAtomically(at("separation.json"), SeparationJson(r, config).dump(2) + "\n");
  WriteCsvTable(at("samples.csv"), SamplesCsv(r));
  WriteCsvTable(at("scan.csv"), ScanCsv(r));
  WriteCsvTable(at("track_counts.csv"), TrackCountsCsv(r));
  const plot::Figure counts = TrackCountFigure(r, config);
  const plot::Figure selection = SelectionFigure(r, config);
  SaveFigure(counts, at("track_counts.svg"));
  SaveFigure(selection, at("selection.svg"));
  std::string html =
      plot::HtmlPageStart(plot::HtmlPage("Electron/pion separation with HT tracks"));
  html += "<p>" + std::to_string(features.size()) +
          " events. An electromagnetic shower has almost no track segments, a hadronic "
          "shower several (paper §3.3, fig. 10). Tables: <a href=\"separation.csv\">"
          "separation.csv</a>, <a href=\"separation.json\">separation.json</a>, "
          "<a href=\"samples.csv\">samples.csv</a>, <a href=\"scan.csv\">scan.csv</a>, "
          "<a href=\"track_counts.csv\">track_counts.csv</a>.</p>\n";
  html += HtmlTables(r, config);
  html += "<h2>Figures</h2>\n<div class=\"figs\">\n<div>" + counts.ToSvg() +
          "<p class=\"small\">track_counts.svg</p></div>\n<div>" + selection.ToSvg() +
          "<p class=\"small\">selection.svg</p></div>\n</div>\n";
  html += plot::HtmlPageEnd();
  WriteFileAtomically(at("index.html"), html);
  return r;
}

std::string FormatSeparationTable(const SeparationResult& r, const SeparationConfig& c) {
  std::string s;
  char line[256];
  std::snprintf(line, sizeof line, "%8s  %8s  %-22s %-8s  %8s  %-22s %-8s\n", "E [GeV]",
                (c.electron + " ev").c_str(), (c.electron + " rejection").c_str(), "paper",
                (c.hadron + " ev").c_str(), (c.hadron + " efficiency").c_str(), "paper");
  s += line;
  for (const SeparationPoint& p : r.points) {
    const SeparationReference* paper = PaperReference(c, r.min_tracks, p.energy_gev);
    std::snprintf(line, sizeof line, "%8s  %8lld  %-22s %-8s  %8lld  %-22s %-8s\n",
                  FormatDouble(p.energy_gev).c_str(),
                  static_cast<long long>(p.electron_rejection.total),
                  PercentWithError(p.electron_rejection).c_str(),
                  paper ? (Percent(paper->electron_rejection, 0) + " %").c_str() : "",
                  static_cast<long long>(p.hadron_efficiency.total),
                  PercentWithError(p.hadron_efficiency).c_str(),
                  paper ? ("> " + Percent(paper->hadron_efficiency, 0) + " %").c_str() : "");
    s += line;
  }
  return s;
}

}  // namespace sdhcal::report
