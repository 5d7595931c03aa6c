// `sdhcal demo`: the whole chain on simulated runs. It runs the same sub-commands a user
// would, prints each command line so the chain can be repeated by hand, and writes an index
// page linking the energy report, the efficiency maps and the other outputs.
#include <gflags/gflags.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "core/event.h"
#include "io/atomic_file.h"
#include "tools/command.h"
#include "tools/common_flags.h"

namespace sdhcal::tools {
namespace {

using FlagList = std::vector<std::pair<std::string, std::string>>;

// Runs sub-command `name` with `flags` set on top of the current flags (restored after).
void RunStep(const std::string& name, const FlagList& flags) {
  const Command* command = FindCommand(name);
  if (!command) throw std::logic_error("demo: no sub-command '" + name + "'");
  std::string line = "sdhcal " + name;
  for (const auto& [flag, value] : flags) line += " --" + flag + "=" + value;
  std::printf("\n$ %s\n", line.c_str());
  std::fflush(stdout);
  gflags::FlagSaver saver;
  for (const auto& [flag, value] : flags) {
    if (gflags::SetCommandLineOption(flag.c_str(), value.c_str()).empty()) {
      throw std::logic_error("demo: cannot set --" + flag + "=" + value);
    }
  }
  const int rc = command->run();
  std::fflush(stdout);
  if (rc != 0) throw std::runtime_error("demo: step failed: " + line);
}

// The headline table from the report's summary.csv: linearity and resolution per energy.
void PrintHeadline(const std::string& summary_csv) {
  std::ifstream in(summary_csv);
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> names = SplitList(line);
  auto column = [&](const char* name) {
    for (size_t c = 0; c < names.size(); ++c) {
      if (names[c] == name) return c;
    }
    throw std::runtime_error(summary_csv + ": no column " + name);
  };
  const size_t e = column("energy_gev"), ls = column("linearity_std"), lh = column("linearity_ht"),
               rs = column("rres_std"), rse = column("rres_std_err"), rh = column("rres_ht"),
               rhe = column("rres_ht_err"), dr = column("delta_rres"), dre = column("delta_rres_err");
  std::printf("\nHeadline (evaluation half):\n  E_beam  linearity std / HT      R/E std [%%]      "
              "R/E HT [%%]     Δ(R/E)/(R/E) [%%]\n");
  while (std::getline(in, line)) {
    const std::vector<std::string> v = SplitList(line);
    auto num = [&](size_t c) { return 100 * std::stod(v.at(c)); };
    std::printf("  %4s GeV  %+6.2f %% / %+6.2f %%   %5.2f +- %4.2f   %5.2f +- %4.2f   %+6.2f +- %5.2f\n",
                v.at(e).c_str(), num(ls), num(lh), num(rs), num(rse), num(rh), num(rhe), num(dr),
                num(dre));
  }
}

bool Has(const std::string& name) { return FindCommand(name) != nullptr; }

std::string Join(const std::vector<std::string>& items, const std::string& sep = ",") {
  std::string out;
  for (const std::string& s : items) out += (out.empty() ? "" : sep) + s;
  return out;
}

int RunDemo() {
  namespace fs = std::filesystem;
  const std::string dir = FLAGS_output_dir.empty() ? "demo-output" : FLAGS_output_dir;
  const bool events_given = !gflags::GetCommandLineFlagInfoOrDie("events").is_default;
  const int64_t events = events_given ? FLAGS_events : 4000;
  if (events < 10) throw std::invalid_argument("--events must be at least 10");
  const int64_t small = std::max<int64_t>(10, events / 4);  // side samples
  const std::string threads = std::to_string(FLAGS_threads);
  const uint64_t seed = FLAGS_seed;
  for (const char* sub : {"runs", "features", "tracks", "constants"}) {
    fs::create_directories(fs::path(dir) / sub);
  }
  const auto t0 = std::chrono::steady_clock::now();
  const auto at = [&](const std::string& rel) { return (fs::path(dir) / rel).string(); };

  // One simulated run plus its reconstruction; returns the run's name.
  int run_number = 100;
  std::vector<std::string> pion_features, all_features;
  auto simulate_and_reconstruct = [&](const std::string& particle, int energy,
                                      const std::string& tag, int64_t n, FlagList extra) {
    const std::string name = particle + "_" + std::to_string(energy) + "gev" + tag;
    FlagList flags = {{"particle", particle},
                      {"energy", std::to_string(energy)},
                      {"events", std::to_string(n)},
                      {"seed", std::to_string(seed + run_number)},
                      {"run", std::to_string(run_number)},
                      {"output", at("runs/" + name + ".h5")},
                      {"threads", threads}};
    flags.insert(flags.end(), extra.begin(), extra.end());
    ++run_number;
    RunStep("simulate", flags);
    RunStep("reco", {{"input", at("runs/" + name + ".h5")},
                     {"features", at("features/" + name + ".csv")},
                     {"tracks", at("tracks/" + name + ".csv")},
                     {"threads", threads}});
    all_features.push_back(at("features/" + name + ".csv"));
    return name;
  };

  // 1. Pion runs at 10 … 80 GeV: the calibration sample (paper §3.2).
  for (int e = 10; e <= 80; e += 10) {
    simulate_and_reconstruct("pi-", e, "", events, {});
    pion_features.push_back(all_features.back());
  }
  // 2. Electrons and muons: e/π separation (paper §3.3) and the muon cross-check.
  std::vector<std::string> separation_features;
  for (int e : {10, 30, 50}) {
    simulate_and_reconstruct("e-", e, "", small, {});
    separation_features.push_back(all_features.back());
    separation_features.push_back(at("features/pi-_" + std::to_string(e) + "gev.csv"));
  }
  // 3. Efficiency maps: layers simulated at 0.80, 0.90 and 0.70 and one dead ASIC, seen
  //    with beam muons and with the tracks inside 40 GeV pion showers (paper §3.1).
  const FlagList faulty = {{"layer_efficiency", "10:0.80,20:0.90,30:0.70"},
                           {"dead_asics", "15:78"}};
  const std::string mu_eff = simulate_and_reconstruct("mu-", 40, "_faulty", small, faulty);
  const std::string pi_eff = simulate_and_reconstruct("pi-", 40, "_faulty", events, faulty);
  RunStep("effmap", {{"input", at("runs/" + mu_eff + ".h5")},
                     {"output_dir", at("effmap_muons")},
                     {"dead_asics", "15:78"},
                     {"threads", threads}});
  RunStep("effmap", {{"input", at("runs/" + pi_eff + ".h5")},
                     {"output_dir", at("effmap_pions")},
                     {"dead_asics", "15:78"},
                     {"threads", threads}});
  // 4. A second cascade model, compared with the baseline as the paper compares Geant4
  //    physics lists (paper §4).
  if (Has("compare")) {
    for (int e : {10, 30, 50, 80}) {
      simulate_and_reconstruct("pi-", e, "_high_multiplicity", small,
                               {{"model", "high_multiplicity"}});
    }
  }
  // 5. Calibration of both energy models on the even events, report on the odd ones. The
  //    Cauchy loss fits the core of the E_reco distributions, which is what the two-step
  //    Gaussian reads; the plain χ² of SPEC §5 (--loss=none) centres their means instead.
  //    Either way the fit is a regression of E_beam on the hit counts and bends the ends of
  //    the energy range by ±3 %; the cubic linearity correction fitted to the training peaks
  //    undoes that. report_uncorrected/ shows the models without it (docs/CALIBRATION.md).
  for (const char* method : {"standard", "ht"}) {
    RunStep("calibrate", {{"features", Join(pion_features)},
                          {"method", method},
                          {"loss", "cauchy"},
                          {"linearity_degree", "3"},
                          {"output", at(std::string("constants/") + method + ".json")}});
  }
  for (const bool corrected : {false, true}) {
    RunStep("report", {{"features", Join(pion_features)},
                       {"standard", at("constants/standard.json")},
                       {"ht", at("constants/ht.json")},
                       {"linearity_correction", corrected ? "true" : "false"},
                       {"output_dir", at(corrected ? "report" : "report_uncorrected")},
                       {"threads", threads}});
  }
  if (Has("separation")) {
    RunStep("separation",
            {{"features", Join(separation_features)}, {"output_dir", at("separation")}});
  }
  if (Has("compare")) {
    // One LABEL=FEATURES:TRACKS item per model and energy.
    std::vector<std::string> samples;
    for (const std::string tag : {"", "_high_multiplicity"}) {
      for (int e : {10, 30, 50, 80}) {
        const std::string n = "pi-_" + std::to_string(e) + "gev" + tag;
        samples.push_back((tag.empty() ? "baseline" : "high_multiplicity") + std::string("=") +
                          at("features/" + n + ".csv") + ":" + at("tracks/" + n + ".csv"));
      }
    }
    RunStep("compare", {{"samples", Join(samples)}, {"output_dir", at("compare")}});
  }

  if (Has("display")) {
    RunStep("display", {{"input", at("runs/pi-_30gev.h5")}, {"output", at("event_display.svg")}});
  }

  // The front page.
  std::string html =
      "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>sdhcal demo</title>"
      "<style>body{font-family:sans-serif;margin:2em;max-width:900px}li{margin:.4em 0}"
      "</style></head><body>\n<h1>sdhcal demo</h1>\n<p>Simulated SDHCAL runs (" +
      std::to_string(events) +
      " events per pion energy), reconstructed with the Hough transform and calibrated with "
      "Ceres.</p>\n<ul>\n<li><a href=\"report/index.html\">Energy calibration: linearity and "
      "resolution of the standard and HT-weighted estimates</a> (<a "
      "href=\"report_uncorrected/index.html\">without the linearity correction</a>)</li>\n<li><a "
      "href=\"effmap_muons/index.html\">Layer efficiency and multiplicity from beam muons</a>"
      "</li>\n<li><a href=\"effmap_pions/index.html\">… from the tracks inside 40 GeV pion "
      "showers</a></li>\n";
  if (Has("separation")) {
    html += "<li><a href=\"separation/index.html\">Electron/pion separation with HT tracks</a>"
            "</li>\n";
  }
  if (Has("compare")) {
    html += "<li><a href=\"compare/index.html\">Track observables: baseline vs "
            "high-multiplicity cascade model</a></li>\n";
  }
  if (Has("display")) {
    html += "<li><a href=\"event_display.svg\">Event display of a 30 GeV pion shower with its "
            "HT tracks</a></li>\n";
  }
  html += "</ul>\n<p>Inputs and intermediate files: runs/ (hits), features/, tracks/, "
          "constants/.</p>\n</body></html>\n";
  WriteFileAtomically(at("index.html"), html);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  PrintHeadline(at("report/summary.csv"));
  std::printf("\nsdhcal demo: done in %.0f s. Open %s/index.html (energy report: "
              "%s/report/index.html)\n",
              seconds, dir.c_str(), dir.c_str());
  return 0;
}

}  // namespace

SDHCAL_REGISTER_COMMAND(Command{
    .name = "demo",
    .summary = "the whole chain on simulated runs: simulate, reconstruct, calibrate, report",
    .usage = "sdhcal demo [--output_dir=DIR] [--events=N] [--seed=S] [--threads=N]",
    .flags = {"output_dir", "events", "seed", "threads"},
    .run = RunDemo,
    .order = 5,
});

}  // namespace sdhcal::tools
