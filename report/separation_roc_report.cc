#include "report/separation_roc_report.h"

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
#include "report/report_figures.h"
#include "report/table_file.h"

namespace sdhcal::report {
namespace {

using Json = nlohmann::ordered_json;

// The figure shows the region of the paper's operating points; the CSV has every point.
constexpr double kFigureMinRejection = 0.9;

Json Number(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }

std::string RocFractionCsv(const Fraction& f) {
  return std::to_string(f.pass) + "," + std::to_string(f.total) + "," + CsvNumber(f.value) +
         "," + CsvNumber(f.error) + "," + CsvNumber(f.lower) + "," + CsvNumber(f.upper);
}

Json RocFractionJson(const Fraction& f) {
  return Json{{"pass", f.pass},           {"total", f.total},
              {"value", Number(f.value)}, {"error", Number(f.error)},
              {"lo", Number(f.lower)},    {"hi", Number(f.upper)}};
}

Json PointJson(const RocPoint& p) {
  return Json{{"selection", p.selection.Describe()},
              {"family", p.selection.family},
              {"electron_rejection", RocFractionJson(p.electron_rejection)},
              {"hadron_efficiency", RocFractionJson(p.hadron_efficiency)}};
}

constexpr const char* kFractionColumns[] = {"pass", "total", "", "err", "lo", "hi"};

std::string FractionHeader(const std::string& name) {
  std::string s;
  for (const char* c : kFractionColumns) {
    s += "," + name + (*c ? "_" + std::string(c) : std::string());
  }
  return s;
}

std::string RocCsv(const RocResult& r) {
  std::string s = "energy_gev,family,selection" + FractionHeader("electron_rejection") +
                  FractionHeader("hadron_efficiency") + "\n";
  for (const RocEnergy& e : r.energies) {
    for (const RocPoint& p : e.points) {
      s += CsvNumber(e.energy_gev) + "," + p.selection.family + "," + p.selection.Describe() +
           "," + RocFractionCsv(p.electron_rejection) + "," +
           RocFractionCsv(p.hadron_efficiency) + "\n";
    }
  }
  return s;
}

std::string BestCsv(const RocResult& r) {
  std::string s = "energy_gev,rejection_target,found,selection,chosen_on" +
                  FractionHeader("electron_rejection") + FractionHeader("hadron_efficiency") +
                  FractionHeader("chosen_electron_rejection") +
                  FractionHeader("chosen_hadron_efficiency") + "\n";
  for (const RocBest& b : r.best) {
    s += CsvNumber(b.energy_gev) + "," + CsvNumber(b.rejection_target) + "," +
         (b.found ? "1," : "0,") + (b.found ? b.measured.selection.Describe() : "") + "," +
         (r.independent_tuning ? "tuning" : "measured") + "," +
         RocFractionCsv(b.measured.electron_rejection) + "," +
         RocFractionCsv(b.measured.hadron_efficiency) + "," +
         RocFractionCsv(b.chosen.electron_rejection) + "," +
         RocFractionCsv(b.chosen.hadron_efficiency) + "\n";
  }
  return s;
}

Json RocJson(const RocResult& r, const SeparationConfig& sep, const RocConfig& c) {
  Json j;
  j["format"] = "sdhcal-separation-roc";
  j["electron"] = sep.electron;
  j["hadron"] = sep.hadron;
  j["sample"] = c.sample_label;
  j["chosen_on"] = r.independent_tuning ? "tuning sample (--roc_tuning_features)"
                                        : "the measured sample itself";
  j["max_tracks"] = c.max_tracks;
  j["fraction_cuts"] = c.fraction_cuts;
  Json paper = Json::array();
  for (const SeparationReference& p : sep.paper) {
    paper.push_back({{"energy_gev", p.energy_gev},
                     {"electron_rejection", p.electron_rejection},
                     {"hadron_efficiency_min", p.hadron_efficiency}});
  }
  j["paper"] = paper;
  Json best = Json::array();
  for (const RocBest& b : r.best) {
    Json o{{"energy_gev", b.energy_gev}, {"rejection_target", b.rejection_target},
           {"found", b.found}};
    if (b.found) {
      o["measured"] = PointJson(b.measured);
      o["chosen"] = PointJson(b.chosen);
    }
    best.push_back(o);
  }
  j["best"] = best;
  Json energies = Json::array();
  for (const RocEnergy& e : r.energies) {
    energies.push_back({{"energy_gev", e.energy_gev},
                        {"electron_events", e.electrons},
                        {"hadron_events", e.hadrons},
                        {"selections", e.points.size()}});
  }
  j["energies"] = energies;
  AddProvenanceJson(j);
  return j;
}

// The upper envelope of a family's points: sorted by rejection, each point kept only if no
// point of higher or equal rejection has a higher efficiency.
std::vector<const RocPoint*> Frontier(const std::vector<RocPoint>& points,
                                      const std::string& family) {
  std::vector<const RocPoint*> f;
  for (const RocPoint& p : points) {
    if (p.selection.family == family &&
        p.electron_rejection.value >= kFigureMinRejection) {
      f.push_back(&p);
    }
  }
  std::sort(f.begin(), f.end(), [](const RocPoint* a, const RocPoint* b) {
    if (a->electron_rejection.value != b->electron_rejection.value) {
      return a->electron_rejection.value > b->electron_rejection.value;
    }
    return a->hadron_efficiency.value > b->hadron_efficiency.value;
  });
  std::vector<const RocPoint*> out;
  double best = -1;
  for (const RocPoint* p : f) {
    if (p->hadron_efficiency.value > best) {
      out.push_back(p);
      best = p->hadron_efficiency.value;
    }
  }
  return out;
}

void AddPoint(const RocPoint& p, plot::Graph* g) {
  g->x.push_back(p.electron_rejection.value);
  g->x_err.push_back(p.electron_rejection.error);
  g->y.push_back(p.hadron_efficiency.value);
  g->y_err.push_back(p.hadron_efficiency.error);
}

plot::Figure RocFigure(const RocEnergy& e, const RocResult& r, const SeparationConfig& sep,
                       const RocConfig& c) {
  const std::string on = c.sample_label.empty() ? "" : ", on " + c.sample_label;
  plot::Figure fig("e/\u03c0 ROC at " + EnergyLabel(e.energy_gev) + on, 680, 520);
  plot::Panel& p = fig.AddPanel();
  p.x = {ParticleLabel(sep.electron) + " rejection"};
  p.y = {ParticleLabel(sep.hadron) + " efficiency"};
  static const char* kFamilies[] = {"tracks", "shower_start", "n3_fraction",
                                    "tracks|shower_start", "tracks|n3_fraction",
                                    "tracks|shower_start|n3_fraction"};
  static const char* kLabels[] = {"\u2265 k HT tracks", "shower start \u2265 L",
                                  "n3/nhit \u2264 f", "\u2265 k tracks OR start \u2265 L",
                                  "\u2265 k tracks OR n3/nhit \u2264 f",
                                  "\u2265 1 track OR start \u2265 L OR n3/nhit \u2264 f"};
  static const char* kColors[] = {plot::kBlack, plot::kOrange, plot::kGray,
                                  plot::kBlue, plot::kGreen, plot::kVermillion};
  double lowest = 1;
  for (size_t i = 0; i < 6; ++i) {
    plot::Graph g;
    g.label = kLabels[i];
    g.color = kColors[i];
    g.marker = i == 0 ? plot::Marker::kSquare : plot::Marker::kCircle;
    g.marker_size = i == 0 ? 3.6 : 2.2;
    g.line = true;
    for (const RocPoint* q : Frontier(e.points, kFamilies[i])) {
      AddPoint(*q, &g);
      lowest = std::min(lowest, q->hadron_efficiency.value);
    }
    if (!g.x.empty()) p.graphs.push_back(g);
  }
  for (const SeparationReference& ref : sep.paper) {
    if (ref.energy_gev != e.energy_gev) continue;
    plot::Graph g;
    g.label = "paper \u00a73.3 (\u2265 1 track, beam data)";
    g.color = plot::kMagenta;
    g.marker = plot::Marker::kTriangle;
    g.marker_size = 5;
    g.x.push_back(ref.electron_rejection);
    g.y.push_back(ref.hadron_efficiency);
    lowest = std::min(lowest, ref.hadron_efficiency);
    p.graphs.push_back(g);
  }
  plot::Graph best;
  best.label = r.independent_tuning ? "best at each target (chosen on the tuning sample)"
                                    : "best at each target";
  best.color = plot::kRed;
  best.marker = plot::Marker::kDiamond;
  best.marker_size = 5;
  for (const RocBest& b : r.best) {
    if (b.energy_gev == e.energy_gev && b.found) AddPoint(b.measured, &best);
  }
  if (!best.x.empty()) p.graphs.push_back(best);
  p.x.min = kFigureMinRejection;
  p.x.max = 1.0;
  p.y.min = std::max(0.0, std::floor(lowest * 20 - 0.5) / 20);
  p.y.max = 1.0;
  p.legend = plot::LegendPosition::kBottomLeft;
  p.notes.push_back(std::to_string(e.electrons) + " " + ParticleLabel(sep.electron) + ", " +
                    std::to_string(e.hadrons) + " " + ParticleLabel(sep.hadron) +
                    "; each family's upper envelope, binomial errors");
  return fig;
}

std::string Percent(const Fraction& f) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.2f ± %.2f %% [%.2f, %.2f]", 100 * f.value, 100 * f.error,
                100 * f.lower, 100 * f.upper);
  return buf;
}

