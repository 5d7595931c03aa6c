#include "plot/text_metrics.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <vector>

namespace sdhcal::plot {
namespace {

// DejaVu Sans Book and Bold advance widths of ASCII 32-126 in 1/1000 em, measured in Chromium
// (the width of "H?H" minus that of "HH" at 1000 px; '.' rounded up to the font's 318).
constexpr int16_t kAsciiBook[95] = {
    318, 401, 460, 838, 636, 950, 780, 275, 390, 390, 500, 838, 318, 361, 318, 337, 636, 636, 636,
    636, 636, 636, 636, 636, 636, 636, 337, 337, 838, 838, 838, 531, 1000, 684, 686, 698, 770, 632,
    575, 775, 752, 295, 295, 656, 557, 863, 748, 787, 603, 787, 695, 635, 611, 732, 684, 989, 685,
    611, 685, 390, 337, 390, 838, 500, 500, 613, 635, 550, 635, 615, 352, 635, 634, 278, 278, 579,
    278, 974, 634, 612, 635, 635, 411, 521, 392, 634, 592, 818, 592, 592, 525, 636, 337, 636, 838};
constexpr int16_t kAsciiBold[95] = {
    348, 456, 521, 838, 696, 1002, 872, 306, 457, 457, 523, 838, 380, 415, 380, 365, 696, 696, 696,
    696, 696, 696, 696, 696, 696, 696, 400, 400, 838, 838, 838, 580, 1000, 774, 762, 734, 830, 683,
    683, 821, 837, 372, 372, 775, 637, 995, 837, 850, 733, 850, 770, 720, 682, 812, 774, 1103, 771,
    724, 725, 457, 365, 457, 838, 500, 500, 675, 716, 593, 716, 678, 435, 716, 712, 343, 343, 665,
    343, 1042, 712, 687, 716, 716, 493, 595, 478, 712, 652, 924, 645, 652, 582, 712, 365, 712, 838};

struct Glyph {
  uint32_t code;
  int16_t book, bold;
};
// The non-ASCII characters the figures use (Greek, maths, super/subscripts), sorted by code.
constexpr Glyph kOther[] = {
    {0x00B0, 500, 500},   {0x00B1, 838, 838},   {0x00B2, 401, 438},   {0x00B3, 401, 438},
    {0x00B7, 318, 380},   {0x00B9, 401, 438},   {0x00BD, 969, 1035},  {0x00D7, 838, 838},
    {0x00E0, 613, 675},   {0x00E8, 615, 678},   {0x00E9, 615, 678},   {0x00F6, 612, 687},
    {0x00FC, 634, 712},   {0x0394, 684, 774},   {0x03A3, 632, 683},   {0x03A9, 764, 850},
    {0x03B1, 659, 687},   {0x03B2, 638, 716},   {0x03B3, 592, 681},   {0x03B4, 612, 687},
    {0x03B5, 541, 557},   {0x03B7, 634, 712},   {0x03B8, 612, 687},   {0x03BB, 592, 633},
    {0x03BC, 636, 736},   {0x03C0, 602, 791},   {0x03C1, 635, 716},   {0x03C3, 634, 779},
    {0x03C4, 602, 638},   {0x03C6, 660, 782},   {0x03C7, 578, 645},   {0x03C9, 837, 869},
    {0x2013, 500, 500},   {0x2014, 1000, 1000}, {0x2026, 1000, 1000}, {0x2032, 227, 264},
    {0x207B, 528, 528},   {0x2080, 401, 438},   {0x2081, 401, 438},   {0x2082, 401, 438},
    {0x2083, 401, 438},   {0x2192, 838, 838},   {0x2212, 838, 838},   {0x221A, 637, 667},
    {0x221E, 833, 833},   {0x222B, 521, 610},   {0x2248, 838, 838},   {0x2260, 838, 838},
    {0x2264, 838, 838},   {0x2265, 838, 838},   {0x2295, 838, 838}};
constexpr int kUnknownMilliEm = 1000;
// Rounding up: sub-pixel positioning and hinting may widen a text by a few per cent.
constexpr double kSafety = 1.04;

// The next code point of UTF-8 `s` at `i` (advanced past it); a stray byte counts as one.
uint32_t NextCodePoint(const std::string& s, size_t& i) {
  const auto byte = [&](size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char c = byte(i);
  int extra = c < 0x80 ? 0 : (c >> 5) == 6 ? 1 : (c >> 4) == 14 ? 2 : (c >> 3) == 30 ? 3 : 0;
  if (i + extra >= s.size()) extra = 0;
  uint32_t cp = extra == 0 ? c : c & (0x3F >> extra);
  for (int k = 1; k <= extra; ++k) cp = (cp << 6) | (byte(i + k) & 0x3F);
  i += 1 + extra;
  return cp;
}

int MilliEm(uint32_t cp, bool bold) {
  if (cp >= 32 && cp < 127) return (bold ? kAsciiBold : kAsciiBook)[cp - 32];
  const Glyph* end = kOther + sizeof kOther / sizeof kOther[0];
  const Glyph* g =
      std::lower_bound(kOther, end, cp, [](const Glyph& a, uint32_t c) { return a.code < c; });
  if (g != end && g->code == cp) return bold ? g->bold : g->book;
  return kUnknownMilliEm;
}

}  // namespace

double TextWidth(const std::string& text, double font_px, bool bold) {
  double milli = 0;
  for (size_t i = 0; i < text.size();) milli += MilliEm(NextCodePoint(text, i), bold);
  return milli / 1000.0 * font_px * kSafety;
}

TextBox TextBoxAt(double x, double baseline, const std::string& text, double font_px,
                  const char* anchor, bool bold) {
  const double w = TextWidth(text, font_px, bold);
  const double left = std::strcmp(anchor, "middle") == 0 ? x - w / 2
                      : std::strcmp(anchor, "end") == 0  ? x - w
                                                         : x;
  return {left, baseline - kAscentEm * font_px, left + w, baseline + kDescentEm * font_px};
}

std::string ShortenToWidth(const std::string& text, double max_px, double font_px, bool bold) {
  if (TextWidth(text, font_px, bold) <= max_px) return text;
  // Cut at code-point boundaries, from the end.
  std::vector<size_t> starts;
  for (size_t i = 0; i < text.size();) {
    starts.push_back(i);
    NextCodePoint(text, i);
  }
  for (size_t n = starts.size(); n-- > 0;) {
    std::string s = text.substr(0, starts[n]);
    while (!s.empty() && s.back() == ' ') s.pop_back();
    s += "…";
    if (TextWidth(s, font_px, bold) <= max_px) return s;
  }
  return "…";
}

}  // namespace sdhcal::plot
