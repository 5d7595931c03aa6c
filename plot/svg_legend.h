// The notes and the legend of a panel: their sizes, for the layout to place them
// (plot/layout.h), and their SVG in the boxes it chose. Internal to plot/.
#pragma once

#include <string>

#include "plot/plot.h"
#include "plot/svg_elements.h"
#include "plot/text_metrics.h"

namespace sdhcal::plot::svg {

/// The boxes of a panel's notes and legend, as placed (plot/layout.h).
struct PanelBlocks {
  bool notes = false, legend = false;
  TextBox notes_box, legend_box;
};
/// Sizes (px) of the notes block and the legend of `p` whose lines fit `max_width_px`.
double NotesWidth(const Panel& p, double max_width_px);
double NotesHeight(const Panel& p);
double LegendWidth(const Panel& p, double max_width_px);
double LegendHeight(const Panel& p);
/// The notes and the legend of the labelled hists, curves and graphs, in their boxes.
void AppendNotesAndLegend(std::string& s, const Panel& p, const PanelBlocks& blocks,
                          double max_width_px);

}  // namespace sdhcal::plot::svg
