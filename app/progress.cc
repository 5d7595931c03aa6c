#include "app/progress.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <utility>

#include "core/printable.h"

namespace sdhcal::app {
namespace {

// In place: redraws per second a person can read, and few enough not to cost anything.
constexpr double kRedrawSeconds = 0.25;
// Plain: the first line comes when the run is this old (or at the first heartbeat, if
// sooner). A run that fails within it prints its one-line error alone.
constexpr double kFirstLineSeconds = 1.0;
// Rate points kept per window: enough that the window slides smoothly, few enough to scan.
constexpr double kPointsPerWindow = 20;
// Clears the terminal line and returns to its start.
constexpr std::string_view kClearLine = "\r\033[K";

// Whether an in-place line is on stderr now: a log message clears it first
// (ClearProgressLineForMessage), or it would be written onto the end of the line.
std::atomic<bool> g_line_on_stderr{false};

// Three significant figures at most for small rates (files per second), whole units above.
std::string FormatRate(double rate) {
  char text[32];
  if (rate >= 100) {
    std::snprintf(text, sizeof text, "%.0f", rate);
  } else if (rate >= 1) {
    std::snprintf(text, sizeof text, "%.1f", rate);
  } else {
    std::snprintf(text, sizeof text, "%.2f", rate);
  }
  return text;
}

}  // namespace

ProgressMode ParseProgressMode(std::string_view text) {
  if (text == "auto") return ProgressMode::kAuto;
  if (text == "always") return ProgressMode::kAlways;
  if (text == "never") return ProgressMode::kNever;
  throw std::invalid_argument("--progress must be auto, always or never, got '" +
                              Printable(std::string(text)) + "'");
}

ProgressStyle ResolveProgressStyle(ProgressMode mode, bool terminal) {
  switch (mode) {
    case ProgressMode::kAuto:
      return terminal ? ProgressStyle::kInPlace : ProgressStyle::kPlain;
    case ProgressMode::kAlways:
      return ProgressStyle::kPlain;
    case ProgressMode::kNever:
      break;
  }
  return ProgressStyle::kNone;
}

bool StderrIsTerminal() { return isatty(STDERR_FILENO) == 1; }

ProgressOptions InPlaceOnTerminal() {
  ProgressOptions options;
  options.style = StderrIsTerminal() ? ProgressStyle::kInPlace : ProgressStyle::kNone;
  return options;
}

Progress::Progress(std::string label, uint64_t total, ProgressOptions options, std::string unit)
    : label_(std::move(label)),
      unit_(std::move(unit)),
      total_(total),
      options_(std::move(options)) {
  if (!(options_.heartbeat_seconds > 0)) {
    throw std::invalid_argument("Progress: heartbeat_seconds must be > 0");
  }
  if (!(options_.rate_window_seconds > 0)) {
    throw std::invalid_argument("Progress: rate_window_seconds must be > 0");
  }
  start_ = now_ = Now();
  points_.push_back({start_, 0});
}

Progress::~Progress() {
  if (drawn_) Write(kClearLine);
}

double Progress::Now() const {
  if (options_.clock) return options_.clock();
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

void Progress::Write(std::string_view text) const {
  if (options_.write) {
    options_.write(text);
    return;
  }
  std::fwrite(text.data(), 1, text.size(), stderr);
  std::fflush(stderr);
  // An in-place line is on stderr after a redraw and gone after a clear (both start with
  // kClearLine; a redraw has text after it).
  if (options_.style == ProgressStyle::kInPlace) g_line_on_stderr = text.size() > kClearLine.size();
}

void ClearProgressLineForMessage() {
  if (!g_line_on_stderr.exchange(false)) return;
  std::fwrite(kClearLine.data(), 1, kClearLine.size(), stderr);
}

double Progress::Seconds() const { return Now() - start_; }

void Progress::AddRatePoint(double now, uint64_t done) {
  if (now - points_.back().t >= options_.rate_window_seconds / kPointsPerWindow) {
    points_.push_back({now, done});
  }
  // Keep one point at or before the window's start, so the rate spans the whole window.
  const double window_start = now - options_.rate_window_seconds;
  while (points_.size() >= 2 && points_[1].t <= window_start) points_.pop_front();
}

double Progress::Rate() const {
  const RatePoint& from = points_.front();
  const double seconds = now_ - from.t;
  if (!(seconds > 0) || done_ < from.done) return 0;
  return static_cast<double>(done_ - from.done) / seconds;
}

double Progress::SecondsLeft() const {
  if (total_ == 0) return -1;
  if (done_ >= total_) return 0;
  const double rate = Rate();
  if (!(rate > 0)) return -1;
  return static_cast<double>(total_ - done_) / rate;
}

std::string Progress::FormatDuration(double seconds) {
  char text[48];
  if (!(seconds >= 0)) seconds = 0;
  if (seconds < 10) {
    std::snprintf(text, sizeof text, "%.1f s", seconds);
  } else if (seconds < 60) {
    std::snprintf(text, sizeof text, "%.0f s", seconds);
  } else if (seconds < 3600) {
    const long s = std::lround(seconds);
    std::snprintf(text, sizeof text, "%ld min %02ld s", s / 60, s % 60);
  } else {
    const long m = std::lround(seconds / 60);
    std::snprintf(text, sizeof text, "%ld h %02ld min", m / 60, m % 60);
  }
  return text;
}

std::string Progress::Head() const {
  std::string head = label_ + ": " + std::to_string(done_);
  if (total_ == 0) return head + " " + unit_;
  char percent[32];
  std::snprintf(percent, sizeof percent, " (%.1f %%)", 100.0 * done_ / total_);
  return head + " / " + std::to_string(total_) + " " + unit_ + percent;
}

std::string Progress::Line() const {
  std::string line = Head();
  if (now_ > start_) line += ", " + FormatRate(Rate()) + " " + unit_ + "/s";
  const double left = SecondsLeft();
  if (left >= 0) line += ", " + FormatDuration(left) + " left";
  return line;
}

void Progress::Update(uint64_t done) {
  done_ = done;
  if (finished_ || options_.style == ProgressStyle::kNone) return;
  const double now = Now();
  now_ = now;
  AddRatePoint(now, done);
  if (options_.style == ProgressStyle::kInPlace) {
    if (now < next_draw_) return;
    next_draw_ = now + kRedrawSeconds;
    std::string text(kClearLine);
    text += Line();
    Write(text);
    drawn_ = true;
    return;
  }
  const double age = now - start_;
  const double heartbeat = options_.heartbeat_seconds;
  if (first_line_done_ ? now < next_line_ : age < std::min(kFirstLineSeconds, heartbeat)) return;
  first_line_done_ = true;
  // The next multiple of the heartbeat after now: lines keep their cadence from the start,
  // however irregular the calls.
  next_line_ = start_ + heartbeat * (std::floor(age / heartbeat) + 1);
  Write(Line() + "\n");
}

void Progress::Finish() {
  if (finished_) return;
  finished_ = true;
  if (options_.style == ProgressStyle::kInPlace) {
    if (drawn_) Write(kClearLine);
    drawn_ = false;
    return;
  }
  if (options_.style != ProgressStyle::kPlain) return;
  // The last line: the average rate of the whole run and its duration, where the
  // heartbeats showed the current rate and the time left.
  const double seconds = Seconds();
  std::string line = Head();
  if (seconds > 0) line += ", " + FormatRate(done_ / seconds) + " " + unit_ + "/s";
  line += ", done in " + FormatDuration(seconds) + "\n";
  Write(line);
}

}  // namespace sdhcal::app
