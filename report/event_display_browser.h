// The event browser of `sdhcal display --events=N` (issue 34): one self-contained HTML page
// that steps through reconstructed events. Each event is its display (report/event_display.h:
// the three projections and the (θ, ρ) accumulator) inlined as SVG; previous / next buttons,
// the arrow keys and an event-number box pick the one shown, and the URL fragment (#event-N)
// keeps it. Without JavaScript, and in print, every event is shown one after the other.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/provenance.h"

namespace sdhcal::report {

/// One event of the browser.
struct BrowserEvent {
  uint64_t event = 0;  ///< event number (the file's, not the position)
  std::string svg;     ///< its display (EventDisplaySvg)
  std::string summary; ///< one line shown above it, e.g. "412 hits, 3 HT tracks"
};

/// The page. `title` names the file, run, particle and energy; `events` must not be empty
/// (throws std::invalid_argument) and may hold any event numbers, in the order shown.
std::string EventBrowserHtml(const std::string& title, const std::vector<BrowserEvent>& events,
                             const Provenance& provenance = ProcessProvenance());

}  // namespace sdhcal::report
