// The SVG renderers of one element each (histogram, curve, graph, heat map, colour bar,
// frame and ticks, notes, legend), used by Figure::ToSvg (plot/plot.h). Internal to plot/.
#pragma once

#include <string>

#include "plot/plot.h"
#include "plot/plot_axes.h"

namespace sdhcal::plot::svg {

/// Fixed 2-decimal coordinate text.
std::string Num(double v);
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
/// The colour bar with its ticks and label in the right margin (outside the clip).
void AppendColorBar(std::string& s, const HeatMap& h, const PanelBox& box);
/// Step outlines of the histograms.
void AppendHists(std::string& s, const std::vector<Hist>& hists, const PanelBox& box);
/// Polylines of the curves (non-finite points, and non-positive ones on a log y axis, skipped).
void AppendCurves(std::string& s, const std::vector<Curve>& curves, const PanelBox& box);
/// Horizontal reference lines across the panel.
void AppendHLines(std::string& s, const std::vector<HLine>& lines, const PanelBox& box);
/// Graphs: optional joining line, error bars and markers.
void AppendGraphs(std::string& s, const std::vector<Graph>& graphs, const PanelBox& box);
/// The frame, the x ticks (labels and the x title only when `x_labels`), the y ticks and title.
void AppendFrame(std::string& s, const Axis& x, const Axis& y, const std::string& x_title,
                 bool x_labels, const PanelBox& box);
/// The notes (top-left) and the legend of the labelled hists, curves and graphs.
void AppendNotesAndLegend(std::string& s, const Panel& p, const PanelBox& box);

}  // namespace sdhcal::plot::svg
