#include "core/event_numbers.h"

#include <iterator>

namespace sdhcal {

int EventNumbers::Add(int64_t run, uint64_t event, int file) {
  auto next = spans_.upper_bound({run, event});
  if (next != spans_.begin()) {
    auto prev = std::prev(next);
    if (prev->first.first == run && event <= prev->second.last) return prev->second.file;
    if (prev->first.first == run && prev->second.last + 1 == event &&
        prev->second.file == file) {
      prev->second.last = event;
      if (next != spans_.end() && next->first.first == run &&
          next->first.second == event + 1 && next->second.file == file) {
        prev->second.last = next->second.last;
        spans_.erase(next);
      }
      return -1;
    }
  }
  if (next != spans_.end() && next->first.first == run && next->first.second == event + 1 &&
      next->second.file == file) {
    const Span span{next->second.last, file};
    spans_.erase(next);
    spans_.emplace(std::make_pair(run, event), span);
    return -1;
  }
  spans_.emplace(std::make_pair(run, event), Span{event, file});
  return -1;
}

}  // namespace sdhcal
