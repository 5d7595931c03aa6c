// Event display of one reconstructed event (paper figs. 2, 3, 5, 6): the z–x, z–y and x–y
// projections of the hits inside the detector outline (cm), hits coloured by threshold, the
// hits of HT tracks in red with their fitted lines, and the (θ, ρ) accumulator of the first
// Hough transform with its peaks marked.
#pragma once

#include <array>
#include <span>
#include <string>

#include "core/event.h"
#include "core/geometry.h"
#include "reco/hough_accumulator.h"
#include "reco/hough_binning.h"
#include "reco/hough_peaks.h"
#include "reco/reco_config.h"
#include "reco/reconstruct_event.h"
#include "plot/plot.h"

namespace sdhcal::report {

struct EventDisplayConfig {
  std::string title;  ///< figure title (the tool puts run, event, particle and energy here)
  /// Hit colours by highest threshold 1, 2, 3: Okabe–Ito orange, blue and black, which
  /// colour-blind readers tell apart and which stay light, mid and dark in grey print (the
  /// two blues of before issue 34 did neither).
  std::array<std::string, 3> threshold_colors = {"#e69f00", "#0072b2", "#000000"};
  /// Colour of the hits of HT tracks and their fitted lines (red, as in the paper's figs.).
  std::string track_color = plot::kRed;
  int projection_width_px = 560;   ///< z–x and z–y figures
  int projection_height_px = 440;
  int xy_width_px = 470;           ///< x–y figure (about square in cm)
  int accumulator_width_px = 560;  ///< (θ, ρ) heat map with its colour bar
  bool show_accumulator = true;
};

/// The hits of event `reco` belongs to that lie in a track's clusters: per hit of
/// `event.hits` the index of its track, or −1.
std::vector<int> TrackOfHit(const Event& event, const EventReco& reco);

/// The display as one SVG document: z–x and z–y on top, x–y and the accumulator below.
/// `accumulator` and `binning` are the first (z, x) transform of the event and `peaks` the
/// candidate peaks found in it (RecoDiagnostics::zx_accumulator, zx_binning and zx_peaks of
/// ReconstructEvent; peaks may be empty). With a null accumulator, or
/// show_accumulator = false, the heat map is left out. Units: cm; θ is shown in degrees.
std::string EventDisplaySvg(const Event& event, const Geometry& geometry, const EventReco& reco,
                            const HoughAccumulator* accumulator, const HoughBinning* binning,
                            std::span<const HoughPeak> peaks, const EventDisplayConfig& config);

/// The same with the accumulator, binning and peaks taken from ReconstructEvent's
/// diagnostics output (null: no heat map).
std::string EventDisplaySvg(const Event& event, const Geometry& geometry, const EventReco& reco,
                            const RecoDiagnostics* diagnostics, const EventDisplayConfig& config);

/// Reconstructs `event` with `reco_config` (collecting its diagnostics) and returns its
/// display.
std::string DisplayEvent(const Event& event, const Geometry& geometry,
                         const RecoConfig& reco_config, const EventDisplayConfig& config);

}  // namespace sdhcal::report
