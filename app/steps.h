// The application layer: the typed entry point of each sub-command, an options struct and
// one function (app/<name>.cc) that runs it: reads, computes through the libraries, writes,
// and prints what the command prints (its summary on stdout, notes and warnings through glog
// on stderr); it throws on bad input. A sub-command's flags fill its options struct
// (tools/<name>.cc); the demo (app/demo.cc) fills the same structs directly, so no command
// rewrites global flags to call another. Nothing here reads a flag. A run that shows its
// progress takes the display (--progress, or the default on a terminal).
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "analysis/energy_report.h"
#include "app/progress.h"
#include "analysis/apply_constants.h"
#include "analysis/compare.h"
#include "analysis/separation.h"
#include "analysis/separation_roc.h"
#include "calib/calibrator.h"
#include "calib/selection.h"
#include "calib/time_correction.h"
#include "core/geometry.h"
#include "core/shard.h"
#include "io/hit_io.h"
#include "io/output_transaction.h"
#include "io/raw_noise.h"
#include "reco/layer_efficiency.h"
#include "reco/reco_config.h"
#include "sim/simulator.h"

namespace sdhcal::app {

/// Runs one step of a chain (the demo) with its outputs committed together: all of them, or
/// none if the step throws (io/output_transaction.h). A command run from the command line is
/// already one transaction (tools/main.cc).
template <class Fn>
void AllOrNothing(Fn&& fn) {
  OutputTransaction outputs;
  fn();
  outputs.Commit();
}

/// `sdhcal simulate`.
struct SimulateOptions {
  SimConfig sim;
  Geometry geometry;
  int64_t events = 1000;     ///< events to simulate
  uint64_t first_event = 0;  ///< number of the first event
  std::string output;        ///< hit file, .csv or .h5
  std::string truth;         ///< optional truth-segment CSV
  int threads = 0;           ///< 0 = all cores
};
void Simulate(const SimulateOptions& options, const ProgressOptions& progress = InPlaceOnTerminal());

/// `sdhcal reco`.
struct RecoOptions {
  std::vector<std::string> inputs;  ///< hit files, read in order
  std::string features;             ///< features CSV (required)
  std::string tracks;               ///< optional tracks CSV
  Geometry geometry;
  RecoConfig config;
  HitReaderOptions reader;
  int threads = 0;
  int batch_events = 2048;     ///< events held in memory and reconstructed per batch
  int64_t max_event_hits = 0;  ///< skip events with more hits (0 = no cap)
  Shard shard;                 ///< only this shard of the inputs (core/shard.h)
  /// The run's beam energy (GeV) and particle from the logbook, for inputs whose metadata
  /// has none (a real run's hits); 0 and "" = take them from each file. An input whose
  /// metadata says otherwise is refused.
  double logbook_energy_gev = 0;
  std::string logbook_particle;
  /// Kernels' SIMD level: auto (the CPU's best), plain, sse2 or avx512
  /// (reco/kernels/simd_level.h).
  std::string simd = "auto";
};
void Reco(const RecoOptions& options, const ProgressOptions& progress = InPlaceOnTerminal());

/// `sdhcal effmap`.
struct EffmapOptions {
  std::vector<std::string> inputs;
  std::string output_dir;
  Geometry geometry;
  RecoConfig reco;
  EfficiencyConfig efficiency;
  HitReaderOptions reader;
  int threads = 0;
  int batch_events = 2048;
  Shard shard;  ///< only this shard of the inputs; counts.csv records it
};
void Effmap(const EffmapOptions& options, const ProgressOptions& progress = InPlaceOnTerminal());

/// `sdhcal calibrate`.
struct CalibrateOptions {
  std::vector<std::string> features;
  std::string output;  ///< constants JSON
  std::string time_correction;  ///< `sdhcal timecorrect` JSON applied to the features ("" = none)
  calib::CalibConfig config;
  bool full_report = false;  ///< print Ceres' FullReport instead of the BriefReport
};
void Calibrate(const CalibrateOptions& options);

/// `sdhcal report`.
struct ReportOptions {
  std::vector<std::string> features;
  std::string standard, ht;  ///< constants JSON of each model
  std::string output_dir;
  bool linearity_correction = true;  ///< apply the correction the constants carry
  /// `sdhcal timecorrect` JSON applied to the features ("" = none); its degree and fit
  /// range are varied for the systematics (source "time_correction").
  std::string time_correction;
  report::ReportConfig config;
};
/// Returns the report it wrote (the demo's headline comes from it).
report::EnergyReport Report(const ReportOptions& options,
                            const ProgressOptions& progress = InPlaceOnTerminal());

/// `sdhcal separation`.
struct SeparationOptions {
  std::vector<std::string> features;
  std::string output_dir;
  report::SeparationConfig config;
  report::RocConfig roc;
  /// Features on which the ROC's best selections are chosen (a tuning seed); empty: chosen
  /// on `features` themselves.
  std::vector<std::string> roc_tuning_features;
};
void Separation(const SeparationOptions& options);

/// `sdhcal compare`.
struct CompareOptions {
  std::string samples;  ///< LABEL=FEATURES.csv:TRACKS.csv,...
  std::string output_dir;
  report::CompareConfig config;
};
void Compare(const CompareOptions& options);

/// `sdhcal display`.
struct DisplayOptions {
  std::string input, output;
  int64_t event = -1;  ///< -1: the first event of the file
  /// 0: the one event `event` as SVG or PNG; N >= 1: the event browser, an HTML page of the
  /// N events from `event` on (report/event_display_browser.h).
  int64_t events = 0;
  std::string format;  ///< svg, png, html or "" (from the output's extension)
  Geometry geometry;
  RecoConfig reco;
  HitReaderOptions reader;
};
void Display(const DisplayOptions& options);

/// `sdhcal energy`.
struct EnergyOptions {
  std::vector<std::string> constants, features;
  std::string output;  ///< energies CSV; the counts go to CountsPath(output)
  report::EvaluationEvents evaluate = report::EvaluationEvents::kAll;
  bool linearity_correction = true;
  std::string time_correction;  ///< `sdhcal timecorrect` JSON applied to the features ("" = none)
  /// The selection applied, from the constants' recorded one; the names of the settings it
  /// replaced are appended to `given` (the counts file records them). Empty: the recorded one.
  std::function<calib::EventSelection(calib::EventSelection recorded,
                                      std::vector<std::string>* given)>
      selection;
};
void Energy(const EnergyOptions& options);

/// `sdhcal rawdump`.
struct RawdumpOptions {
  std::vector<std::string> inputs;  ///< raw DAQ files, each summarised in turn
  std::string hit_maps;             ///< optional SVG of the built events' hits per pad
  /// Optional noise map CSV (io/hit_mask.h, a --mask input): pads and ASICs above the cuts.
  std::string noise_map;
  raw::NoiseMapConfig noise;  ///< its rate cuts
  Geometry geometry;
  HitReaderOptions reader;
};
void Rawdump(const RawdumpOptions& options);

/// `sdhcal timecorrect`: fits the time-in-spill curves of every run of `features`
/// (calib/time_correction.h), writes them as JSON and their figure as SVG.
struct TimecorrectOptions {
  std::vector<std::string> features;
  std::string output;  ///< curves JSON (required)
  std::string figure;  ///< SVG of the Nhit profiles before and after ("" = none)
  std::string label;   ///< what the figure was measured on ("" = the files' names)
  calib::TimeCorrectionConfig config;
};
void Timecorrect(const TimecorrectOptions& options);



}  // namespace sdhcal::app