// roc.html: the best selections as a table, then the figures.
std::string RocHtml(const RocResult& r, const std::vector<plot::Figure>& figures,
                    const RocConfig& c) {
  std::string h = plot::HtmlPageStart(plot::HtmlPage("e/π ROC of the HT-track selection"));
  h += "<p>" + plot::EscapeXml(c.sample_label.empty() ? std::string("") : "On " + c.sample_label + ". ") +
       "Best selection per e− rejection target, chosen on " +
       (r.independent_tuning ? "the tuning sample" : "the same events") +
       ". Tables: <a href=\"roc.csv\">roc.csv</a>, <a href=\"roc_best.csv\">roc_best.csv</a>, "
       "<a href=\"roc.json\">roc.json</a>.</p>\n<table>\n<tr><th>E_beam [GeV]</th>"
       "<th>target</th><th>selection</th><th>e− rejection</th><th>π− efficiency"
       "</th></tr>\n";
  for (const RocBest& b : r.best) {
    h += "<tr><td>" + FormatDouble(b.energy_gev) + "</td><td>" + CsvNumber(b.rejection_target) +
         "</td><td>" +
         plot::EscapeXml(b.found ? b.measured.selection.Describe() : "none reaches it") +
         "</td><td>" + (b.found ? plot::EscapeXml(Percent(b.measured.electron_rejection)) : "") +
         "</td><td>" + (b.found ? plot::EscapeXml(Percent(b.measured.hadron_efficiency)) : "") +
         "</td></tr>\n";
  }
  h += "</table>\n<div class=\"figs\">\n";
  for (const plot::Figure& f : figures) h += "<div>" + f.ToSvg() + "</div>\n";
  h += "</div>\n" + plot::HtmlPageEnd();
  return h;
}

}  // namespace

