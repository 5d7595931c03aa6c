#include "tools/common_flags.h"

#include <glog/logging.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "core/printable.h"
#include "io/raw_geometry.h"
#include "tools/command.h"
#include "app/steps.h"
#include "tools/reco_flags.h"

namespace {
const sdhcal::Geometry kGeometry;  // the defaults of the geometry flags
const std::string kThresholds = sdhcal::FormatThresholds(kGeometry);
const sdhcal::HitReaderOptions kReader;
const sdhcal::app::RecoOptions kReco;
const sdhcal::app::SimulateOptions kSimulate;
}  // namespace

DEFINE_int32(layers, kGeometry.n_layers, "Number of active layers (SPEC §2)");
DEFINE_double(layer_pitch_cm, kGeometry.layer_pitch_cm, "Distance between active layers, cm");
DEFINE_int32(pads_x, kGeometry.n_pads_x, "Pads per layer along x");
DEFINE_int32(pads_y, kGeometry.n_pads_y, "Pads per layer along y");
DEFINE_double(pad_pitch_cm, kGeometry.pad_pitch_cm, "Pad pitch, cm");
DEFINE_int32(asic_pads, kGeometry.asic_pads, "Pads per ASIC side (an ASIC reads N x N pads)");
DEFINE_double(absorber_cm, kGeometry.absorber_cm, "Steel absorber per layer, cm");
DEFINE_double(lambda_i_cm, kGeometry.lambda_i_cm, "Nuclear interaction length of the absorber, cm");
DEFINE_double(x0_cm, kGeometry.x0_cm, "Radiation length of the absorber, cm");
DEFINE_string(thresholds_pc, kThresholds.c_str(), "The three GRPC thresholds, pC");
DEFINE_int32(threads, kReco.threads, "Worker threads (0 = all cores); outputs do not depend on it");
DEFINE_string(lcio_collection, kReader.lcio_collection.c_str(), "CalorimeterHit collection read from .slcio files");
DEFINE_string(out_of_geometry, "error",
              "Hits on pads outside the geometry: error (refuse the file) or drop (skip them; "
              "the count is printed and recorded in the output's metadata)");
// Raw DAQ readouts (io/raw_options.h): every command that reads hits reads raw files too.
DEFINE_string(raw_geometry, kReader.raw.geometry.c_str(),
              "DIF geometry CSV of the run period (e.g. dif_geometry_2015-06-period1.csv): "
              "when set, .slcio inputs are read as raw DAQ readouts (RU_XDAQ) and built into "
              "events");
DEFINE_string(raw_pad_map, kReader.raw.pad_map.c_str(),
              "HARDROC2 channel map CSV (default: hr2_pad_map.csv beside --raw_geometry)");
DEFINE_string(raw_asic_shift, kReader.raw.asic_shift.c_str(),
              "ASIC shift CSV (default: asic_shift.csv beside --raw_geometry)");
DEFINE_string(raw_collection, kReader.raw.collection.c_str(),
              "LCGenericObject collection holding the DIF buffers of raw files");
DEFINE_string(raw_daq, sdhcal::RawLayoutChoiceName(kReader.raw.layout),
              "Layout before the DIF data: xdaq (2012), dimdaq (2014-2015) or auto (from the "
              "file's first object)");
DEFINE_int32(raw_layer_offset, kReader.raw.layer_offset,
             "Toolkit layer k (0-based) = plate (1-based, from --raw_geometry) - 1 + this");
DEFINE_bool(skip_corrupt_dif, kReader.raw.skip_corrupt_dif,
            "Skip and count corrupt DIF buffers of raw files instead of refusing the file");
DEFINE_bool(raw_check_run, kReader.raw.check_run,
            "Refuse a raw file whose run is outside the run range of --raw_geometry");
DEFINE_int32(raw_time_window, kReader.raw.events.time_window,
             "Event building: a peak takes the hits within +- this many clock ticks");
DEFINE_int32(raw_noise_cut, kReader.raw.events.noise_cut,
             "Event building: time bins with fewer hits are not peaks");
DEFINE_int32(raw_layer_cut, kReader.raw.events.layer_cut,
             "Event building: a peak is an event when its hits span at least this many plates");
DEFINE_string(raw_builder, sdhcal::RawBuilderName(kReader.raw.builder),
              "Event building of raw files: trivent (the collaboration's Trivent selection, "
              "--trivent_* settings) or peak (largest peak first, --raw_time_window, "
              "--raw_noise_cut, --raw_layer_cut); docs/RAW_DAQ.md compares them");
DEFINE_int32(trivent_time_win, kReader.raw.trivent.time_win,
             "Trivent timeWin: neighbouring time bins and an event's hits within +- this many "
             "clock ticks");
