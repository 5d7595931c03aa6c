// The layout of a figure that cannot collide (issue 34, part 3): every text of a figure is
// placed through one Occupancy, which refuses a box that touches one already taken, and the
// blocks inside a frame (notes, legend) go where they cover no data point, with more headroom
// on an automatic y axis when no place is free. Internal to plot/ (Figure::ToSvg uses it);
// sizes come from the text model of plot/text_metrics.h, which tests/browser/ checks.
#pragma once

#include <string>
#include <vector>

#include "plot/plot.h"
#include "plot/svg_elements.h"
#include "plot/text_metrics.h"

namespace sdhcal::plot::layout {

struct Point {
  double x = 0, y = 0;  ///< px
};

/// The text boxes already placed in one figure.
class Occupancy {
 public:
  /// True when `box` keeps at least `gap` px from every box taken so far.
  bool Free(const TextBox& box, double gap = 1.0) const;
  void Take(const TextBox& box) { taken_.push_back(box); }
  /// Takes `box` and returns true when it is free; else leaves everything as it was.
  bool TryTake(const TextBox& box, double gap = 1.0);

 private:
  std::vector<TextBox> taken_;
};

/// Points (px) along everything panel `p` draws inside `box`'s frame: histogram outlines,
/// curves, graph markers and error bars, about every 3 px. Points outside the frame are left
/// out (they are not drawn).
std::vector<Point> DataPoints(const Panel& p, const svg::PanelBox& box);

/// The horizontal offsets (px) of the graphs of `p` so that no two markers of different
/// graphs sit within a marker's size of each other: graphs whose markers coincide with an
/// earlier graph's are spread symmetrically by one marker size, or by the points' x spacing
/// over their number when that is smaller; the others keep 0.
std::vector<double> DodgeOffsets(const Panel& p, const svg::PanelBox& box);

/// A block of lines (notes, or a legend) to put inside a frame.
struct Block {
  double width = 0, height = 0;  ///< px
};

/// Where blocks go inside a frame: the first of the candidate positions (the preferred
/// corner first, then the other corners, the middles of the top, bottom, left and right
/// sides, then every position of an 8 px grid) that covers no point of `data` (within 3 px)
/// and no box of `taken`. Returns false (and the named candidate covering the fewest points
/// in *where) when none is free.
bool PlaceBlock(const Block& b, LegendPosition preferred, const svg::PanelBox& box,
                const std::vector<Point>& data, const Occupancy& taken, TextBox* where);

/// The title of a figure broken into at most two lines of `font_px` that fit `max_px` (at a
/// "; ", ", " or space nearest the middle; a line still too wide is shortened with "…").
std::vector<std::string> WrapTitle(const std::string& title, double max_px, double font_px);

}  // namespace sdhcal::plot::layout
