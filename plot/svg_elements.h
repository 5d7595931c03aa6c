// The SVG renderers of one element each (histogram, curve, graph, heat map, colour bar,
// frame and ticks), used by Figure::ToSvg (plot/plot.h); notes and legend are in
// svg_legend.h. Internal to plot/.
#pragma once

#include <string>

#include "plot/plot.h"
#include "plot/plot_axes.h"
#include "plot/text_metrics.h"

namespace sdhcal::plot::layout {
class Occupancy;
}

namespace sdhcal::plot::svg {

/// The stroke-dasharray attribute of a dashed line ("" when solid).
std::string Dash(bool dashed);
/// Fixed 2-decimal coordinate text.
std::string Num(double v);
/// Px the clip of a panel reaches beyond its frame: a marker on the frame is drawn whole.
inline constexpr double kClipMargin = 5.0;

/// A <text> element (escaped); `extra` is appended inside the tag.
std::string Text(double x, double y, const std::string& text, int size,
                 const char* anchor = "start", const std::string& extra = "");
/// A marker of radius (half-width) r at (x, y) px.
void AppendMarker(std::string& s, Marker m, double x, double y, const std::string& color,
                  double r = 3.6);

/// Where one panel is drawn: the data-to-pixel transforms and its pixel box.
struct PanelBox {
  axes::Transform tx, ty;
  double left = 0, top = 0, width = 0, height = 0;  ///< px
  double y_lo = 0, y_hi = 1;                        ///< resolved y range (data)
  bool log_y = false;
};

/// The heat-map cells (inside the clip).
void AppendHeatMapCells(std::string& s, const HeatMap& h, const PanelBox& box);
/// The colour bar with its ticks and label in the right margin (outside the clip); labels
/// that would touch a taken box are left out.
void AppendColorBar(std::string& s, const HeatMap& h, const PanelBox& box,
                    layout::Occupancy& taken);
/// Step outlines of the histograms, cut at the frame, with their Poisson bars when asked.
void AppendHists(std::string& s, const std::vector<Hist>& hists, const PanelBox& box);
/// Polylines of the curves cut at the frame (non-finite points, and non-positive ones on a
/// log y axis, skipped).
void AppendCurves(std::string& s, const std::vector<Curve>& curves, const PanelBox& box);
/// Horizontal reference lines across the panel (those outside the y range left out).
void AppendHLines(std::string& s, const std::vector<HLine>& lines, const PanelBox& box);
/// Graphs: optional joining line, error bars and markers, graph g shifted by dx[g] px (empty:
/// none). An error bar cut by the frame ends in an arrow at the frame; a point beyond the
/// frame's y range is drawn as an arrow on the frame.
void AppendGraphs(std::string& s, const std::vector<Graph>& graphs, const PanelBox& box,
                  const std::vector<double>& dx = {});
/// The frame, the x ticks (labels and the x title only when `x_labels`), the y ticks and
/// title. A tick label that would touch a taken box is left out; the y title goes left of
/// the widest y tick label, shrunk or shortened to the panel's height.
void AppendFrame(std::string& s, const Axis& x, const Axis& y, const std::string& x_title,
                 bool x_labels, const PanelBox& box, layout::Occupancy& taken);

}  // namespace sdhcal::plot::svg
