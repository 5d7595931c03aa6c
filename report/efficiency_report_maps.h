// The per-ASIC efficiency map of one layer as SVG (`sdhcal effmap`, issue 34): square cells
// on the ASIC grid, each coloured by its ε on a fixed 0–1 scale, with the four states the
// legend names: measured, masked (fewer crossings than the minimum: hatched grey, the ratio
// of a handful of tracks is 0 or 1 by chance), no crossing (white) and dead (black with a
// white cross: excluded by the config, its crossings counted apart). plot::HeatMap has one
// "no data" state only, so the map is drawn here.
#pragma once

#include <string>

#include "reco/layer_efficiency.h"

namespace sdhcal::report {

struct AsicMapStyle {
  int cell_px = 40;          ///< side of one (square) ASIC cell, px
  bool counts = true;        ///< print ε and the number of counted crossings in each cell
  bool legend = true;        ///< colour bar and the legend of the cell states on the right
  bool axis_titles = true;   ///< "ASIC column (i / 8)" and "ASIC row (j / 8)"
  std::string title;         ///< bold, above the map ("" = none)
};

/// The map of layer `k` of `map` (0-based) as a standalone <svg> (it also inlines into HTML).
/// ASIC column = i / 8 runs left to right and row = j / 8 bottom to top, as in x–y views.
std::string AsicMapSvg(const EfficiencyMap& map, int k, const AsicMapStyle& style);

/// The legend alone (colour bar 0–1 and the cell states), for a page of small maps.
std::string AsicMapLegendSvg(int min_tracks);

}  // namespace sdhcal::report
