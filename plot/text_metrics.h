// How much room a text of the figures takes, estimated without a browser: the figures are
// written at generation time and must be laid out (titles wrapped, legends placed, tick labels
// thinned) before anyone renders them. The model is DejaVu Sans's advance widths (the first
// font of the figures' font list, the one Debian's Chromium draws with), rounded up, so that
// a text is never wider than estimated; the fallbacks (Helvetica, Arial) are narrower.
// tests/browser/ checks the estimate against what Chromium draws.
#pragma once

#include <string>

namespace sdhcal::plot {

/// Estimated advance width in px of the UTF-8 `text` at `font_px` (bold: font-weight bold).
/// Never smaller than DejaVu Sans's width; a character outside the table counts 1 em.
double TextWidth(const std::string& text, double font_px, bool bold = false);

/// The box a text occupies (px): its advance width, and vertically DejaVu Sans's ascent and
/// descent around the baseline (0.93 em above, 0.24 em below), which is the box a browser's
/// getBoundingClientRect gives.
struct TextBox {
  double left = 0, top = 0, right = 0, bottom = 0;
  bool Overlaps(const TextBox& o, double gap = 0) const {
    return left < o.right + gap && o.left < right + gap && top < o.bottom + gap &&
           o.top < bottom + gap;
  }
  bool Contains(double x, double y) const {
    return x > left && x < right && y > top && y < bottom;
  }
};
inline constexpr double kAscentEm = 0.93;
inline constexpr double kDescentEm = 0.24;

/// The box of `text` drawn at (x, baseline) with text-anchor `anchor` ("start", "middle",
/// "end"), unrotated.
TextBox TextBoxAt(double x, double baseline, const std::string& text, double font_px,
                  const char* anchor = "start", bool bold = false);

/// `text` shortened at its end with "…" until TextWidth fits `max_px` (the whole text when
/// it fits; "…" alone when nothing else does).
std::string ShortenToWidth(const std::string& text, double max_px, double font_px,
                           bool bold = false);

}  // namespace sdhcal::plot
