#include "io/line_reader.h"

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "io/input_error.h"
#include "io/output_transaction.h"

namespace sdhcal {

LineReader::LineReader(const std::string& path, const char* what, size_t max_line_bytes)
    : path_(path),
      max_(max_line_bytes),
      capacity_(std::max<size_t>(max_line_bytes + (1 << 16), 4 * max_line_bytes)) {
  file_ = std::fopen(path.c_str(), "rb");
  if (!file_) {
    throw InputError(path + ": cannot open " + what + ": " + std::strerror(errno));
  }
  RegisterInput(path);
  buffer_.reset(new char[capacity_ + kSlackBytes]());  // zeroed: the slack is read, not used
}

LineReader::~LineReader() {
  if (file_) std::fclose(file_);
}

bool LineReader::Refill(std::string_view* line) {
  for (;;) {
    const char* start = buffer_.get() + pos_;
    const void* nl = std::memchr(start, '\n', end_ - pos_);
    if (nl) {
      const char* e = static_cast<const char*>(nl);
      size_t len = e - start;
      ++line_;
      if (len > max_) {
        throw InputError::AtLine(path_, line_,
                                 "line longer than " + std::to_string(max_) + " bytes");
      }
      if (len > 0 && start[len - 1] == '\r') --len;
      *line = std::string_view(start, len);
      pos_ = e - buffer_.get() + 1;
      return true;
    }
    if (end_ - pos_ > max_) {
      throw InputError::AtLine(path_, line_ + 1,
                               "line longer than " + std::to_string(max_) + " bytes");
    }
    if (eof_) {
      if (pos_ < end_) {
        throw InputError::AtLine(path_, line_ + 1,
                                 "truncated last line (no newline at end of file)");
      }
      return false;
    }
    std::memmove(buffer_.get(), buffer_.get() + pos_, end_ - pos_);
    end_ -= pos_;
    pos_ = 0;
    const size_t got = std::fread(buffer_.get() + end_, 1, capacity_ - end_, file_);
    if (got == 0) {
      if (std::ferror(file_)) throw InputError(path_ + ": read error: " + std::strerror(errno));
      eof_ = true;
    }
    end_ += got;
    buffer_[end_] = '\0';
  }
}

InputError LineReader::NoHeader(const std::string& header) const {
  if (line_ == 0) return InputError(path_ + ": empty file: no " + header);
  return InputError(
      path_ + ": no " + header + ": its " + std::to_string(line_) +
      (line_ == 1 ? " line is a comment or blank" : " lines are all comments or blank"));
}

}  // namespace sdhcal
