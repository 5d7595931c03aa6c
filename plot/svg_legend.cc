#include "plot/svg_legend.h"

#include <algorithm>
#include <vector>

#include "plot/text_metrics.h"

namespace sdhcal::plot::svg {
namespace {

constexpr int kLegendFont = 11;  ///< px, legend entries and notes

struct LegendEntry {
  std::string label, color;
  int kind;  // 0 line, 1 dashed line, 2 marker, 3 box
  Marker marker;
};

std::vector<LegendEntry> LegendEntries(const Panel& p) {
  std::vector<LegendEntry> entries;
  for (const auto& h : p.hists) {
    if (!h.label.empty()) entries.push_back({h.label, h.color, 3, Marker::kNone});
  }
  for (const auto& c : p.curves) {
    if (!c.label.empty()) entries.push_back({c.label, c.color, c.dashed ? 1 : 0, Marker::kNone});
  }
  for (const auto& g : p.graphs) {
    if (g.label.empty()) continue;
    // A joined graph without markers (e.g. fitted lines) shows as a line sample.
    const bool line_only = g.marker == Marker::kNone && g.line;
    entries.push_back({g.label, g.color, line_only ? (g.dashed ? 1 : 0) : 2, g.marker});
  }
  return entries;
}

void AppendLegendEntry(std::string& s, const LegendEntry& e, double lx, double yy,
                       double max_label_px) {
  if (e.kind <= 1) {
    s += "<line x1=\"" + Num(lx + 6) + "\" y1=\"" + Num(yy - 4) + "\" x2=\"" + Num(lx + 26) +
         "\" y2=\"" + Num(yy - 4) + "\" stroke=\"" + e.color + "\" stroke-width=\"1.8\"" +
         Dash(e.kind == 1) + "/>\n";
  } else if (e.kind == 2) {
    AppendMarker(s, e.marker == Marker::kNone ? Marker::kCircle : e.marker, lx + 16, yy - 4,
                 e.color);
  } else {
    s += "<rect x=\"" + Num(lx + 8) + "\" y=\"" + Num(yy - 9) +
         "\" width=\"16\" height=\"10\" fill=\"" + e.color + "\" fill-opacity=\"0.25\" stroke=\"" +
         e.color + "\"/>\n";
  }
  s += Text(lx + 32, yy, ShortenToWidth(e.label, max_label_px, kLegendFont), kLegendFont);
}

// Legend geometry (px): the sample column, the label's left, the line pitch.
constexpr double kLegendLabelX = 32, kLegendPad = 6, kLegendPitch = 16, kNotesPitch = 15;

double LabelsWidth(const std::vector<std::string>& lines, double max_px) {
  double w = 0;
  for (const std::string& l : lines) {
    w = std::max(w, TextWidth(ShortenToWidth(l, max_px, kLegendFont), kLegendFont));
  }
  return w;
}

std::vector<std::string> LegendLabels(const Panel& p) {
  std::vector<std::string> labels;
  for (const LegendEntry& e : LegendEntries(p)) labels.push_back(e.label);
  return labels;
}

}  // namespace

double NotesWidth(const Panel& p, double max_width_px) {
  return p.notes.empty() ? 0.0 : LabelsWidth(p.notes, max_width_px - 4) + 4;
}
double NotesHeight(const Panel& p) {
  return p.notes.empty() ? 0.0 : kNotesPitch * p.notes.size() + 2;
}
double LegendWidth(const Panel& p, double max_width_px) {
  const std::vector<std::string> labels = LegendLabels(p);
  if (labels.empty()) return 0.0;
  return kLegendLabelX + LabelsWidth(labels, max_width_px - kLegendLabelX - kLegendPad) +
         kLegendPad;
}
double LegendHeight(const Panel& p) {
  const size_t n = LegendLabels(p).size();
  return n == 0 ? 0.0 : 8 + kLegendPitch * n;
}

void AppendNotesAndLegend(std::string& s, const Panel& p, const PanelBlocks& blocks,
                          double max_width_px) {
  if (blocks.notes) {
    for (size_t n = 0; n < p.notes.size(); ++n) {
      s += Text(blocks.notes_box.left + 2, blocks.notes_box.top + 12 + kNotesPitch * n,
                ShortenToWidth(p.notes[n], max_width_px - 4, kLegendFont), kLegendFont);
    }
  }
  if (!blocks.legend) return;
  const std::vector<LegendEntry> entries = LegendEntries(p);
  const TextBox& b = blocks.legend_box;
  s += "<rect class=\"legend\" x=\"" + Num(b.left) + "\" y=\"" + Num(b.top) + "\" width=\"" +
       Num(b.right - b.left) + "\" height=\"" + Num(b.bottom - b.top) +
       "\" fill=\"white\" fill-opacity=\"0.85\" stroke=\"#999999\"/>\n";
  for (size_t k = 0; k < entries.size(); ++k) {
    AppendLegendEntry(s, entries[k], b.left, b.top + 14 + kLegendPitch * k,
                      max_width_px - kLegendLabelX - kLegendPad);
  }
}

}  // namespace sdhcal::plot::svg