DEFINE_int32(trivent_noise_cut, kReader.raw.trivent.noise_cut,
             "Trivent noiseCut: a time bin with fewer hits is no event (xml/Trivent.xml: 3)");
DEFINE_int32(trivent_layer_cut, kReader.raw.trivent.layer_cut,
             "Trivent LayerCut: an event needs hits on at least this many plates");
DEFINE_int32(trivent_trigger_time, kReader.raw.trivent.trigger_time,
             "Trivent TriggerTime: 0 = triggerless; else hits later than this many ticks are "
             "not built");
DEFINE_string(mask, kReader.mask.c_str(),
              "Mask CSV (sdhcal rawdump --noise_map writes one): hits on its pads and ASICs are "
              "dropped and counted; effmap also excludes its ASICs from the maps, as dead ones");
// Flags of several commands: one definition, so each has one meaning and one default.
DEFINE_string(input, "",
              "Input hit file(s), comma-separated (.csv, .h5 or .slcio)");
DEFINE_string(output, "",
              "Output file, written atomically: hits (.csv, .h5 or .slcio) for convert and simulate, "
              "JSON for calibrate and evaluate, CSV for energy, SVG for display");
DEFINE_string(output_dir, "",
              "Output folder (created if needed)");
DEFINE_string(time_correction, "",
              "Time-in-spill curves (JSON of sdhcal timecorrect) applied to the features' N1, N2, "
              "N3 before anything else (docs/CALIBRATION.md, \"Time in spill\"); empty = none");
DEFINE_string(features, "",
              "Features CSV (one row per event, SPEC §7): written by reco; read by calibrate, "
              "energy, report and separation (comma-separated list)");
DEFINE_string(truth, "",
              "Truth-segment CSV (SPEC §7): optional output of simulate, input of evaluate");
DEFINE_string(shard, sdhcal::Shard{}.ToString().c_str(),
              "Only shard I of N of the input, I/N (0-based): a contiguous range of the events "
              "of all inputs in order (sdhcal merge joins the N outputs; 0/1 = all)");
DEFINE_int32(batch_events, kReco.batch_events,
              "Events held in memory and reconstructed per batch");
DEFINE_int64(events, kSimulate.events,
              "Number of events to simulate (demo: per pion energy, default 4000; display: "
              "the events of the event browser, 0 = one event as SVG)");
DEFINE_uint64(seed, kSimulate.sim.seed,
              "Run seed; event n is seeded from (seed, n)");
DEFINE_string(dead_asics, "",
              "Dead ASICs K:A,... (layer, ASIC = (j/8)*12 + i/8, 0-based): simulated by simulate, "
              "excluded from the fit by effmap");

DEFINE_string(progress, "auto",
              "Progress on stderr: auto (on a terminal a line redrawn in place, otherwise plain "
              "lines as for always), always (plain lines: after the first second, every "
              "--progress_seconds and at the end) or never");
DEFINE_int32(progress_seconds, 30,
             "Seconds between two plain progress lines (the heartbeat of a batch log), 1 … "
             "86400");

