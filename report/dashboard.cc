#include "report/dashboard.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/atomic_file.h"
#include "io/input_error.h"
#include "plot/html_page.h"
#include "plot/plot.h"

namespace sdhcal::report {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

std::string Esc(const std::string& s) { return plot::EscapeXml(s); }

std::string ReadAll(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// nullopt-like: a null Json when the file is missing.
Json ReadJson(const fs::path& p) {
  if (!fs::is_regular_file(p)) return Json();
  try {
    return Json::parse(ReadAll(p));
  } catch (const Json::exception& e) {
    throw InputError(p.string() + ": not JSON (" + e.what() + ")");
  }
}

double Number(const Json& j, const char* key) {
  return j.is_object() && j.contains(key) && j[key].is_number() ? j[key].get<double>() : NAN;
}

std::string Fixed(double v, int digits) {
  if (!std::isfinite(v)) return "n/a";
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", digits, v);
  return b;
}

// "+1.23 ± 0.45" in per cent of a fraction.
std::string Percent(double v, double e, bool sign) {
  if (!std::isfinite(v)) return "n/a";
  char b[64];
  std::snprintf(b, sizeof b, sign ? "%+.2f" : "%.2f", 100 * v);
  return std::string(b) + (std::isfinite(e) ? " ± " + Fixed(100 * e, 2) : "");
}

// A path relative to the dashboard's folder, with '/' separators, for links.
std::string Rel(const fs::path& p, const fs::path& root) {
  return fs::relative(p, root).generic_string();
}

// The <title> of a page, or its path.
std::string PageTitle(const fs::path& page) {
  const std::string html = ReadAll(page);
  const size_t a = html.find("<title>"), b = html.find("</title>");
  if (a == std::string::npos || b == std::string::npos || b < a) return "";
  return html.substr(a + 7, b - a - 7);  // already escaped in the page
}

struct Files {
  std::vector<fs::path> pages, svgs_at_top, json_results, features;
};

// Every file the page points at, in a fixed (sorted) order.
Files Scan(const fs::path& root) {
  Files f;
  std::vector<fs::path> all;
  for (auto it = fs::recursive_directory_iterator(root); it != fs::recursive_directory_iterator();
       ++it) {
    const std::string name = it->path().filename().string();
    if (it->is_directory() && (name == "logs" || name == "shards" || name == "runs" ||
                               name == "hits" || name == "tracks")) {
      it.disable_recursion_pending();
      continue;
    }
    if (it->is_regular_file()) all.push_back(it->path());
  }
  std::sort(all.begin(), all.end());
  for (const fs::path& p : all) {
    const std::string rel = Rel(p, root), ext = p.extension().string();
    const std::string top = rel.substr(0, rel.find('/'));
    if (ext == ".html" && rel != "index.html") f.pages.push_back(p);
    if (ext == ".svg" && rel.find('/') == std::string::npos) f.svgs_at_top.push_back(p);
    if (ext == ".json" && (top == "constants" || top == "evaluate")) f.json_results.push_back(p);
    if (ext == ".csv" && top == "features") f.features.push_back(p);
  }
  return f;
}

std::string Thumb(const std::string& href, const std::string& caption) {
  return "<figure><a href=\"" + Esc(href) + "\"><img src=\"" + Esc(href) + "\" alt=\"" +
         Esc(caption) + "\"/></a><figcaption>" + Esc(caption) + "</figcaption></figure>\n";
}

// The headline table of report/summary.json: stat ⊕ syst where the report has it.
std::string Headline(const Json& s, bool* with_syst) {
  const Json& points = s["energies"];
  *with_syst = false;
  for (const Json& p : points) *with_syst = *with_syst || p.contains("total_error");
  const std::string err = *with_syst ? "stat ⊕ syst" : "stat only";
  std::string h =
      "<table class=\"headline\"><tr><th>E<sub>beam</sub> [GeV]</th><th>events</th>"
      "<th>linearity std [%]</th><th>linearity HT [%]</th><th>R/E std [%]</th>"
      "<th>R/E HT [%]</th><th>ΔR/R (HT − std) [%]</th></tr>\n";
  for (const Json& p : points) {
    const Json& tot = p.contains("total_error") ? p["total_error"] : Json();
    const auto e = [&](const char* total_key, double stat) {
      const double t = Number(tot, total_key);
      return std::isfinite(t) ? t : stat;
    };
    const Json& st = p["standard"];
    const Json& ht = p["ht"];
    h += "<tr><td>" + Fixed(Number(p, "energy_gev"), 0) + "</td><td>" +
         Fixed(Number(p, "events"), 0) + "</td><td>" +
         Percent(Number(p, "linearity_std"), e("linearity_std", Number(p, "linearity_std_err")),
                 true) +
         "</td><td>" +
         Percent(Number(p, "linearity_ht"), e("linearity_ht", Number(p, "linearity_ht_err")),
                 true) +
         "</td><td>" +
         Percent(Number(st, "relative"), e("rres_std", Number(st, "relative_error")), false) +
         "</td><td>" +
         Percent(Number(ht, "relative"), e("rres_ht", Number(ht, "relative_error")), false) +
         "</td><td>" + Percent(Number(p, "delta_r"), e("delta_r", Number(p, "delta_r_err")), true) +
         "</td></tr>\n";
  }
  h += "</table>\n<p class=\"small\">Errors: " + err +
       " (report/summary.json; linearity = (E<sub>reco</sub> − E<sub>beam</sub>)/E<sub>beam</sub>, "
       "R = σ of the second Gaussian fit).</p>\n";
  const Json& fit = s.contains("resolution_fit") ? s["resolution_fit"] : Json();
  if (fit.is_object()) {
    h += "<p>Resolution curve R/E = a/√E ⊕ b ⊕ c/E";
    for (const auto& [key, name] : {std::pair{"standard", "standard"}, {"ht", "HT"}}) {
      if (!fit.contains(key)) continue;
      const Json& f = fit[key];
      const bool ok = f.value("ok", false);
      h += std::string("; ") + name + ": " +
           (ok ? "a = " + Fixed(Number(f, "a"), 3) + " ± " + Fixed(Number(f, "a_error"), 3) +
                     ", b = " + Fixed(Number(f, "b"), 3) + " ± " +
                     Fixed(Number(f, "b_error"), 3) + ", c = " + Fixed(Number(f, "c"), 3) +
                     " ± " + Fixed(Number(f, "c_error"), 3) + " (χ²/ndf = " +
                     Fixed(Number(f, "chi2"), 2) + "/" + Fixed(Number(f, "ndf"), 0) + ")"
               : std::string("the fit failed"));
    }
    h += ".</p>\n";
  }
  return h;
}

std::string Selection(const Json& s) {
  std::string out = "<p>Energy report selection: ";
  if (s.contains("events")) {
    const Json& e = s["events"];
    out += Fixed(Number(e, "read"), 0) + " events read, " + Fixed(Number(e, "selected"), 0) +
           " selected, " + Fixed(Number(e, "evaluated"), 0) + " evaluated (the " +
           Esc(s.value("evaluation_half", std::string("?"))) + " half; the other half trains)";
  }
  if (s.contains("selection") && s["selection"].is_object()) {
    std::string cuts;
    for (const auto& [k, v] : s["selection"].items()) {
      if (v.is_string() && v.get<std::string>().empty()) continue;  // a cut not set
      cuts += (cuts.empty() ? "" : ", ") + k + " = " + (v.is_string() ? v.get<std::string>() : v.dump());
    }
    out += ". Cuts: " + Esc(cuts);
  }
  return out + ".</p>\n";
}

// One row per features file: run, particle, energy and events (data rows).
std::string RunList(const std::vector<fs::path>& files, const fs::path& root) {
  std::string h = "<table><tr><th>features file</th><th>run</th><th>particle</th>"
                  "<th>energy [GeV]</th><th>events</th></tr>\n";
  int64_t total = 0;
  for (const fs::path& p : files) {
    std::ifstream in(p);
    std::string line, header, first;
    int64_t rows = 0;
    while (std::getline(in, line)) {
      if (line.empty() || line[0] == '#') continue;
      if (header.empty()) {
        header = line;
      } else {
        if (first.empty()) first = line;
        ++rows;
      }
    }
    total += rows;
    // run, particle and energy_gev by the header's column names.
    std::map<std::string, std::string> v;
    std::stringstream hs(header), fs_(first);
    std::string name, value;
    while (std::getline(hs, name, ',')) {
      std::getline(fs_, value, ',');
      v[name] = value;
    }
    h += "<tr><td>" + Esc(Rel(p, root)) + "</td><td>" + Esc(v["run"]) + "</td><td>" +
         Esc(v["particle"]) + "</td><td>" + Esc(v["energy_gev"]) + "</td><td>" +
         std::to_string(rows) + "</td></tr>\n";
  }
  return h + "<tr><th>" + std::to_string(files.size()) + " files</th><th></th><th></th><th></th><th>" +
         std::to_string(total) + "</th></tr>\n</table>\n";
}

// The efficiency maps' summary.json, one row each.
std::string EfficiencyRows(const std::vector<fs::path>& summaries, const fs::path& root) {
  std::string h = "<table><tr><th>efficiency map</th><th>events</th><th>HT tracks used</th>"
                  "<th>layers</th><th>mean ε</th><th>RMS ε</th><th>mean μ</th><th></th></tr>\n";
  for (const fs::path& p : summaries) {
    const Json j = ReadJson(p);
    const std::string dir = Rel(p.parent_path(), root);
    h += "<tr><td><a href=\"" + Esc(dir) + "/index.html\">" + Esc(dir) + "</a></td><td>" +
         Fixed(Number(j, "events"), 0) + "</td><td>" + Fixed(Number(j, "tracks_used"), 0) +
         "</td><td>" + Fixed(Number(j, "layers_measured"), 0) + "</td><td>" +
         Fixed(Number(j, "mean_efficiency"), 4) + "</td><td>" +
         Fixed(Number(j, "rms_efficiency"), 4) + "</td><td>" +
         Fixed(Number(j, "mean_multiplicity"), 3) + "</td><td>" +
         Esc(j.value("nothing_measured", std::string())) + "</td></tr>\n";
  }
  return h + "</table>\n";
}

std::string ProvenanceRow(const std::string& what, const Json& p) {
  if (!p.is_object()) return "";
  std::string settings;
  if (p.contains("settings") && p["settings"].is_object()) {
    for (const auto& [k, v] : p["settings"].items()) {
      settings += (settings.empty() ? "--" : " --") + k + "=" +
                  (v.is_string() ? v.get<std::string>() : v.dump());
    }
  }
  return "<tr><td>" + Esc(what) + "</td><td>" + Esc(p.value("sdhcal_version", std::string())) +
         "</td><td><code>sdhcal " + Esc(p.value("command", std::string())) + "</code></td><td><code>" +
         Esc(settings) + "</code></td></tr>\n";
}

}  // namespace

void WriteDashboard(const std::string& output_dir, const DashboardConfig& config,
                    const Provenance& provenance) {
  const fs::path root(output_dir);
  if (!fs::is_directory(root)) {
    throw std::invalid_argument("dashboard: '" + output_dir + "' is not a folder");
  }
  const Files files = Scan(root);
  const Json report = ReadJson(root / "report" / "summary.json");

  plot::HtmlPage page(config.title);
  page.max_width_px = 1400;
  page.extra_css =
      ".thumbs{display:flex;flex-wrap:wrap;gap:10px}.thumbs figure{margin:0;border:1px solid "
      "#ddd;padding:4px;width:330px}\n.thumbs img{width:330px;height:auto;display:block}"
      ".thumbs figcaption{font-size:12px;color:#444}\n.headline td{white-space:nowrap}"
      "td:first-child,th:first-child{text-align:left}ul.links li{margin:.2em 0}";
  std::string html = plot::HtmlPageStart(page);
  if (!config.description.empty()) html += "<p>" + Esc(config.description) + "</p>\n";

  html += "<h2>Headline: energy linearity and resolution</h2>\n";
  if (report.is_object() && report.contains("energies")) {
    bool with_syst = false;
    html += Headline(report, &with_syst) + Selection(report);
  } else {
    html += "<p>No energy report in this folder (no report/summary.json).</p>\n";
  }

  // Thumbnails of the key figures that exist, in the order.
  std::vector<std::pair<std::string, std::string>> thumbs;
  const auto add = [&](const fs::path& p, const std::string& caption) {
    if (fs::is_regular_file(p)) thumbs.emplace_back(Rel(p, root), caption);
  };
  add(root / "report" / "linearity.svg", "Linearity, standard and HT (report/)");
  add(root / "report" / "resolution.svg", "Resolution R/E and ΔR/R (report/)");
  add(root / "report" / "delta_r.svg", "ΔR/R (report/)");
  std::vector<fs::path> effmaps;
  for (const fs::path& p : files.pages) {
    if (fs::is_regular_file(p.parent_path() / "efficiency_layers.svg") &&
        fs::is_regular_file(p.parent_path() / "summary.json") && p.filename() == "index.html") {
      effmaps.push_back(p.parent_path() / "summary.json");
    }
  }
  for (const fs::path& e : effmaps) {
    // An empty map (no layer measured, e.g. electrons) is in the table below, not a figure.
    if (!(Number(ReadJson(e), "layers_measured") > 0)) continue;
    add(e.parent_path() / "efficiency_layers.svg",
        "Efficiency per layer (" + Rel(e.parent_path(), root) + "/)");
  }
  add(root / "separation" / "track_counts.svg", "e/π: HT tracks per event (separation/)");
  add(root / "separation" / "selection.svg", "e/π: selection (separation/)");
  for (const fs::path& p : files.pages) {
    if (PageTitle(p) == "Hit-level comparison" && fs::is_regular_file(p.parent_path() / "nhit.svg")) {
      add(p.parent_path() / "nhit.svg",
          "Fidelity at hit level: Nhit by sample (" + Rel(p.parent_path(), root) + "/)");
    }
  }
  add(root / "compare" / "means_ntracks.svg", "Track observables by sample (compare/)");
  if (!thumbs.empty()) {
    html += "<h2>Key figures</h2>\n<div class=\"thumbs\">\n";
    for (const auto& [href, caption] : thumbs) html += Thumb(href, caption);
    html += "</div>\n";
  }
  if (!effmaps.empty()) {
    html += "<h2>Efficiency maps</h2>\n" + EfficiencyRows(effmaps, root);
  }

  html += "<h2>Runs</h2>\n";
  html += files.features.empty() ? "<p>No features files (features/).</p>\n"
                                  : RunList(files.features, root);

  html += "<h2>Software and settings</h2>\n<table><tr><th>output</th><th>version</th>"
          "<th>command</th><th>settings</th></tr>\n";
  if (report.is_object() && report.contains("provenance")) {
    html += ProvenanceRow("energy report", report["provenance"]);
  }
  for (const fs::path& e : effmaps) {
    const Json j = ReadJson(e);
    if (j.contains("provenance")) html += ProvenanceRow(Rel(e.parent_path(), root), j["provenance"]);
  }
  html += "</table>\n";

  html += "<h2>Every page</h2>\n<ul class=\"links\">\n";
  for (const fs::path& p : files.pages) {
    const std::string rel = Rel(p, root);
    const std::string title = PageTitle(p);
    html += "<li><a href=\"" + Esc(rel) + "\">" + Esc(rel) + "</a>" +
            (title.empty() ? "" : " — " + title) + "</li>\n";
  }
  for (const fs::path& p : files.svgs_at_top) {
    html += "<li><a href=\"" + Esc(Rel(p, root)) + "\">" + Esc(Rel(p, root)) + "</a> — figure</li>\n";
  }
  html += "</ul>\n";
  if (!files.json_results.empty()) {
    html += "<h2>Results as JSON</h2>\n<ul class=\"links\">\n";
    for (const fs::path& p : files.json_results) {
      html += "<li><a href=\"" + Esc(Rel(p, root)) + "\">" + Esc(Rel(p, root)) + "</a></li>\n";
    }
    html += "</ul>\n";
  }
  html += plot::HtmlPageEnd(provenance);
  WriteFileAtomically((root / "index.html").string(), html);
}

}  // namespace sdhcal::report
