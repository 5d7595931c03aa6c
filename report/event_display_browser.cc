#include "report/event_display_browser.h"

#include <stdexcept>

#include "plot/html_page.h"
#include "plot/plot.h"

namespace sdhcal::report {
namespace {

// Shows one <section> at a time; the sections are all visible until this runs, so a page
// without scripts (or printed) still holds every event.
constexpr const char* kScript = R"(<script>
(function () {
  var events = Array.prototype.slice.call(document.querySelectorAll("section.event"));
  var pos = document.getElementById("pos"), box = document.getElementById("number");
  var prev = document.getElementById("prev"), next = document.getElementById("next");
  var current = 0;
  document.body.classList.add("stepping");
  function show(i) {
    current = Math.max(0, Math.min(events.length - 1, i));
    events.forEach(function (e, n) { e.classList.toggle("shown", n === current); });
    box.value = events[current].dataset.event;
    pos.textContent = (current + 1) + " of " + events.length;
    prev.disabled = current === 0;
    next.disabled = current === events.length - 1;
    if (history.replaceState) history.replaceState(null, "", "#event-" + box.value);
  }
  function byNumber(n) {
    for (var i = 0; i < events.length; ++i) if (events[i].dataset.event === n) return i;
    return -1;
  }
  prev.addEventListener("click", function () { show(current - 1); });
  next.addEventListener("click", function () { show(current + 1); });
  document.getElementById("go").addEventListener("submit", function (ev) {
    ev.preventDefault();
    var i = byNumber(box.value.trim());
    document.getElementById("missing").textContent =
        i < 0 ? "no event " + box.value + " on this page" : "";
    if (i >= 0) show(i);
  });
  document.addEventListener("keydown", function (ev) {
    if (ev.target === box) return;
    if (ev.key === "ArrowLeft") show(current - 1);
    if (ev.key === "ArrowRight") show(current + 1);
  });
  var start = byNumber(location.hash.replace("#event-", ""));
  show(start < 0 ? 0 : start);
})();
</script>
)";

}  // namespace

std::string EventBrowserHtml(const std::string& title, const std::vector<BrowserEvent>& events,
                             const Provenance& provenance) {
  if (events.empty()) throw std::invalid_argument("the event browser needs at least one event");
  plot::HtmlPage page(title);
  page.heading = title;
  page.max_width_px = 1200;
  page.extra_css =
      ".nav{position:sticky;top:0;background:#fff;padding:.4em 0;border-bottom:1px solid #ccc;"
      "display:flex;gap:.8em;align-items:center}\n"
      ".nav button{font-size:15px;padding:.2em .8em}.nav input{width:7em;font-size:15px}\n"
      "body.stepping section.event{display:none}body.stepping section.event.shown{display:block}\n"
      "@media print{.nav{display:none}body.stepping section.event{display:block}}\n"
      "section.event svg{max-width:100%;height:auto}";
  std::string html = plot::HtmlPageStart(page);
  html += "<p>" + std::to_string(events.size()) +
          " events, each with its z–x, z–y and x–y projections and the (θ, ρ) accumulator of "
          "the (z, x) Hough transform. Hits are drawn by their highest threshold in "
          "Okabe–Ito colours that differ in lightness too (1: orange, 2: blue, 3: black), "
          "the hits of HT tracks in red with their fitted lines. Step with the buttons or "
          "the arrow keys, or type an event number.</p>\n"
          "<form class=\"nav\" id=\"go\"><button type=\"button\" id=\"prev\">&#9664; previous"
          "</button><button type=\"button\" id=\"next\">next &#9654;</button><label>event "
          "<input id=\"number\" inputmode=\"numeric\" aria-label=\"event number\"/></label>"
          "<button type=\"submit\">show</button><span id=\"pos\"></span>"
          "<span id=\"missing\" class=\"small\"></span></form>\n";
  for (const BrowserEvent& e : events) {
    const std::string n = std::to_string(e.event);
    html += "<section class=\"event\" id=\"event-" + n + "\" data-event=\"" + n +
            "\">\n<h2>Event " + n + "</h2>\n<p class=\"small\">" + plot::EscapeXml(e.summary) +
            "</p>\n" + e.svg + "\n</section>\n";
  }
  return html + kScript + plot::HtmlPageEnd(provenance);
}

}  // namespace sdhcal::report
