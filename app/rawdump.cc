// `sdhcal rawdump`'s run (app/steps.h): every hit and built event of a raw DAQ file counted,
// the largest events listed, and optionally the per-layer hit maps drawn.
#include <algorithm>
#include <array>
#include <cstdio>
#include <map>
#include <memory>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "app/steps.h"
#include "core/config_text.h"
#include "core/provenance.h"
#include "io/atomic_file.h"
#include "io/hit_mask.h"
#include "io/provenance_csv.h"
#include "io/raw_hits.h"
#include "plot/plot.h"
#include "report/figure_file.h"

namespace sdhcal::app {
namespace {

// Events listed per file (the largest); the counts cover all of them.
constexpr size_t kListedEvents = 10;

std::string ByThreshold(const std::array<uint64_t, 3>& n) {
  return "threshold 1: " + std::to_string(n[0]) + ", 2: " + std::to_string(n[1]) +
         ", 3: " + std::to_string(n[2]);
}

// One heat map per layer with hits (empty pads left blank), six to a row.
void WriteHitMaps(const std::string& output, const std::string& path, const Geometry& geometry,
                  const std::map<int, std::vector<double>>& maps) {
  std::vector<plot::Figure> figures;
  for (const auto& [k, counts] : maps) {
    plot::Figure& fig = figures.emplace_back("layer k = " + std::to_string(k), 300, 250);
    plot::Panel& p = fig.AddPanel();
    p.x = {"i", 0, static_cast<double>(geometry.n_pads_x)};
    p.y = {"j", 0, static_cast<double>(geometry.n_pads_y)};
    p.legend = plot::LegendPosition::kNone;
    plot::HeatMap h;
    h.nx = geometry.n_pads_x;
    h.ny = geometry.n_pads_y;
    h.x_hi = h.nx;
    h.y_hi = h.ny;
    h.z_min = 0;
    h.z_label = "hits";
    h.skip_nan = true;
    h.values = counts;
    for (double& v : h.values) v = v > 0 ? v : plot::kAuto;
    p.heatmap = std::move(h);
  }
  std::vector<const plot::Figure*> grid;
  for (const plot::Figure& f : figures) grid.push_back(&f);
  WriteFileAtomically(output, report::SvgWithProvenance(plot::GridSvg(
                                          grid, 6, "Hits of the built events per pad, " + path)));
}

// The noise map CSV: the mask format (io/hit_mask.h), with the run's readout time and cuts.
void WriteNoiseMap(const std::string& output, const std::string& path, const std::string& run,
                   const raw::NoiseCounts& counts, const std::vector<raw::NoisyChannel>& noisy,
                   const raw::NoiseMapConfig& cuts) {
  std::string out = ProvenanceCsvComment(ProcessProvenance());
  out += "# noise map of " + path + " (run " + run + "): hits outside the built events over " +
         FormatDouble(counts.Seconds()) + " s of readouts (" + std::to_string(counts.readouts) +
         " readouts); pads above " + FormatDouble(cuts.pad_hz) + " Hz, ASICs above " +
         FormatDouble(cuts.asic_hz) + " Hz\n";
  out += std::string(kMaskHeader) + "\n";
  for (const raw::NoisyChannel& c : noisy) {
    out += c.asic ? "asic," + std::to_string(c.k) + ",,,"
                  : "pad," + std::to_string(c.k) + "," + std::to_string(c.i) + "," +
                        std::to_string(c.j) + ",";
    out += std::to_string(c.asic_index) + "," + std::to_string(c.hits) + "," +
           FormatDouble(c.rate_hz) + "\n";
  }
  WriteFileAtomically(output, out);
}

void Dump(const std::string& path, const RawdumpOptions& o) {
  const std::string& hit_maps = o.hit_maps;
  const Geometry& geometry = o.geometry;
  HitReaderOptions options = o.reader;
  // Every hit is counted, so pads outside the geometry are counted, not refused.
  options.out_of_geometry = OutOfGeometry::kDrop;
  options.raw.require_events = false;  // a run without events is shown, with its counts
  const std::unique_ptr<RawHitReader> reader = OpenRawHitReader(path, geometry, options);
  // The largest events (most hits, then the earlier), listed in event order: the ones to
  // display first.
  std::vector<std::pair<uint64_t, std::string>> largest;  // (hits, line), by event
  std::map<int, uint64_t> per_layer;
  std::map<int, std::vector<double>> maps;  // layer -> hits per pad, j · nx + i
  Event event;
  while (reader->Next(&event)) {
    std::set<int> layers;
    for (const Hit& h : event.hits) {
      layers.insert(h.k);
      ++per_layer[h.k];
      std::vector<double>& m = maps[h.k];
      m.resize(static_cast<size_t>(geometry.n_pads_x) * geometry.n_pads_y);
      m[static_cast<size_t>(h.j) * geometry.n_pads_x + h.i] += 1;
    }
    largest.emplace_back(event.hits.size(),
                         "    event " + std::to_string(event.event) + " (readout event " +
                             std::to_string(event.event / kRawEventsPerReadout) + ", tick " +
                             std::to_string(event.event % kRawEventsPerReadout) +
                             "): " + std::to_string(event.hits.size()) + " hits on " +
                             std::to_string(layers.size()) + " layers\n");
    if (largest.size() > kListedEvents) {
      // Drop the smallest (the later of equals): what is left stays in event order.
      size_t smallest = 0;
      for (size_t n = 1; n < largest.size(); ++n) {
        if (largest[n].first <= largest[smallest].first) smallest = n;
      }
      largest.erase(largest.begin() + static_cast<std::ptrdiff_t>(smallest));
    }
  }
  std::string listed;
  for (const auto& [hits, line] : largest) listed += line;
  if (!hit_maps.empty()) WriteHitMaps(hit_maps, path, geometry, maps);
  const RawCounts& c = reader->counts();
  const raw::RawEventConfig& e = options.raw.events;
  const raw::TriventConfig& t = options.raw.trivent;
  const std::string builder =
      options.raw.builder == RawBuilder::kPeak
          ? "peak: time window " + std::to_string(e.time_window) + ", noise cut " +
                std::to_string(e.noise_cut) + ", layer cut " + std::to_string(e.layer_cut)
          : "trivent: timeWin " + std::to_string(t.time_win) + ", noiseCut " +
                std::to_string(t.noise_cut) + ", LayerCut " + std::to_string(t.layer_cut) +
                ", TriggerTime " + std::to_string(t.trigger_time);
  std::string unmapped;
  for (int d = 0; d < 256; ++d) {
    if (!c.unmapped_difs.test(d)) continue;
    if (!unmapped.empty()) unmapped += ' ';  // (GCC 12 -Wrestrict misfires on "" + string)
    unmapped += std::to_string(d);
  }
  std::string layers;
  for (const auto& [k, n] : per_layer) {
    if (!layers.empty()) layers += ' ';
    layers += std::to_string(k) + ":" + std::to_string(n);
  }
  std::printf("%s\n", path.c_str());
  std::printf("  run %s, layout %s, geometry %s\n", reader->metadata().Get("run").c_str(),
              raw::DaqLayoutName(reader->layout()), options.raw.geometry.c_str());
  std::printf("  readouts             %llu\n", static_cast<unsigned long long>(c.readouts));
  std::printf("  DIF buffers          %llu\n", static_cast<unsigned long long>(c.dif_buffers));
  std::printf("  corrupt, skipped     %llu%s%s\n",
              static_cast<unsigned long long>(c.corrupt_buffers),
              reader->first_corrupt().empty() ? "" : "; first: ", reader->first_corrupt().c_str());
  std::printf("  frames               %llu\n", static_cast<unsigned long long>(c.frames));
  std::printf("  hits                 %llu (%s)\n", static_cast<unsigned long long>(c.hits),
              ByThreshold(c.hits_by_threshold).c_str());
  std::printf("  unmapped DIFs        %llu buffers, %llu hits (DIF %s)\n",
              static_cast<unsigned long long>(c.unmapped_buffers),
              static_cast<unsigned long long>(c.unmapped_hits),
              unmapped.empty() ? "none" : unmapped.c_str());
  std::printf("  events built         %llu (%s)\n", static_cast<unsigned long long>(c.events),
              builder.c_str());
  std::printf("  hits as built        %llu (one per frame, before merging pads)\n",
              static_cast<unsigned long long>(c.built_hits));
  std::printf("  hits in events       %llu (%s)\n",
              static_cast<unsigned long long>(c.hits_in_events),
              ByThreshold(c.event_hits_by_threshold).c_str());
  std::printf("  pads twice, merged   %llu\n", static_cast<unsigned long long>(c.duplicate_pads));
  std::printf("  outside the geometry %llu hits (%d layers, --raw_layer_offset=%d)\n",
              static_cast<unsigned long long>(reader->dropped_out_of_geometry()), geometry.n_layers,
              options.raw.layer_offset);
  std::printf("  hits per layer k     %s\n", layers.empty() ? "none" : layers.c_str());
  const raw::NoiseCounts& noise = reader->noise();
  const std::vector<raw::NoisyChannel> noisy = raw::FindNoisy(noise, geometry, o.noise);
  uint64_t outside = 0;
  for (const auto& [pad, n] : noise.pads) outside += n;
  const auto n_asics = std::count_if(noisy.begin(), noisy.end(),
                                     [](const raw::NoisyChannel& c) { return c.asic; });
  std::printf("  noise                %llu hits outside events over %s s of readouts; %lld pads "
              "above %s Hz, %lld ASICs above %s Hz\n",
              static_cast<unsigned long long>(outside), FormatDouble(noise.Seconds()).c_str(),
              static_cast<long long>(noisy.size() - n_asics), FormatDouble(o.noise.pad_hz).c_str(),
              static_cast<long long>(n_asics), FormatDouble(o.noise.asic_hz).c_str());
  if (!o.noise_map.empty()) {
    WriteNoiseMap(o.noise_map, path, reader->metadata().Get("run"), noise, noisy, o.noise);
  }
  if (c.events == 0) {
    std::printf("  events               none\n");
    return;
  }
  std::printf("  %s:\n%s", c.events > kListedEvents ? "the largest events" : "events",
              listed.c_str());
}

}  // namespace

void Rawdump(const RawdumpOptions& o) {
  if (!o.hit_maps.empty() && o.inputs.size() != 1) {
    throw std::invalid_argument("--hit_maps draws one file: give one --input");
  }
  if (!o.noise_map.empty() && o.inputs.size() != 1) {
    throw std::invalid_argument("--noise_map maps one run: give one --input");
  }
  o.noise.Validate();
  for (const std::string& path : o.inputs) Dump(path, o);
}

}  // namespace sdhcal::app
