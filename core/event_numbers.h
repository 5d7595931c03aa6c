// A set of (run, event) numbers, each added once, that remembers which file (part) added it:
// reco refuses an event read twice (two inputs sharing event numbers), merge a tracks event
// in two parts (issue 35). Kept as spans of consecutive event numbers of one file, so the
// memory is one entry per gap in a file's numbering: a few for the usual consecutive
// numbers, at most one per event.
#pragma once

#include <cstdint>
#include <map>
#include <utility>

namespace sdhcal {

class EventNumbers {
 public:
  /// Records (run, event) as read from file number `file`; returns the file that already
  /// holds it (possibly `file` itself), or -1 when it is new.
  int Add(int64_t run, uint64_t event, int file);

 private:
  struct Span {
    uint64_t last;  ///< the last event number of the span (the key holds the first)
    int file;
  };
  std::map<std::pair<int64_t, uint64_t>, Span> spans_;
};

}  // namespace sdhcal