namespace sdhcal::tools {
namespace {
constexpr int kMaxProgressSeconds = 86400;  // a heartbeat a day; longer is no heartbeat
}  // namespace

ProgressOptions ProgressOptionsFromFlags() {
  const ProgressMode mode = ParseProgressMode(FLAGS_progress);
  if (FLAGS_progress_seconds < 1 || FLAGS_progress_seconds > kMaxProgressSeconds) {
    throw std::invalid_argument("--progress_seconds must be in 1 … " +
                                std::to_string(kMaxProgressSeconds) + " seconds, got " +
                                std::to_string(FLAGS_progress_seconds));
  }
  ProgressOptions options;
  options.style = ResolveProgressStyle(mode, StderrIsTerminal());
  options.heartbeat_seconds = FLAGS_progress_seconds;
  return options;
}


std::vector<std::string> FileList(const std::string& flag, const std::string& value) {
  std::vector<std::string> files = SplitList(value);
  if (files.empty()) {
    throw std::invalid_argument("--" + flag + "='" + Printable(value) + "' lists no file");
  }
  return files;
}

Shard ShardFromFlags() { return ParseShard(FLAGS_shard); }

HitReaderOptions HitReaderOptionsFromFlags() {
  HitReaderOptions options;
  options.lcio_collection = FLAGS_lcio_collection;
  options.out_of_geometry = ParseOutOfGeometry(FLAGS_out_of_geometry);
  RawOptions& raw = options.raw;
  raw.geometry = FLAGS_raw_geometry;
  raw.pad_map = FLAGS_raw_pad_map;
  raw.asic_shift = FLAGS_raw_asic_shift;
  raw.collection = FLAGS_raw_collection;
  raw.layout = ParseRawLayout(FLAGS_raw_daq);
  raw.layer_offset = FLAGS_raw_layer_offset;
  raw.skip_corrupt_dif = FLAGS_skip_corrupt_dif;
  raw.check_run = FLAGS_raw_check_run;
  raw.builder = ParseRawBuilder(FLAGS_raw_builder);
  raw.trivent.time_win = FLAGS_trivent_time_win;
  raw.trivent.noise_cut = FLAGS_trivent_noise_cut;
  raw.trivent.layer_cut = FLAGS_trivent_layer_cut;
  raw.trivent.trigger_time = FLAGS_trivent_trigger_time;
  raw.events.time_window = FLAGS_raw_time_window;
  raw.events.noise_cut = FLAGS_raw_noise_cut;
  raw.events.layer_cut = FLAGS_raw_layer_cut;
  raw.Validate();
  options.mask = FLAGS_mask;
  return options;
}

void ReportOutOfGeometry(const char* command, const HitReader& reader) {
  app::ReportOutOfGeometry(command, reader, ParseOutOfGeometry(FLAGS_out_of_geometry));
}

void RequireFlag(const char* name, const std::string& value) {
  if (value.empty()) throw std::invalid_argument(std::string("--") + name + " is required");
}

double ParseNumber(const std::string& text, const std::string& what) {
  size_t used = 0;
  double v = 0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || text.empty()) {
    throw std::invalid_argument(what + ": '" + Printable(text) + "' is not a number");
  }
  if (!std::isfinite(v)) {  // the rule of every floating flag (tools/main.cc)
    throw std::invalid_argument(what + ": '" + Printable(text) + "' is not a finite number");
  }
  return v;
}

Geometry GeometryFromFlags() {
  Geometry g;
  g.n_layers = FLAGS_layers;
  g.layer_pitch_cm = FLAGS_layer_pitch_cm;
  g.n_pads_x = FLAGS_pads_x;
  g.n_pads_y = FLAGS_pads_y;
  g.pad_pitch_cm = FLAGS_pad_pitch_cm;
  g.asic_pads = FLAGS_asic_pads;
  g.absorber_cm = FLAGS_absorber_cm;
  g.lambda_i_cm = FLAGS_lambda_i_cm;
  g.x0_cm = FLAGS_x0_cm;
  const auto items = SplitList(FLAGS_thresholds_pc);
  if (items.size() != 3) throw std::invalid_argument("--thresholds_pc needs three values");
  for (int t = 0; t < 3; ++t) {
    size_t used = 0;
    try {
      g.thresholds_pc[t] = std::stod(items[t], &used);
    } catch (const std::logic_error&) {
      used = 0;
    }
    if (used != items[t].size() || !(g.thresholds_pc[t] > 0) ||
        !std::isfinite(g.thresholds_pc[t])) {
      throw std::invalid_argument("--thresholds_pc: bad value '" + items[t] + "'");
    }
  }
  g.Validate();
  return g;
}

void DeriveGeometryDefaults() {
  const auto given = [](const char* flag) {
    gflags::CommandLineFlagInfo info;
    return gflags::GetCommandLineFlagInfo(flag, &info) && !info.is_default;
  };
  const auto set_default = [](const char* flag, const std::string& value) {
    gflags::SetCommandLineOptionWithMode(flag, value.c_str(), gflags::SET_FLAGS_DEFAULT);
  };
  // A table of fewer plates keeps the default (the prototype's 48: fewer would refuse default
  // settings such as --ht_incoming_fit_layers=10).
  if (FLAGS_raw_geometry.empty()) return;  // the defaults are the prototype's
  if (!given("layers")) {
    const RawOptions raw = HitReaderOptionsFromFlags().raw;
    const int needed = raw::RawGeometry::Load(raw.geometry, raw.PadMapPath(), raw.AsicShiftPath())
                           .last_pad_plate() +
                       raw.layer_offset;
    if (needed > FLAGS_layers) set_default("layers", std::to_string(needed));
  }
  if (!given("ht_rho_min_cm") && !given("ht_rho_max_cm")) {
    RecoConfig config = RecoConfigFromFlags();
    if (config.hough.rho_bin_cm > 0 && config.hough.n_theta > 0) {
      CoverDetector(GeometryFromFlags(), &config.hough);
      set_default("ht_rho_min_cm", FormatDouble(config.hough.rho_min_cm));
      set_default("ht_rho_max_cm", FormatDouble(config.hough.rho_max_cm));
    }
  }
}

}  // namespace sdhcal::tools
