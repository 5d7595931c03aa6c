// `sdhcal display`'s run (app/steps.h): the event picked from the file, reconstructed with
// its diagnostics, drawn, and written as SVG or rasterised to PNG; or, with --events=N, the N
// events from it on drawn into one event-browser page.
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/inputs.h"
#include "app/steps.h"
#include "io/atomic_file.h"
#include "io/hit_io.h"
#include "reco/reconstruct_event.h"
#include "report/compare_output.h"
#include "report/event_display.h"
#include "report/event_display_browser.h"
#include "report/figure_file.h"

extern char** environ;

namespace sdhcal::app {
namespace {

// Reads events until the one numbered `number` (or the first when number < 0).
bool FindEvent(HitReader& reader, int64_t number, Event* event, uint64_t* first,
               uint64_t* last, uint64_t* seen) {
  *seen = 0;
  while (reader.Next(event)) {
    if (*seen == 0) *first = event->event;
    *last = event->event;
    ++*seen;
    if (number < 0 || event->event == static_cast<uint64_t>(number)) return true;
  }
  return false;
}

// "412 hits, 3 HT tracks".
std::string Content(const Event& event, const EventReco& reco) {
  std::string s = std::to_string(event.hits.size());
  s.append(" hits, ").append(std::to_string(reco.tracks.size())).append(" HT track");
  if (reco.tracks.size() != 1) s.append("s");
  return s;
}

// "Run 100: π− 30 GeV" (what the file says it holds).
std::string RunLabel(const RunMetadata& md, int64_t run) {
  const std::string particle = report::ParticleLabel(md.particle());
  // Plain appends (GCC 12 warns falsely about -Wrestrict on chained operator+ here).
  std::string s = "Run ";
  s.append(std::to_string(run));
  if (!particle.empty()) s.append(": ").append(particle);
  if (md.energy_gev() > 0) s.append(" ").append(FormatDouble(md.energy_gev())).append(" GeV");
  return s;
}

std::string Title(const RunMetadata& md, const Event& event, const EventReco& reco) {
  std::string s = "Run ";
  s.append(std::to_string(event.run)).append(", event ").append(std::to_string(event.event));
  const std::string label = RunLabel(md, event.run);
  const size_t colon = label.find(':');
  if (colon != std::string::npos) s.append(label.substr(colon));
  s.append(", ").append(Content(event, reco));
  return s;
}

// The browser: `first` and the events after it, up to `count`, each reconstructed and drawn.
void WriteBrowser(HitReader& reader, const Event& first, const DisplayOptions& o) {
  std::vector<report::BrowserEvent> pages;
  RecoScratch scratch;
  EventReco reco;
  RecoDiagnostics diagnostics;
  Event event = first;
  size_t hits = 0, tracks = 0;
  do {
    ReconstructEvent(event, o.geometry, o.reco, &scratch, &reco, &diagnostics);
    report::EventDisplayConfig config;
    config.title = Title(reader.metadata(), event, reco);
    pages.push_back({event.event, report::EventDisplaySvg(event, o.geometry, reco, &diagnostics, config),
                     Content(event, reco)});
    hits += event.hits.size();
    tracks += reco.tracks.size();
  } while (static_cast<int64_t>(pages.size()) < o.events && reader.Next(&event));
  const std::string title = RunLabel(reader.metadata(), first.run) + ", events " +
                            std::to_string(pages.front().event) + " … " +
                            std::to_string(pages.back().event) + " of " +
                            std::filesystem::path(o.input).filename().string();
  WriteFileAtomically(o.output, report::EventBrowserHtml(title, pages));
  std::printf("sdhcal display: run %lld, %zu events (%llu ... %llu): %zu hits, %zu HT tracks -> "
              "%s\n",
              static_cast<long long>(first.run), pages.size(),
              static_cast<unsigned long long>(pages.front().event),
              static_cast<unsigned long long>(pages.back().event), hits, tracks,
              o.output.c_str());
}

// Rasterises `svg_path` into `png_path` with rsvg-convert (no shell).
void Rasterise(const std::string& svg_path, const std::string& png_path) {
  std::vector<std::string> args = {"rsvg-convert", "-f", "png", "-o", png_path, svg_path};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  if (posix_spawnp(&pid, "rsvg-convert", nullptr, nullptr, argv.data(), environ) != 0) {
    throw std::runtime_error(
        "--format=png needs rsvg-convert (Debian package librsvg2-bin); write an SVG instead");
  }
  int status = 0;
  if (waitpid(pid, &status, 0) < 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    throw std::runtime_error("rsvg-convert failed on " + svg_path +
                             (WIFEXITED(status) && WEXITSTATUS(status) == 127
                                  ? " (rsvg-convert not found: install librsvg2-bin)"
                                  : ""));
  }
}

// Writes `svg` to `output`, as SVG or rasterised to PNG.
void WriteDisplay(const std::string& svg, const std::string& output, const std::string& format) {
  if (format == "svg") {
    WriteFileAtomically(output, report::SvgWithProvenance(svg));
    return;
  }
  const std::string tmp_svg = output + ".tmp." + std::to_string(getpid()) + ".svg";
  const std::string tmp_png = output + ".tmp." + std::to_string(getpid()) + ".png";
  WriteFileAtomically(tmp_svg, svg);
  try {
    Rasterise(tmp_svg, tmp_png);
  } catch (...) {
    std::filesystem::remove(tmp_svg);
    std::filesystem::remove(tmp_png);
    throw;
  }
  std::filesystem::remove(tmp_svg);
  std::filesystem::rename(tmp_png, output);
}

}  // namespace

void Display(const DisplayOptions& o) {
  if (SplitList(o.input).size() != 1) {
    throw std::invalid_argument("--input takes one hit file, got '" + o.input + "'");
  }
  std::string format = o.format;
  if (format.empty()) {
    const auto ext = std::filesystem::path(o.output).extension();
    format = ext == ".png" ? "png" : ext == ".html" ? "html" : "svg";
  }
  if (format != "svg" && format != "png" && format != "html") {
    throw std::invalid_argument("--format must be svg, png or html, got '" + format + "'");
  }
  // The browser holds every event's SVG inline: 1000 of them make a page of ~100 MB.
  if (o.events < 0 || o.events > 1000) {
    throw std::invalid_argument("--events must be 0 (one event) or 1 ... 1000 (the event "
                                "browser), got " + std::to_string(o.events));
  }
  if ((o.events > 0) != (format == "html")) {
    throw std::invalid_argument(o.events > 0 ? "--events writes the event browser, an HTML "
                                               "page: give --output=PAGE.html"
                                             : "an HTML output is the event browser: give "
                                               "--events=N (the number of events)");
  }
  if (o.event < -1) {
    throw std::invalid_argument("--event must be an event number >= 0, or -1 for the first "
                                "event, got " + std::to_string(o.event));
  }
  const Geometry& geometry = o.geometry;
  const RecoConfig& reco_config = o.reco;
  geometry.Validate();
  reco_config.Validate(geometry);
  const HitReaderOptions& options = o.reader;
  const std::unique_ptr<HitReader> reader = OpenHitReader(o.input, geometry, options);
  Event event;
  uint64_t first = 0, last = 0, seen = 0;
  if (!FindEvent(*reader, o.event, &event, &first, &last, &seen)) {
    throw std::invalid_argument(
        o.input + ": no event " + std::to_string(o.event) +
        (seen ? " (the file holds " + std::to_string(seen) + " events numbered " +
                    std::to_string(first) + " ... " + std::to_string(last) + ")"
              : " (the file holds no events)"));
  }
  if (o.events > 0) {
    WriteBrowser(*reader, event, o);
    return;
  }
  RecoScratch scratch;
  EventReco reco;
  RecoDiagnostics diagnostics;  // the (z, x) accumulator and its peaks, for the heat map
  ReconstructEvent(event, geometry, reco_config, &scratch, &reco, &diagnostics);
  report::EventDisplayConfig config;
  config.title = Title(reader->metadata(), event, reco);
  const std::string svg = report::EventDisplaySvg(event, geometry, reco, &diagnostics, config);
  WriteDisplay(svg, o.output, format);
  std::printf("sdhcal display: run %lld event %llu: %zu hits, %zu clusters, %zu MIP candidates, "
              "%zu HT tracks -> %s\n",
              static_cast<long long>(event.run), static_cast<unsigned long long>(event.event),
              event.hits.size(), static_cast<size_t>(reco.clusters.size()),
              reco.candidates.size(), reco.tracks.size(), o.output.c_str());
}

}  // namespace sdhcal::app
