#include "report/efficiency_report.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include <nlohmann/json.hpp>

#include "analysis/compare_stats.h"
#include "io/atomic_file.h"
#include "io/provenance_csv.h"
#include "io/provenance_json.h"
#include "plot/html_page.h"
#include "plot/plot.h"
#include "report/efficiency_counts.h"
#include "report/efficiency_report_maps.h"
#include "report/figure_file.h"

namespace sdhcal {
namespace {

// CSV/JSON number: shortest round-trip text, "nan" for missing values.
std::string Num(double v) { return std::isfinite(v) ? FormatDouble(v) : "nan"; }
nlohmann::ordered_json JsonNum(double v) {
  return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
}

std::string Fixed(double v, int digits) {
  if (!std::isfinite(v)) return "n/a";
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(digits);
  s << v;
  return s.str();
}

// The 68 % Wilson interval of a cell's ε (analysis/compare_stats.h): never outside [0, 1],
// and not empty at ε = 0 or 1, where the binomial error vanishes.
report::Fraction Interval(const EfficiencyCell& c) {
  return report::BinomialFraction(c.efficient, c.tracks);
}

// What the counts were measured on, for titles: "on run.h5", "on a.h5, b.h5 and 3 more"
// (one name only when two would make a title wider than its figure).
std::string Source(const EfficiencyRunInfo& info) {
  std::string s;
  size_t shown = std::min<size_t>(2, info.inputs.size());
  const auto name = [&](size_t n) { return std::filesystem::path(info.inputs[n]).filename().string(); };
  if (shown == 2 && name(0).size() + name(1).size() > 40) shown = 1;
  for (size_t n = 0; n < shown; ++n) s += (n ? ", " : "") + name(n);
  if (info.inputs.size() > shown) s += " and " + std::to_string(info.inputs.size() - shown) + " more";
  return s.empty() ? "" : "on " + s;
}

void WriteLayersCsv(const EfficiencyMap& map, const Provenance& provenance,
                    const std::string& path) {
  std::string out = ProvenanceCsvComment(provenance) +
                    "layer,tracks,efficiency,efficiency_err,efficiency_lo,efficiency_hi,"
                    "multiplicity,multiplicity_err,dead,masked,asic_tracks,dead_crossings\n";
  const Geometry& g = map.geometry();
  for (int k = 0; k < g.n_layers; ++k) {
    const EfficiencyCell& c = map.layer(k);
    const report::Fraction f = Interval(c);
    int64_t asic_tracks = 0;
    for (int a = 0; a < g.AsicsPerLayer(); ++a) asic_tracks += map.asic(k, a).tracks;
    out += std::to_string(k) + "," + std::to_string(c.tracks) + "," + Num(c.Efficiency()) + "," +
           Num(c.EfficiencyError()) + "," + Num(f.lower) + "," + Num(f.upper) + "," +
           Num(c.Multiplicity()) + "," + Num(c.MultiplicityError()) + "," +
           (map.IsDeadLayer(k) ? "1" : "0") + "," + (map.IsMasked(c) ? "1" : "0") + "," +
           std::to_string(asic_tracks) + "," + std::to_string(c.dead_crossings) + "\n";
  }
  WriteFileAtomically(path, out);
}

void WriteAsicsCsv(const EfficiencyMap& map, const Provenance& provenance,
                   const std::string& path) {
  std::string out = ProvenanceCsvComment(provenance) +
                    "layer,asic,tracks,efficiency,efficiency_err,efficiency_lo,efficiency_hi,"
                    "multiplicity,dead,masked,dead_crossings\n";
  const Geometry& g = map.geometry();
  for (int k = 0; k < g.n_layers; ++k) {
    for (int a = 0; a < g.AsicsPerLayer(); ++a) {
      const EfficiencyCell& c = map.asic(k, a);
      const report::Fraction f = Interval(c);
      out += std::to_string(k) + "," + std::to_string(a) + "," + std::to_string(c.tracks) + "," +
             Num(c.Efficiency()) + "," + Num(c.EfficiencyError()) + "," + Num(f.lower) + "," +
             Num(f.upper) + "," + Num(c.Multiplicity()) + "," +
             (map.IsDeadAsic(k, a) || map.IsDeadLayer(k) ? "1" : "0") + "," +
             (map.IsMasked(c) ? "1" : "0") + "," + std::to_string(c.dead_crossings) + "\n";
    }
  }
  WriteFileAtomically(path, out);
}

void WriteSummaryJson(const EfficiencyMap& map, const EfficiencySummary& s,
                      const EfficiencyRunInfo& info, const std::string& path) {
  nlohmann::ordered_json j;
  j["inputs"] = info.inputs;
  j["events"] = info.events;
  if (info.out_of_geometry_drop) j["out_of_geometry_dropped"] = info.out_of_geometry_dropped;
  j["tracks_found"] = map.totals().tracks_found;
  j["tracks_used"] = map.tracks_used();
  j["layers_measured"] = s.layers;
  j["mean_efficiency"] = JsonNum(s.mean_efficiency);
  j["rms_efficiency"] = JsonNum(s.rms_efficiency);
  j["mean_multiplicity"] = JsonNum(s.mean_multiplicity);
  j["rms_multiplicity"] = JsonNum(s.rms_multiplicity);
  const std::string why = WhyNothingMeasured(map, info);
  if (!why.empty()) j["nothing_measured"] = why;
  j["crossings_not_counted"] = {{"busy", map.vetoed_busy()},
                                {"edge", map.vetoed_edge()},
                                {"dead", map.vetoed_dead()},
                                {"short", map.totals().vetoed_short}};
  const EfficiencyConfig& c = map.config();
  j["config"] = {{"search_radius_cm", c.search_radius_cm},
                 {"edge_margin_cm", c.edge_margin_cm},
                 {"busy_radius_cm", c.busy_radius_cm},
                 {"busy_max_hits", c.busy_max_hits},
                 {"min_layers_each_side", c.min_layers_each_side},
                 {"min_tracks", c.min_tracks},
                 {"dead_layers", c.dead_layers},
                 {"dead_asics", c.dead_asics}};
  AddProvenanceJson(j, info.provenance);
  WriteFileAtomically(path, j.dump(2) + "\n");
}

// A vertical error bar from lo to hi at x, drawn as a curve: plot::Graph has symmetric
// errors only, and the Wilson interval is not symmetric near ε = 1.
plot::Curve ErrorBar(double x, double lo, double hi, const std::string& color) {
  plot::Curve bar;
  bar.x = {x, x};
  bar.y = {lo, hi};
  bar.color = color;
  bar.width = 1.2;
  return bar;
}

// ε (with its 68 % Wilson interval) or μ per layer, measured layers and masked ones apart,
// the fig. 4 average as a labelled line. ε runs on a fixed 0–1 axis.
plot::Figure LayerFigure(const EfficiencyMap& map, const EfficiencySummary& s,
                         const EfficiencyRunInfo& info, bool efficiency) {
  const std::string title = std::string(efficiency ? "Efficiency" : "Pad multiplicity") +
                            " per layer " + Source(info);
  plot::Figure fig(title, 720, 420);
  plot::Panel& p = fig.AddPanel();
  const int n_layers = map.geometry().n_layers;
  p.x = {"layer", -0.5, n_layers - 0.5};
  p.y = efficiency ? plot::Axis{"efficiency ε", 0.0, 1.0} : plot::Axis{"multiplicity μ [pads]"};
  if (!efficiency) {
    double top = 0;
    for (int k = 0; k < n_layers; ++k) {
      const double m = map.layer(k).Multiplicity();
      if (std::isfinite(m)) top = std::max(top, m + 3 * std::max(0.0, map.layer(k).MultiplicityError()));
    }
    p.y.min = 0;
    p.y.max = top > 0 ? 1.25 * top : 3.0;
  }
  plot::Graph measured, masked;
  measured.color = plot::kBlue;
  measured.label = efficiency ? "ε, 68 % Wilson interval" : "μ ± standard error";
  masked.color = plot::kGray;
  masked.marker = plot::Marker::kTriangle;
  masked.label = "masked: < " + std::to_string(map.config().min_tracks) + " tracks";
  for (int k = 0; k < n_layers; ++k) {
    const EfficiencyCell& c = map.layer(k);
    const double v = efficiency ? c.Efficiency() : c.Multiplicity();
    if (!std::isfinite(v) || map.IsDeadLayer(k)) continue;
    plot::Graph& g = map.IsMasked(c) ? masked : measured;
    g.x.push_back(k);
    g.y.push_back(v);
    if (efficiency) {
      const report::Fraction f = Interval(c);
      p.curves.push_back(ErrorBar(k, f.lower, f.upper, g.color));
    } else {
      const double e = c.MultiplicityError();
      g.y_err.push_back(std::isfinite(e) ? e : 0.0);
    }
  }
  p.graphs.push_back(measured);
  if (!masked.x.empty()) p.graphs.push_back(masked);
  const double mean = efficiency ? s.mean_efficiency : s.mean_multiplicity;
  const double rms = efficiency ? s.rms_efficiency : s.rms_multiplicity;
  if (std::isfinite(mean)) {
    plot::Curve line;
    line.x = {-0.5, n_layers - 0.5};
    line.y = {mean, mean};
    line.color = plot::kGray;
    line.dashed = true;
    line.width = 1.2;
    line.label = (efficiency ? "mean ε = " + Fixed(mean, 4) + ", RMS " + Fixed(rms, 4)
                             : "mean μ = " + Fixed(mean, 3) + ", RMS " + Fixed(rms, 3)) +
                 " (" + std::to_string(s.layers) + " layers)";
    p.curves.push_back(line);
  }
  p.legend = plot::LegendPosition::kBottomRight;
  return fig;
}

std::string LayerName(int k) { return std::string(k < 10 ? "0" : "") + std::to_string(k); }

// The per-layer table of the page: counts, ε with its interval, μ, and the check that the
// layer's crossings are all in its ASICs.
std::string LayerTable(const EfficiencyMap& map) {
  const Geometry& g = map.geometry();
  std::string html =
      "<table><tr><th>layer</th><th>tracks</th><th>ε</th><th>68 % interval</th><th>μ</th>"
      "<th>±</th><th>Σ ASIC tracks</th><th>on dead ASICs</th><th></th></tr>\n";
  for (int k = 0; k < g.n_layers; ++k) {
    const EfficiencyCell& c = map.layer(k);
    const report::Fraction f = Interval(c);
    int64_t asic_tracks = 0;
    for (int a = 0; a < g.AsicsPerLayer(); ++a) asic_tracks += map.asic(k, a).tracks;
    const std::string flag = map.IsDeadLayer(k) ? "dead layer (excluded)"
                             : c.tracks == 0    ? "not measured"
                             : map.IsMasked(c)  ? "masked (&lt; " +
                                                     std::to_string(map.config().min_tracks) +
                                                     " tracks)"
                                                : "";
    html += "<tr><td><a href=\"asics/layer_" + LayerName(k) + ".svg\">" + std::to_string(k) +
            "</a></td><td>" + std::to_string(c.tracks) + "</td><td>" + Fixed(c.Efficiency(), 4) +
            "</td><td>" +
            (std::isfinite(f.lower) ? Fixed(f.lower, 4) + " – " + Fixed(f.upper, 4) : "n/a") +
            "</td><td>" + Fixed(c.Multiplicity(), 3) + "</td><td>" +
            Fixed(c.MultiplicityError(), 3) + "</td><td>" + std::to_string(asic_tracks) +
            "</td><td>" + std::to_string(c.dead_crossings) + "</td><td>" + flag +
            "</td></tr>\n";
  }
  return html + "</table>\n";
}

std::string AsicMapTitle(const EfficiencyMap& map, int k) {
  const EfficiencyCell& c = map.layer(k);
  std::string t = "Layer " + std::to_string(k) + ": ε per ASIC, " + std::to_string(c.tracks) +
                  " tracks";
  if (c.dead_crossings > 0) t += " (+" + std::to_string(c.dead_crossings) + " on dead)";
  return t;
}

}  // namespace

std::string WhyNothingMeasured(const EfficiencyMap& map, const EfficiencyRunInfo& info) {
  const uint64_t events = info.events;
  const EfficiencyTotals& t = map.totals();
  const EfficiencyConfig& c = map.config();
  if (Summarize(map).layers > 0) return "";
  if (events == 0) return "no event was read, so no track was measured";
  if (t.tracks_found == 0) {
    const std::string layers =
        info.max_layers_fired < 0
            ? ""
            : "; no event has hits in more than " + std::to_string(info.max_layers_fired) +
                  " layers";
    return "no HT track was found in the " + std::to_string(events) +
           " events (a track needs at least 7 aligned isolated clusters, in 7 layers" + layers +
           ")";
  }
  if (t.tracks_used == 0) {
    return "none of the " + std::to_string(t.tracks_found) +
           " HT tracks passed the quality cut (χ²/ndf < 1 in both views, paper §3.1), "
           "so no track was used";
  }
  int64_t counted = 0;
  for (int k = 0; k < map.geometry().n_layers; ++k) counted += map.layer(k).tracks;
  if (counted == 0) {
    return std::to_string(t.tracks_used) +
           " high-quality tracks passed, but none of their layer crossings could be counted: " +
           std::to_string(t.vetoed_short) + " in layers without track clusters in " +
           std::to_string(c.min_layers_each_side) + " layers on both sides (" +
           "--eff_min_layers_each_side), " + std::to_string(t.vetoed_edge) +
           " near the edge, " + std::to_string(t.vetoed_busy) + " busy, " +
           std::to_string(t.vetoed_dead) + " on dead layers or ASICs";
  }
  return std::to_string(counted) + " crossings were counted, but no layer has " +
         std::to_string(c.min_tracks) + " of them (--eff_min_tracks): every layer is masked";
}

void WriteEfficiencyReport(const EfficiencyMap& map, const EfficiencyRunInfo& info,
                           const std::string& output_dir) {
  namespace fs = std::filesystem;
  fs::create_directories(fs::path(output_dir) / "asics");
  const auto at = [&](const std::string& name) { return (fs::path(output_dir) / name).string(); };
  const EfficiencySummary s = Summarize(map);
  WriteEfficiencyCounts(map, info, at("counts.csv"));
  WriteLayersCsv(map, info.provenance, at("layers.csv"));
  WriteAsicsCsv(map, info.provenance, at("asics.csv"));
  WriteSummaryJson(map, s, info, at("summary.json"));
  const plot::Figure eff = LayerFigure(map, s, info, true);
  const plot::Figure mult = LayerFigure(map, s, info, false);
  report::SaveFigure(eff, at("efficiency_layers.svg"), info.provenance);
  report::SaveFigure(mult, at("multiplicity_layers.svg"), info.provenance);
  std::string overview;
  for (int k = 0; k < map.geometry().n_layers; ++k) {
    const std::string name = "asics/layer_" + LayerName(k) + ".svg";
    report::AsicMapStyle big;
    big.title = AsicMapTitle(map, k);
    WriteFileAtomically(at(name),
                        report::SvgWithProvenance(report::AsicMapSvg(map, k, big), info.provenance));
    report::AsicMapStyle small;
    small.cell_px = 12;
    small.counts = small.legend = small.axis_titles = false;
    small.title = "layer " + std::to_string(k);
    overview += "<a href=\"" + name + "\">" + report::AsicMapSvg(map, k, small) + "</a>";
  }
  const std::string why = WhyNothingMeasured(map, info);
  plot::HtmlPage page("SDHCAL layer efficiency");
  page.heading = "Layer efficiency and pad multiplicity from HT tracks";
  page.max_width_px = 1400;
  page.extra_css =
      ".maps{display:flex;flex-wrap:wrap;align-items:flex-start}"
      ".maps a{text-decoration:none;line-height:0;margin:2px}\n"
      ".warn{border:2px solid #d55e00;padding:.5em;font-weight:bold}";
  const std::string source = Source(info);
  std::string html =
      plot::HtmlPageStart(page) + (why.empty() ? "" : "<p class=\"warn\">Nothing measured: " +
                                                           plot::EscapeXml(why) + ".</p>\n") +
      "<p>Measured " + plot::EscapeXml(source) + ": " + std::to_string(info.events) +
      " events, " + std::to_string(map.totals().tracks_found) + " HT tracks, " +
      std::to_string(map.tracks_used()) +
      " of high quality (χ²/ndf &lt; 1 in both views). Mean ε = " + Fixed(s.mean_efficiency, 4) +
      " (RMS " + Fixed(s.rms_efficiency, 4) + "), mean μ = " + Fixed(s.mean_multiplicity, 3) +
      " (RMS " + Fixed(s.rms_multiplicity, 3) + ") over " + std::to_string(s.layers) +
      " layers with at least " + std::to_string(map.config().min_tracks) +
      " tracks. Intervals are the 68 % Wilson score intervals of the binomial ε. Tables: <a "
      "href=\"layers.csv\">layers.csv</a>, <a href=\"asics.csv\">asics.csv</a>, <a "
      "href=\"summary.json\">summary.json</a>, <a href=\"counts.csv\">counts.csv</a> (the "
      "counts behind the ratios, for sdhcal merge).</p>\n" +
      eff.ToSvg() + "\n" + mult.ToSvg() +
      "\n<h2>ASIC efficiency maps</h2>\n<p>Each layer crossing counts for the ASIC that holds "
      "its intercept, so a layer's ASIC tracks add up to its own (the table's Σ column); "
      "crossings on dead ASICs are counted apart. Colour: ε on a 0–1 scale; hatched grey: "
      "fewer than " + std::to_string(map.config().min_tracks) +
      " tracks (masked, ratio not shown); white: no track; black with a cross: dead "
      "(excluded). Click a layer for its map with the number of tracks of every ASIC.</p>\n"
      "<div class=\"maps\">" + report::AsicMapLegendSvg(map.config().min_tracks) + overview +
      "</div>\n<h2>Per layer</h2>\n" + LayerTable(map) + plot::HtmlPageEnd(info.provenance);
  WriteFileAtomically(at("index.html"), html);
}

}  // namespace sdhcal
