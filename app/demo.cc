// `sdhcal demo`'s run: the whole chain on simulated runs. It calls each step's entry point
// (app/steps.h), prints the equivalent command line first, rendered from the step's options
// struct (app/command_line.h), so that the chain can be repeated by hand, and writes the
// dashboard (report/dashboard.h): headline, key figures, runs, settings, every page.
#include "app/demo.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "app/command_line.h"
#include "app/progress.h"
#include "app/steps.h"
#include "core/event.h"
#include "io/atomic_file.h"
#include "report/dashboard.h"
#include "report/hit_comparison_report.h"
#include "core/config_text.h"

namespace sdhcal::app {
namespace {

// Prints the command line equivalent to the step about to run (app/command_line.h), with the
// binary spelled as it was invoked (build/sdhcal), so that the line runs as printed.
void Announce(const std::string& binary, const std::string& command, const FlagList& flags) {
  std::printf("\n$ %s\n", CommandLine(binary, command, flags).c_str());
  std::fflush(stdout);
}

std::string Join(const std::vector<std::string>& items, const std::string& sep = ",") {
  std::string out;
  for (const std::string& s : items) out += (out.empty() ? "" : sep) + s;
  return out;
}

// The headline table from the report's result: linearity and resolution per energy.
void PrintHeadline(const report::EnergyReport& r) {
  std::printf("\nHeadline (evaluation half):\n  E_beam  linearity std / HT      R/E std [%%]      "
              "R/E HT [%%]     Δ(R/E)/(R/E) [%%]\n");
  for (const report::EnergyPoint& p : r.points) {
    std::printf("  %4s GeV  %+6.2f %% / %+6.2f %%   %5.2f +- %4.2f   %5.2f +- %4.2f   %+6.2f +- %5.2f\n",
                FormatDouble(p.energy_gev).c_str(), 100 * p.linearity_std, 100 * p.linearity_ht,
                100 * p.standard.relative, 100 * p.standard.relative_error, 100 * p.ht.relative,
                100 * p.ht.relative_error, 100 * p.delta_rres, 100 * p.delta_rres_err);
  }
}

// The demo's plan: where it writes, how many events, which seed and threads.
class DemoRun {
 public:
  explicit DemoRun(const DemoOptions& o)
      : dir_(o.output_dir),
        binary_(o.binary),
        events_(o.events),
        small_(std::max<int64_t>(10, o.events / 4)),
        seed_(o.seed),
        threads_(o.threads) {}

  int Run();

 private:
  std::string At(const std::string& rel) const {
    return (std::filesystem::path(dir_) / rel).string();
  }
  std::string SimulateAndReconstruct(const std::string& particle, int energy,
                                     const std::string& tag, int64_t n, bool faulty,
                                     const std::string& model);
  void SimulateRuns();
  void EfficiencyMaps();
  report::EnergyReport CalibrateAndReport();
  void SeparationAndComparison();
  void WriteIndex() const;

