// The one CSV field splitter of the text formats (features, tracks, truth): no quoting, since
// no field of these formats contains a comma.
#pragma once

#include <charconv>
#include <cstdint>
#include <string_view>
#include <vector>

namespace sdhcal {

/// Splits `line` on commas into *fields (cleared first; views into `line`). An empty line
/// gives one empty field; a trailing comma gives a trailing empty field.
inline void SplitCsvFields(std::string_view line, std::vector<std::string_view>* fields) {
  fields->clear();
  size_t start = 0;
  while (true) {
    const size_t comma = line.find(',', start);
    if (comma == std::string_view::npos) {
      fields->push_back(line.substr(start));
      return;
    }
    fields->push_back(line.substr(start, comma - start));
    start = comma + 1;
  }
}

/// Parses the whole of `text` as a decimal integer into *v; false for an empty field, a
/// non-digit (spaces included) or a value outside int64_t.
inline bool ParseCsvInteger(std::string_view text, int64_t* v) {
  const char* end = text.data() + text.size();
  const auto [p, ec] = std::from_chars(text.data(), end, *v);
  return ec == std::errc() && p == end && !text.empty();
}

}  // namespace sdhcal
