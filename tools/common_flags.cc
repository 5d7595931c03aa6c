#include "tools/common_flags.h"

#include <cstdio>
#include <stdexcept>

#include "tools/command.h"

DEFINE_int32(layers, 48, "Number of active layers (SPEC §2)");
DEFINE_double(layer_pitch_cm, 2.6131, "Distance between active layers, cm");
DEFINE_int32(pads_x, 96, "Pads per layer along x");
DEFINE_int32(pads_y, 96, "Pads per layer along y");
DEFINE_double(pad_pitch_cm, 1.0408, "Pad pitch, cm");
DEFINE_int32(asic_pads, 8, "Pads per ASIC side (an ASIC reads N x N pads)");
DEFINE_double(absorber_cm, 2.0, "Steel absorber per layer, cm");
DEFINE_double(lambda_i_cm, 16.77, "Nuclear interaction length of the absorber, cm");
DEFINE_double(x0_cm, 1.757, "Radiation length of the absorber, cm");
DEFINE_string(thresholds_pc, "0.114,5,15", "The three GRPC thresholds, pC");
DEFINE_int32(threads, 0, "Worker threads (0 = all cores); outputs do not depend on it");
DEFINE_string(lcio_collection, "SDHCAL_HIT", "CalorimeterHit collection read from .slcio files");
DEFINE_string(out_of_geometry, "error",
              "Hits on pads outside the geometry: error (refuse the file) or drop (skip them; "
              "the count is printed and recorded in the output's metadata)");
// Flags of several commands: one definition, so each has one meaning and one default.
DEFINE_string(input, "",
              "Input hit file(s), comma-separated (.csv, .h5 or .slcio)");
DEFINE_string(output, "",
              "Output file, written atomically: hits (.csv, .h5 or .slcio) for convert and simulate, "
              "JSON for calibrate and evaluate, SVG for display");
DEFINE_string(output_dir, "",
              "Output folder (created if needed)");
DEFINE_string(features, "",
              "Features CSV (one row per event, SPEC §7): written by reco; read by calibrate, report "
              "and separation (comma-separated list)");
DEFINE_string(truth, "",
              "Truth-segment CSV (SPEC §7): optional output of simulate, input of evaluate");
DEFINE_int32(batch_events, 2048,
              "Events held in memory and reconstructed per batch");
DEFINE_int64(events, 1000,
              "Number of events to simulate (demo: per pion energy, default 4000)");
DEFINE_uint64(seed, 1,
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

HitReaderOptions HitReaderOptionsFromFlags() {
  HitReaderOptions options;
  options.lcio_collection = FLAGS_lcio_collection;
  options.out_of_geometry = ParseOutOfGeometry(FLAGS_out_of_geometry);
  return options;
}

void ReportOutOfGeometry(const char* command, const HitReader& reader) {
  if (reader.dropped_out_of_geometry() == 0 && FLAGS_out_of_geometry != "drop") return;
  std::fprintf(stderr, "sdhcal %s: %s: %llu hits outside the geometry dropped (--out_of_geometry=drop)\n",
               command, reader.path().c_str(),
               static_cast<unsigned long long>(reader.dropped_out_of_geometry()));
}

void RequireFlag(const char* name, const std::string& value) {
  if (value.empty()) throw std::invalid_argument(std::string("--") + name + " is required");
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
  if (g.n_layers < 1 || g.n_layers > 255 || g.n_pads_x < 1 || g.n_pads_x > 255 ||
      g.n_pads_y < 1 || g.n_pads_y > 255) {
    throw std::invalid_argument("--layers, --pads_x and --pads_y must be in 1 … 255");
  }
  if (g.asic_pads < 1 || !(g.layer_pitch_cm > 0) || !(g.pad_pitch_cm > 0) ||
      !(g.absorber_cm > 0) || !(g.lambda_i_cm > 0) || !(g.x0_cm > 0)) {
    throw std::invalid_argument("geometry sizes and lengths must be positive");
  }
  const auto items = SplitList(FLAGS_thresholds_pc);
  if (items.size() != 3) throw std::invalid_argument("--thresholds_pc needs three values");
  for (int t = 0; t < 3; ++t) {
    size_t used = 0;
    g.thresholds_pc[t] = std::stod(items[t], &used);
    if (used != items[t].size() || !(g.thresholds_pc[t] > 0)) {
      throw std::invalid_argument("--thresholds_pc: bad value '" + items[t] + "'");
    }
  }
  if (!(g.thresholds_pc[0] < g.thresholds_pc[1] && g.thresholds_pc[1] < g.thresholds_pc[2])) {
    throw std::invalid_argument("--thresholds_pc must increase");
  }
  return g;
}

}  // namespace sdhcal::tools
