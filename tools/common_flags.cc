#include "tools/common_flags.h"

#include <glog/logging.h>

#include <cstdio>
#include <stdexcept>

#include "core/printable.h"
#include "tools/command.h"
#include "tools/steps.h"

namespace {
const sdhcal::Geometry kGeometry;  // the defaults of the geometry flags
const std::string kThresholds = sdhcal::FormatThresholds(kGeometry);
const sdhcal::HitReaderOptions kReader;
const sdhcal::tools::RecoOptions kReco;
const sdhcal::tools::SimulateOptions kSimulate;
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
// Flags of several commands: one definition, so each has one meaning and one default.
DEFINE_string(input, "",
              "Input hit file(s), comma-separated (.csv, .h5 or .slcio)");
DEFINE_string(output, "",
              "Output file, written atomically: hits (.csv, .h5 or .slcio) for convert and simulate, "
              "JSON for calibrate and evaluate, CSV for energy, SVG for display");
DEFINE_string(output_dir, "",
              "Output folder (created if needed)");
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
              "Number of events to simulate (demo: per pion energy, default 4000)");
DEFINE_uint64(seed, kSimulate.sim.seed,
              "Run seed; event n is seeded from (seed, n)");
DEFINE_string(dead_asics, "",
              "Dead ASICs K:A,... (layer, ASIC = (j/8)*12 + i/8, 0-based): simulated by simulate, "
              "excluded from the fit by effmap");

namespace sdhcal::tools {


std::vector<std::string> SplitList(const std::string& text, char sep) {
  std::vector<std::string> out;
  size_t start = 0;
  while (start <= text.size()) {
    size_t end = text.find(sep, start);
    if (end == std::string::npos) end = text.size();
    std::string item = text.substr(start, end - start);
    const auto b = item.find_first_not_of(" \t");
    const auto e = item.find_last_not_of(" \t");
    if (b != std::string::npos) out.push_back(item.substr(b, e - b + 1));
    start = end + 1;
  }
  return out;
}

Shard ShardFromFlags() { return ParseShard(FLAGS_shard); }

HitReaderOptions HitReaderOptionsFromFlags() {
  HitReaderOptions options;
  options.lcio_collection = FLAGS_lcio_collection;
  options.out_of_geometry = ParseOutOfGeometry(FLAGS_out_of_geometry);
  return options;
}

void ReportOutOfGeometry(const char* command, const HitReader& reader) {
  if (reader.dropped_out_of_geometry() == 0 && FLAGS_out_of_geometry != "drop") return;
  LOG(WARNING) << "sdhcal " << command << ": " << reader.path() << ": "
               << reader.dropped_out_of_geometry()
               << " hits outside the geometry dropped (--out_of_geometry=drop)";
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
    g.thresholds_pc[t] = std::stod(items[t], &used);
    if (used != items[t].size() || !(g.thresholds_pc[t] > 0)) {
      throw std::invalid_argument("--thresholds_pc: bad value '" + items[t] + "'");
    }
  }
  g.Validate();
  return g;
}

}  // namespace sdhcal::tools
