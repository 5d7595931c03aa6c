#include "report/event_display.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

namespace sdhcal::report {
namespace {

// Plot-area margins of plot::Figure (left + right, top with a title + bottom), px: used to
// size the hit markers to the pad pitch.
constexpr double kMarginsX = 74 + 22;
constexpr double kMarginsY = 36 + 50;
constexpr double kPadCm = 4;  // axis padding around the detector, cm

enum class View { kZX, kZY, kXY };

struct ViewAxes {
  const char* x_label;
  const char* y_label;
  double x_lo, x_hi, y_lo, y_hi;  // cm
};

ViewAxes AxesOf(View v, const Geometry& g) {
  const double z_lo = g.Z(0) - g.layer_pitch_cm / 2 - kPadCm,
               z_hi = g.Z(g.n_layers - 1) + g.layer_pitch_cm / 2 + kPadCm;
  switch (v) {
    case View::kZX: return {"z [cm]", "x [cm]", z_lo, z_hi, -kPadCm, g.WidthX() + kPadCm};
    case View::kZY: return {"z [cm]", "y [cm]", z_lo, z_hi, -kPadCm, g.WidthY() + kPadCm};
    case View::kXY: break;
  }
  return {"x [cm]", "y [cm]", -kPadCm, g.WidthX() + kPadCm, -kPadCm, g.WidthY() + kPadCm};
}

// Horizontal and vertical coordinates of hit h in view v, cm.
std::pair<double, double> Project(View v, const Geometry& g, const Hit& h) {
  switch (v) {
    case View::kZX: return {g.Z(h.k), g.X(h.i)};
    case View::kZY: return {g.Z(h.k), g.Y(h.j)};
    case View::kXY: break;
  }
  return {g.X(h.i), g.Y(h.j)};
}

plot::Figure ProjectionFigure(View v, const Event& event, const Geometry& g,
                              const EventReco& reco, const std::vector<int>& track_of_hit,
                              const EventDisplayConfig& config, bool legend) {
  const ViewAxes a = AxesOf(v, g);
  const int width = v == View::kXY ? config.xy_width_px : config.projection_width_px;
  const int height = config.projection_height_px;
  static const char* kTitles[] = {"z\u2013x projection", "z\u2013y projection",
                                  "x\u2013y projection"};
  plot::Figure fig(kTitles[static_cast<int>(v)], width, height);
  plot::Panel& p = fig.AddPanel();
  p.x = {a.x_label, a.x_lo, a.x_hi};
  p.y = {a.y_label, a.y_lo, a.y_hi};
  p.legend = legend ? plot::LegendPosition::kTopRight : plot::LegendPosition::kNone;

  // Detector outline: the active area, layers from the first to the last.
  const double z0 = g.Z(0) - g.layer_pitch_cm / 2, z1 = g.Z(g.n_layers - 1) + g.layer_pitch_cm / 2;
  plot::Curve outline;
  outline.color = plot::kGray;
  outline.width = 1.2;
  const double h_lo = v == View::kXY ? 0.0 : z0, h_hi = v == View::kXY ? g.WidthX() : z1;
  const double v_hi = v == View::kZY || v == View::kXY ? g.WidthY() : g.WidthX();
  outline.x = {h_lo, h_hi, h_hi, h_lo, h_lo};
  outline.y = {0, 0, v_hi, v_hi, 0};
  p.curves.push_back(outline);

  // Marker half-width: half a pad at the panel's scale (at least 1.3 px to stay visible).
  const double px_per_cm = std::min((width - kMarginsX) / (a.x_hi - a.x_lo),
                                     (height - kMarginsY) / (a.y_hi - a.y_lo));
  const double half = std::max(1.3, 0.5 * g.pad_pitch_cm * px_per_cm);
  std::array<plot::Graph, 3> by_threshold;
  plot::Graph track_hits;
  int n_threshold[3] = {0, 0, 0}, n_track = 0;
  for (size_t h = 0; h < event.hits.size(); ++h) {
    const Hit& hit = event.hits[h];
    const auto [x, y] = Project(v, g, hit);
    const int t = std::clamp<int>(hit.threshold, 1, 3) - 1;
    plot::Graph& graph = track_of_hit[h] >= 0 ? track_hits : by_threshold[t];
    graph.x.push_back(x);
    graph.y.push_back(y);
    ++(track_of_hit[h] >= 0 ? n_track : n_threshold[t]);
  }
  for (int t = 0; t < 3; ++t) {
    plot::Graph& graph = by_threshold[t];
    graph.color = config.threshold_colors[t];
    graph.marker = plot::Marker::kSquare;
    graph.marker_size = half;
    graph.label = "threshold " + std::to_string(t + 1) + " (" + std::to_string(n_threshold[t]) +
                  " hits)";
    p.graphs.push_back(graph);
  }
  track_hits.color = config.track_color;
  track_hits.marker = plot::Marker::kSquare;
  track_hits.marker_size = half;
  track_hits.label = "HT track hits (" + std::to_string(n_track) + ")";
  p.graphs.push_back(track_hits);

  // Fitted lines over each track's layers.
  for (size_t t = 0; t < reco.tracks.size(); ++t) {
    const Track& track = reco.tracks[t];
    const double za = g.Z(track.first_layer), zb = g.Z(track.last_layer);
    plot::Graph line;
    line.color = config.track_color;
    line.marker = plot::Marker::kNone;
    line.line = true;
    for (double z : {za, zb}) {
      const double x = track.fit.x.At(z), y = track.fit.y.At(z);
      line.x.push_back(v == View::kXY ? x : z);
      line.y.push_back(v == View::kZX ? x : y);
    }
    if (t == 0) line.label = "fitted tracks (" + std::to_string(reco.tracks.size()) + ")";
    p.graphs.push_back(line);
  }
  return fig;
}

plot::Figure AccumulatorFigure(const HoughAccumulator& acc, const HoughBinning& b,
                               const EventReco& reco, std::span<const HoughPeak> peaks,
                               const EventDisplayConfig& config) {
  plot::Figure fig("(\u03b8, \u03c1) accumulator of the (z, x) transform",
                   config.accumulator_width_px, config.projection_height_px);
  plot::Panel& p = fig.AddPanel();
  const double deg = 180.0 / std::numbers::pi;
  const double half_step = 0.5 * (b.n_theta() > 1 ? b.Theta(1) - b.Theta(0) : 0.0) * deg;
  // Show the ρ rows that hold entries (a few bins of margin): the rest of the axis is empty.
  int b_lo = acc.n_rho, b_hi = -1, max_count = 0;
  for (int i = 0; i < acc.n_theta; ++i) {
    for (int r = 0; r < acc.n_rho; ++r) {
      const int c = acc.Count(i, r);
      if (c == 0) continue;
      b_lo = std::min(b_lo, r);
      b_hi = std::max(b_hi, r);
      max_count = std::max(max_count, c);
    }
  }
  if (b_hi < 0) {  // empty accumulator (no MIP candidates)
    b_lo = 0;
    b_hi = std::max(0, acc.n_rho - 1);
  }
  b_lo = std::max(0, b_lo - 3);
  b_hi = std::min(acc.n_rho - 1, b_hi + 3);
  plot::HeatMap h;
  h.nx = acc.n_theta;
  h.ny = b_hi - b_lo + 1;
  h.x_lo = b.Theta(0) * deg - half_step;
  h.x_hi = h.x_lo + 2 * half_step * acc.n_theta;
  h.y_lo = b.rho_min() + b_lo * b.rho_bin();
  h.y_hi = b.rho_min() + (b_hi + 1) * b.rho_bin();
  h.z_min = 0;
  h.z_max = std::max(1, max_count);
  h.z_label = "entries (MIP candidates)";
  h.skip_nan = true;  // empty bins stay white
  h.values.assign(static_cast<size_t>(h.nx) * h.ny, plot::kAuto);
  for (int r = b_lo; r <= b_hi; ++r) {
    for (int i = 0; i < acc.n_theta; ++i) {
      const int c = acc.Count(i, r);
      if (c > 0) h.values[static_cast<size_t>(r - b_lo) * h.nx + i] = c;
    }
  }
  p.heatmap = h;
  p.x = {"\u03b8 [\u00b0]", h.x_lo, h.x_hi};
  p.y = {"\u03c1 [cm]", h.y_lo, h.y_hi};
  p.legend = plot::LegendPosition::kTopRight;

  plot::Graph candidates, accepted;
  candidates.color = plot::kBlack;
  candidates.marker = plot::Marker::kDiamond;
  candidates.marker_size = 2.6;
  candidates.label = "peaks \u2265 min votes (" + std::to_string(peaks.size()) + ")";
  for (const HoughPeak& peak : peaks) {
    candidates.x.push_back(b.Theta(peak.theta_index) * deg);
    candidates.y.push_back(b.RhoCentre(peak.rho_bin));
  }
  accepted.color = config.track_color;
  accepted.marker = plot::Marker::kCircle;
  accepted.marker_size = 5.0;
  accepted.label = "HT tracks (" + std::to_string(reco.tracks.size()) + ")";
  for (const Track& t : reco.tracks) {
    accepted.x.push_back(t.theta * deg);
    accepted.y.push_back(t.rho_cm);
  }
  p.graphs.push_back(candidates);
  p.graphs.push_back(accepted);  // on top
  return fig;
}

}  // namespace

std::vector<int> TrackOfHit(const Event& event, const EventReco& reco) {
  std::vector<int> out(event.hits.size(), -1);
  for (size_t t = 0; t < reco.tracks.size(); ++t) {
    for (const int c : reco.TrackClusters(static_cast<int>(t))) {
      const Cluster& cl = reco.clusters[c];
      for (int k = cl.hit_begin; k < cl.hit_end; ++k) {
        out[reco.clusters.hit_index[k]] = static_cast<int>(t);
      }
    }
  }
  return out;
}

std::string EventDisplaySvg(const Event& event, const Geometry& geometry, const EventReco& reco,
                            const HoughAccumulator* accumulator, const HoughBinning* binning,
                            std::span<const HoughPeak> peaks, const EventDisplayConfig& config) {
  const std::vector<int> track_of_hit = TrackOfHit(event, reco);
  const plot::Figure zx =
      ProjectionFigure(View::kZX, event, geometry, reco, track_of_hit, config, true);
  const plot::Figure zy =
      ProjectionFigure(View::kZY, event, geometry, reco, track_of_hit, config, false);
  const plot::Figure xy =
      ProjectionFigure(View::kXY, event, geometry, reco, track_of_hit, config, false);
  std::vector<const plot::Figure*> figures = {&zx, &zy, &xy};
  std::optional<plot::Figure> hough;
  if (config.show_accumulator && accumulator && binning) {
    hough = AccumulatorFigure(*accumulator, *binning, reco, peaks, config);
    figures.push_back(&*hough);
  }
  return plot::GridSvg(figures, 2, config.title);
}

std::string EventDisplaySvg(const Event& event, const Geometry& geometry, const EventReco& reco,
                            const RecoDiagnostics* diagnostics, const EventDisplayConfig& config) {
  if (!diagnostics || !diagnostics->zx_binning) {
    return EventDisplaySvg(event, geometry, reco, nullptr, nullptr, {}, config);
  }
  return EventDisplaySvg(event, geometry, reco, &diagnostics->zx_accumulator,
                         &*diagnostics->zx_binning, diagnostics->zx_peaks, config);
}

std::string DisplayEvent(const Event& event, const Geometry& geometry,
                         const RecoConfig& reco_config, const EventDisplayConfig& config) {
  RecoScratch scratch;
  EventReco reco;
  RecoDiagnostics diagnostics;
  ReconstructEvent(event, geometry, reco_config, &scratch, &reco, &diagnostics);
  return EventDisplaySvg(event, geometry, reco, &diagnostics, config);
}

}  // namespace sdhcal::report
