// Progress of a long run on stderr: units done (events, files, steps), the total and the
// percentage when known, the current rate and the time left at that rate.
//
// Three styles (--progress, tools/common_flags.h): on a terminal one line redrawn in place a
// few times a second; in a log file or a pipe (a batch job, a Slurm log) plain lines, so the
// log shows a heartbeat; or nothing. The rate is measured over the last few seconds, not
// since the start: a run whose speed changes (start-up, other jobs on the node) gets an ETA
// that follows it.
#pragma once

#include <cstdint>
#include <deque>
#include <functional>
#include <string>
#include <string_view>

namespace sdhcal::app {

/// The --progress setting.
enum class ProgressMode { kAuto, kAlways, kNever };

/// Parses "auto", "always" or "never". Throws std::invalid_argument naming --progress and
/// the three values.
ProgressMode ParseProgressMode(std::string_view text);

/// How a Progress shows itself.
enum class ProgressStyle {
  kNone,     ///< nothing
  kInPlace,  ///< one line, redrawn in place with escape codes (a terminal)
  kPlain,    ///< whole newline-terminated lines, no escape codes (a log file)
};

/// auto: in place on a terminal, plain lines otherwise; always: plain lines; never: none.
ProgressStyle ResolveProgressStyle(ProgressMode mode, bool terminal);

/// Whether stderr is a terminal.
bool StderrIsTerminal();

struct ProgressOptions {
  ProgressStyle style = ProgressStyle::kNone;
  /// kPlain: seconds between two lines (the heartbeat), > 0.
  double heartbeat_seconds = 30;
  /// The rate (and so the ETA) is measured over this many seconds before now, > 0.
  double rate_window_seconds = 5;
  /// Seconds on a monotonic clock; empty: std::chrono::steady_clock. Tests inject a clock
  /// they advance by hand, so they need not sleep.
  std::function<double()> clock;
  /// Receives the text shown; empty: written to stderr and flushed. Tests capture it.
  std::function<void(std::string_view)> write;
};

/// Clears an in-place progress line from stderr, if one is drawn there, so that a message
/// written next starts on a clean line (tools/log_lines.cc calls it before every message);
/// the progress line comes back at its next redraw.
void ClearProgressLineForMessage();

/// For the steps of a chain (the demo calls the commands' typed entry points): in place on
/// a terminal, as before, and nothing in a log, where one chain would print dozens of lines.
ProgressOptions InPlaceOnTerminal();

class Progress {
 public:
  /// `label` prefixes every line ("sdhcal reco"); `total` = 0 when unknown; `unit` names
  /// what is counted ("events", "files", "steps"). Under kPlain nothing is printed at
  /// construction: see Update.
  explicit Progress(std::string label, uint64_t total = 0, ProgressOptions options = {},
                    std::string unit = "events");
  /// In place: clears the line. Plain: prints nothing, so that a run that failed ends with
  /// its error rather than with a last progress line (call Finish on success).
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  /// Records that `done` units are done (non-decreasing). In place: redraws the line at
  /// most every 0.25 s. Plain: prints the first line once the run is a second old (a run
  /// that fails at once keeps its one-line error, and the first line has a measured rate),
  /// then one every heartbeat_seconds after the start. Lines are printed only from here:
  /// a loop that stops calling Update (one long step) prints nothing meanwhile.
  void Update(uint64_t done);
  /// In place: clears the line. Plain: prints the last line, with the average rate and
  /// the elapsed time. Once; later calls do nothing.
  void Finish();

  /// Seconds since construction.
  double Seconds() const;
  /// The current rate, units per second, over the last rate_window_seconds; 0 before any
  /// time has passed.
  double Rate() const;
  /// Seconds left at the current rate; negative when unknown (no total, or no rate yet).
  double SecondsLeft() const;
  /// The progress line as of the last Update, without escape codes or newline.
  std::string Line() const;
  ProgressStyle style() const { return options_.style; }

  /// "42 s", "3 min 07 s", "2 h 05 min" (sub-second precision below 10 s).
  static std::string FormatDuration(double seconds);

 private:
  struct RatePoint {
    double t;
    uint64_t done;
  };
  double Now() const;
  /// "LABEL: DONE / TOTAL UNIT (P %)", or "LABEL: DONE UNIT" without a total.
  std::string Head() const;
  void Write(std::string_view text) const;
  void AddRatePoint(double now, uint64_t done);

  std::string label_, unit_;
  uint64_t total_ = 0;
  ProgressOptions options_;
  double start_ = 0;
  double now_ = 0;  // time of the last Update
  uint64_t done_ = 0;
  // Reference points of the rate: the oldest is the newest at or before now - window.
  std::deque<RatePoint> points_;
  double next_draw_ = 0;       // in place: earliest time of the next redraw
  double next_line_ = 0;       // plain: time of the next heartbeat line
  bool first_line_done_ = false;
  bool drawn_ = false;         // in place: a line is on the screen
  bool finished_ = false;
};

}  // namespace sdhcal::app