void WriteRocReport(const RocResult& r, const SeparationConfig& separation,
                    const RocConfig& config, const std::string& output_dir) {
  namespace fs = std::filesystem;
  const auto at = [&](const std::string& name) { return (fs::path(output_dir) / name).string(); };
  WriteCsvTable(at("roc.csv"), RocCsv(r));
  WriteCsvTable(at("roc_best.csv"), BestCsv(r));
  WriteFileAtomically(at("roc.json"), RocJson(r, separation, config).dump(2) + "\n");
  std::vector<plot::Figure> figures;
  for (const RocEnergy& e : r.energies) {
    figures.push_back(RocFigure(e, r, separation, config));
    SaveFigure(figures.back(), at("roc_" + EnergyTag(e.energy_gev) + ".svg"));
  }
  WriteFileAtomically(at("roc.html"), RocHtml(r, figures, config));
}

std::string FormatRocBest(const RocResult& r) {
  std::string s = std::string("best selection per e- rejection target (chosen on ") +
                  (r.independent_tuning ? "the tuning sample" : "the same events") + "):\n";
  for (const RocBest& b : r.best) {
    char head[64];
    std::snprintf(head, sizeof head, "  %6s GeV, rejection >= %.3f: ",
                  FormatDouble(b.energy_gev).c_str(), b.rejection_target);
    s += head;
    if (!b.found) {
      s += "no scanned selection reaches it\n";
      continue;
    }
    s += b.measured.selection.Describe() + "  e- rejection " +
         Percent(b.measured.electron_rejection) + ", pi- efficiency " +
         Percent(b.measured.hadron_efficiency) + "\n";
  }
  return s;
}

}  // namespace sdhcal::report
