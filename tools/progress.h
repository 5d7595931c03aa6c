// Progress of a long run on stderr: events done, rate and, when the total is known, the time
// left. Shown only when stderr is a terminal (a log file or a pipe stays quiet); the line is
// redrawn in place at most a few times a second and cleared by Finish().
#pragma once

#include <chrono>
#include <cstdint>
#include <string>

namespace sdhcal::tools {

class Progress {
 public:
  /// `label` prefixes the line ("sdhcal reco"); `total` = 0 when unknown.
  explicit Progress(std::string label, uint64_t total = 0);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  /// Records `done` events; redraws the line when shown and due.
  void Update(uint64_t done);
  /// Clears the line (once; the destructor calls it too).
  void Finish();
  /// Seconds since construction.
  double Seconds() const;
  /// Whether the line is drawn (stderr is a terminal).
  bool shown() const { return shown_; }

 private:
  std::string label_;
  uint64_t total_ = 0;
  bool shown_ = false;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point start_, last_draw_;
};

}  // namespace sdhcal::tools
