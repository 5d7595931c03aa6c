// The toolkit's one SVG plotting module: every figure (energy report, efficiency maps,
// comparisons) is a Figure of vertically stacked Panels sharing the x axis. A panel holds
// histograms, graphs with error bars, sampled curves, reference lines, a legend, text notes,
// or a heat map with its colour bar. One style: sans-serif text, the palette below, labelled
// axes with units, 1-2-5 ticks thinned until their labels cannot collide. The layout
// (plot/layout.h) places every text so that none touches another, titles wrapped to the
// width, notes and legends where they cover no data; data are cut at the frame, an error bar
// cut there ends in an arrow. Output is deterministic text (fixed 2-decimal coordinates).
// Each element has its renderer in svg_elements.h; plot/ depends on the standard library only.
#pragma once

#include <cmath>
#include <deque>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace sdhcal::plot {

/// The palette, in the order series should use it (colour-blind friendly), plus black/grey.
inline const std::vector<std::string>& Palette() {
  static const std::vector<std::string> p = {"#0072b2", "#d55e00", "#009e73", "#cc79a7",
                                             "#e69f00", "#56b4e9", "#f0e442", "#000000"};
  return p;
}
inline constexpr const char* kBlue = "#0072b2";
inline constexpr const char* kVermillion = "#d55e00";
inline constexpr const char* kGreen = "#009e73";
inline constexpr const char* kMagenta = "#cc79a7";
inline constexpr const char* kRed = "#c0392b";
inline constexpr const char* kOrange = "#e69f00";
inline constexpr const char* kBlack = "#000000";
inline constexpr const char* kGray = "#777777";

inline constexpr double kAuto = std::numeric_limits<double>::quiet_NaN();

/// An axis. The label carries the unit, e.g. "E_beam [GeV]". A NaN limit is taken from the
/// data with 5 % padding (and 1-2-5 rounding).
struct Axis {
  std::string label;
  double min = kAuto;
  double max = kAuto;
  bool log = false;           ///< logarithmic (positive data only; decade ticks)
  bool include_zero = false;  ///< auto range reaches 0
};

enum class Marker { kNone, kCircle, kSquare, kTriangle, kDiamond };

/// Points with optional error bars (y_err, x_err empty or one per point). y_err_outer, if
/// given, is drawn as a second, wider-capped bar behind y_err (e.g. stat ⊕ syst around stat).
struct Graph {
  std::vector<double> x, y, y_err, x_err, y_err_outer;
  std::string label;  ///< legend entry ("" = none)
  std::string color = kBlack;
  Marker marker = Marker::kCircle;
  bool line = false;    ///< join the points
  bool dashed = false;
  double marker_size = 3.6;  ///< marker radius (half-width), px
};

/// A sampled curve (polyline), e.g. a fitted function.
struct Curve {
  std::vector<double> x, y;
  std::string label;
  std::string color = kBlack;
  bool dashed = false;
  double width = 1.8;  ///< stroke width, px
};

/// A histogram drawn as a step outline: equal bins over [lo, hi).
struct Hist {
  double lo = 0, hi = 1;
  std::vector<double> counts;
  std::string label;
  std::string color = kBlack;
  bool filled = false;  ///< translucent fill under the outline
  bool errors = false;  ///< Poisson error bars (√N per bin: counts are events)
};

/// A horizontal reference line at y (e.g. 0 in a relative-difference panel).
struct HLine {
  double y = 0;
  std::string color = kGray;
  bool dashed = true;
};

/// A heat map over [x_lo, x_hi) × [y_lo, y_hi) with nx × ny cells; values row-major
/// (index iy · nx + ix, iy = 0 at y_lo). NaN cells are drawn as "no data" (light grey).
struct HeatMap {
  int nx = 0, ny = 0;
  double x_lo = 0, x_hi = 1, y_lo = 0, y_hi = 1;
  std::vector<double> values;
  double z_min = kAuto, z_max = kAuto;  ///< colour-scale limits (NaN: from the data)
  std::string z_label;                 ///< colour-bar label with unit
  bool skip_nan = false;  ///< true: NaN cells are not drawn (the background shows through)
};

enum class LegendPosition { kTopRight, kTopLeft, kBottomRight, kBottomLeft, kNone };

struct Panel {
  Axis x, y;
  std::vector<Hist> hists;
  std::vector<Curve> curves;
  std::vector<Graph> graphs;
  std::vector<HLine> hlines;
  std::optional<HeatMap> heatmap;
  /// Text lines (fit results, …) in a block placed, like the legend, where it covers no data
  /// (top-left preferred).
  std::vector<std::string> notes;
  /// The preferred corner of the legend; it goes to another corner or side when that one
  /// would cover data, and the y axis gets headroom (when automatic) when all would.
  LegendPosition legend = LegendPosition::kTopRight;
  /// Offset graphs whose markers coincide (e.g. two methods at the same beam energies)
  /// sideways by one marker size, so that neither hides the other. Off for maps, where a
  /// marker's position is the measurement.
  bool dodge = false;
  double height_weight = 1.0;  ///< share of the figure height among stacked panels
};

/// A figure: a title and panels stacked top to bottom. With several panels the x range is
/// shared and only the bottom panel shows x tick labels and the x label.
class Figure {
 public:
  explicit Figure(std::string title = "", int width_px = 640, int height_px = 480)
      : title_(std::move(title)), width_(width_px), height_(height_px) {}

  /// Adds a panel below the existing ones and returns it for filling (the reference stays
  /// valid when more panels are added).
  Panel& AddPanel(double height_weight = 1.0);
  Panel& panel(size_t i) { return panels_[i]; }
  size_t num_panels() const { return panels_.size(); }
  int width() const { return width_; }    ///< px
  int height() const { return height_; }  ///< px

  /// The SVG document (standalone, with an XML declaration-free <svg> root so that it can
  /// also be inlined into HTML). Files are written by report/figure_file.h (SaveFigure).
  std::string ToSvg() const;

 private:
  std::string title_;
  int width_, height_;
  std::deque<Panel> panels_;  // deque: references from AddPanel stay valid
};

/// Several figures in one SVG document, row by row with `columns` per row (each cell as large
/// as its figure; a row is as tall as its tallest figure), under an optional bold title.
/// Each figure keeps its own axes (e.g. the projections of an event display).
std::string GridSvg(const std::vector<const Figure*>& figures, int columns,
                    const std::string& title = "");

/// Escapes &, <, > and quotes for SVG/HTML text.
std::string EscapeXml(const std::string& text);

/// 1-2-5 tick positions covering [lo, hi] with about `target` ticks.
std::vector<double> NiceTicks(double lo, double hi, int target = 6);

/// Short tick label: "%g" with enough digits for the tick spacing.
std::string TickLabel(double value, double step);

/// Colour of z in [0, 1] on the heat-map scale (a perceptual blue-green-yellow ramp), "#rrggbb".
std::string ColorScale(double z);

}  // namespace sdhcal::plot
