// Bounded line reader for the text formats (hits, features, tracks, truth CSV): a line longer than
// the limit, a read error or a last line cut before its newline (a truncated transfer) is an
// InputError naming the file and the 1-based line, so memory stays bounded and a cut-off
// number is never read as a shorter one.
#pragma once

#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <string_view>

#include "io/input_error.h"
#include "io/input_trace.h"

namespace sdhcal {

/// Longest accepted line of the features, tracks and truth CSVs, in bytes.
inline constexpr size_t kMaxTextLineBytes = 1 << 20;

class LineReader {
 public:
  /// Opens `path`; throws InputError "path: cannot open `what`: reason" on failure.
  LineReader(const std::string& path, const char* what, size_t max_line_bytes = kMaxTextLineBytes);
  ~LineReader();
  LineReader(const LineReader&) = delete;
  LineReader& operator=(const LineReader&) = delete;

  /// The next line without its "\n" or "\r\n"; valid until the next call. Returns false at
  /// the end of the file. Throws InputError for an over-long line, a last line without a
  /// newline, or a read error.
  bool Next(std::string_view* line) {
    // Fast path, inline: the whole line is already buffered (the hits CSV reads ~10^7 lines).
    const char* start = buffer_.get() + pos_;
    if (const void* nl = std::memchr(start, '\n', end_ - pos_)) {
      const size_t len = static_cast<const char*>(nl) - start;
      if (len <= max_) {
        ++line_;
        pos_ += len + 1;
        *line = std::string_view(start, len > 0 && start[len - 1] == '\r' ? len - 1 : len);
        return true;
      }
    }
    return Refill(line);
  }
  /// The bytes buffered after the last line returned, up to buffered_end(), which holds a
  /// '\0' and is followed by kSlackBytes readable bytes: a parser may look ahead without
  /// bounds checks, and stops at the '\0' (no text line of these formats holds one).
  const char* buffered() const { return buffer_.get() + pos_; }
  const char* buffered_end() const { return buffer_.get() + end_; }
  static constexpr size_t kSlackBytes = 64;
  /// Consumes `lines` lines that a caller parsed from buffered(): `bytes` with the newlines.
  void Skip(size_t bytes, long lines) {
    pos_ += bytes;
    line_ += lines;
  }
  /// 1-based number of the line returned last (0 before the first).
  long line() const { return line_; }
  /// The error for a file that ended before its `header` line: "FILE: empty file: no HEADER"
  /// or "FILE: no HEADER: its N lines are all comments or blank".
  InputError NoHeader(const std::string& header) const;

 private:
  // Reads more of the file (or reports the end, an over-long or a truncated line) and
  // returns the next line as Next does.
  bool Refill(std::string_view* line);

  std::string path_;
  InputTrace trace_{path_};
  std::FILE* file_ = nullptr;
  size_t max_;
  std::unique_ptr<char[]> buffer_;
  size_t capacity_, pos_ = 0, end_ = 0;
  bool eof_ = false;
  long line_ = 0;
};

}  // namespace sdhcal
