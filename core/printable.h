// Text from inputs and the command line made fit for a one-line message (issue 16, class 8):
// an error or warning is one printable line of bounded length, whatever bytes the input held.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace sdhcal {

/// Longest message printed, in bytes (the file name and the place come first, so they stay).
inline constexpr size_t kMaxMessageBytes = 1024;

/// `text` for quoting inside a message: control bytes as \n, \r, \t or \xNN (NUL is
/// \x00), bytes that are not valid UTF-8 as \xNN; at most `max` bytes of it (an escape or a
/// character is never split), with "…" marking a cut.
std::string Printable(std::string_view text, size_t max = 64);

/// A whole message as one printable line: escaped as Printable, at most `max` bytes, and
/// when cut, "… (N more bytes)" after it (N counts the bytes of `message` left out).
std::string MessageLine(std::string_view message, size_t max = kMaxMessageBytes);

}  // namespace sdhcal
