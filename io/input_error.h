// Errors for bad input: each names the file and where in it (line, record or dataset).
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

#include "core/printable.h"

namespace sdhcal {

/// Bad input data. what() is "FILE:LINE: reason", "FILE: dataset D: reason", etc.
class InputError : public std::runtime_error {
 public:
  /// The message becomes one printable line (core/printable.h): a NUL, a CR or a 60 KB field
  /// quoted from the input can neither cut nor split it.
  explicit InputError(std::string_view message) : std::runtime_error(MessageLine(message)) {}

  /// "file:line: reason" (line is 1-based).
  static InputError AtLine(const std::string& file, long line, const std::string& reason) {
    return InputError(file + ":" + std::to_string(line) + ": " + reason);
  }
  /// "file: where: reason", where is e.g. "dataset /hits/i" or "record 3 at byte 1234".
  static InputError At(const std::string& file, const std::string& where,
                       const std::string& reason) {
    return InputError(file + ": " + where + ": " + reason);
  }
};

/// Failure to write an output (disk full, permissions). The final file is never left behind.
class OutputError : public std::runtime_error {
 public:
  explicit OutputError(std::string_view message) : std::runtime_error(MessageLine(message)) {}
};

}  // namespace sdhcal