  const std::string dir_, binary_;
  const int64_t events_, small_;  // per pion energy; side samples
  const uint64_t seed_;
  const int threads_;
  int run_number_ = 100;
  std::vector<std::string> pion_features_, separation_features_;
  std::string mu_eff_, pi_eff_;
};

// Layers simulated at 0.80, 0.90 and 0.70 and one dead ASIC (the efficiency-map runs).
const char kFaultyLayers[] = "10:0.80,20:0.90,30:0.70";
const char kFaultyAsics[] = "15:78";

// One simulated run plus its reconstruction; returns the run's name.
std::string DemoRun::SimulateAndReconstruct(const std::string& particle, int energy,
                                         const std::string& tag, int64_t n, bool faulty,
                                         const std::string& model) {
  const std::string name = particle + "_" + std::to_string(energy) + "gev" + tag;
  SimulateOptions sim;
  sim.sim.beam.particle = particle;
  sim.sim.beam.energy_gev = energy;
  sim.events = n;
  sim.sim.seed = seed_ + run_number_;
  sim.sim.run = run_number_;
  sim.output = At("runs/" + name + ".h5");
  sim.threads = threads_;
  if (faulty) {
    sim.sim.digitizer.layer_efficiency = ParseLayerEfficiencies(kFaultyLayers);
    sim.sim.digitizer.dead_asics = ParseDeadAsics(kFaultyAsics);
  }
  if (!model.empty()) {
    sim.sim.cascade.model = model;
  }
  ++run_number_;
  Announce(binary_, "simulate", SimulateFlags(sim));
  AllOrNothing([&] { Simulate(sim); });

  RecoOptions reco;
  reco.inputs = {sim.output};
  reco.features = At("features/" + name + ".csv");
  reco.tracks = At("tracks/" + name + ".csv");
  reco.threads = threads_;
  Announce(binary_, "reco", RecoFlags(reco));
  AllOrNothing([&] { Reco(reco); });
  return name;
}

void DemoRun::SimulateRuns() {
  // 1. Pion runs at 10 … 80 GeV: the calibration sample (paper §3.2).
  for (int e = 10; e <= 80; e += 10) {
    pion_features_.push_back(At("features/" + SimulateAndReconstruct("pi-", e, "", events_,
                                                                     false, "") + ".csv"));
  }
  // 2. Electrons and muons: e/π separation (paper §3.3) and the muon cross-check.
  for (int e : {10, 30, 50}) {
    separation_features_.push_back(
        At("features/" + SimulateAndReconstruct("e-", e, "", small_, false, "") + ".csv"));
    separation_features_.push_back(At("features/pi-_" + std::to_string(e) + "gev.csv"));
  }
  // 3. Efficiency runs, seen with beam muons and with the tracks inside 40 GeV pion
  //    showers (paper §3.1).
  mu_eff_ = SimulateAndReconstruct("mu-", 40, "_faulty", small_, true, "");
  pi_eff_ = SimulateAndReconstruct("pi-", 40, "_faulty", events_, true, "");
}

void DemoRun::EfficiencyMaps() {
  for (const auto& [run, out] : {std::pair{mu_eff_, "effmap_muons"}, {pi_eff_, "effmap_pions"}}) {
    EffmapOptions eff;
    eff.inputs = {At("runs/" + run + ".h5")};
    eff.output_dir = At(out);
    eff.efficiency.dead_asics = ParseDeadAsics(kFaultyAsics);
    eff.threads = threads_;
    Announce(binary_, "effmap", EffmapFlags(eff));
    AllOrNothing([&] { Effmap(eff); });
  }
}

// 5. Calibration of both energy models on the even events, report on the odd ones, with the
//    calibrator's defaults: the least χ² with a Huber loss and the cubic linearity correction
//    fitted to the training peaks, which calibrated best on these runs (docs/CALIBRATION.md,
//    "Choosing the defaults"). report_uncorrected/ shows the models without the correction.
report::EnergyReport DemoRun::CalibrateAndReport() {
  for (const char* method : {"standard", "ht"}) {
    CalibrateOptions cal;
    cal.features = pion_features_;
    cal.config.model = calib::ParseModelName(method);
    cal.output = At(std::string("constants/") + method + ".json");
    Announce(binary_, "calibrate", CalibrateFlags(cal));
    AllOrNothing([&] { Calibrate(cal); });
  }
  report::EnergyReport corrected_report;
  for (const bool corrected : {false, true}) {
    ReportOptions rep;
    rep.features = pion_features_;
    rep.standard = At("constants/standard.json");
    rep.ht = At("constants/ht.json");
    rep.linearity_correction = corrected;
    rep.output_dir = At(corrected ? "report" : "report_uncorrected");
    rep.config.threads = threads_;
    Announce(binary_, "report", ReportFlags(rep));
    report::EnergyReport r;
    AllOrNothing([&] { r = Report(rep); });
    if (corrected) corrected_report = std::move(r);
  }
  return corrected_report;
}

void DemoRun::SeparationAndComparison() {
  SeparationOptions sep;
  sep.features = separation_features_;
  sep.output_dir = At("separation");
  Announce(binary_, "separation", SeparationFlags(sep));
  AllOrNothing([&] { Separation(sep); });

  // One LABEL=FEATURES:TRACKS item per model and energy.
  std::vector<std::string> samples;
  for (const std::string tag : {"", "_high_multiplicity"}) {
    for (int e : {10, 30, 50, 80}) {
      const std::string n = "pi-_" + std::to_string(e) + "gev" + tag;
      samples.push_back((tag.empty() ? "baseline" : "high_multiplicity") + std::string("=") +
                        At("features/" + n + ".csv") + ":" + At("tracks/" + n + ".csv"));
    }
  }
  CompareOptions cmp;
  cmp.samples = Join(samples);
  cmp.output_dir = At("compare");
  Announce(binary_, "compare", CompareFlags(cmp));
  AllOrNothing([&] { Compare(cmp); });

  // The same two models at hit level (Nhit, thresholds, profiles with ratios): the demo's
  // fidelity page, with the command's defaults only, so the line printed is the whole call.
  const std::string hit_samples = "baseline=" + At("runs/pi-_30gev.h5") +
                                  ",high_multiplicity=" + At("runs/pi-_30gev_high_multiplicity.h5");
  Announce(binary_, "compare-hits", {{"samples", hit_samples}, {"output_dir", At("hits_compare")}});
  AllOrNothing([&] {
    const Geometry geometry;
    report::WriteHitComparison(
        report::ReadHitSamples(report::ParseHitSamples(hit_samples), geometry,
                               report::HitComparisonConfig{}, HitReaderOptions{}),
        At("hits_compare"));
  });

  DisplayOptions display;
  display.input = At("runs/pi-_30gev.h5");
  display.output = At("event_display.svg");
  Announce(binary_, "display", DisplayFlags(display));
  AllOrNothing([&] { Display(display); });

  // The event browser: 10 events of the same run to step through (about 0.5 MB each).
  display.output = At("event_browser.html");
  display.events = 10;
  Announce(binary_, "display", DisplayFlags(display));
  AllOrNothing([&] { Display(display); });
}

// The front page: the dashboard of the folder (report/dashboard.h), the page every campaign
// gets too.
void DemoRun::WriteIndex() const {
  report::DashboardConfig config;
  config.title = "sdhcal demo";
  config.description =
      "Simulated SDHCAL runs (fast simulation, " + std::to_string(events_) +
      " events per pion energy), reconstructed with the Hough transform and calibrated with "
      "Ceres; every number and figure below is measured on these simulated runs. Inputs and "
      "intermediate files: runs/ (hits), features/, tracks/, constants/.";
  report::WriteDashboard(dir_, config);
}

int DemoRun::Run() {
  for (const char* sub : {"runs", "features", "tracks", "constants"}) {
    std::filesystem::create_directories(std::filesystem::path(dir_) / sub);
  }
  Progress clock("sdhcal demo");
  SimulateRuns();
  EfficiencyMaps();
  // 4. A second cascade model, compared with the baseline as the paper compares Geant4
  //    physics lists (paper §4).
  for (int e : {10, 30, 50, 80}) {
    SimulateAndReconstruct("pi-", e, "_high_multiplicity", small_, false, "high_multiplicity");
  }
  const report::EnergyReport headline = CalibrateAndReport();
  SeparationAndComparison();
  WriteIndex();
  const double seconds = clock.Seconds();
  PrintHeadline(headline);
  std::printf("\nsdhcal demo: done in %.0f s. Open %s/index.html (energy report: "
              "%s/report/index.html)\n",
              seconds, dir_.c_str(), dir_.c_str());
  return 0;
}

}  // namespace

int Demo(const DemoOptions& options) {
  if (options.events < 10) throw std::invalid_argument("--events must be at least 10");
  return DemoRun(options).Run();
}

}  // namespace sdhcal::app
