#include "core/printable.h"

namespace sdhcal {
namespace {

// Length of the valid UTF-8 character starting at s[0] (1 … 4), or 0 if it is not one.
size_t Utf8Length(std::string_view s) {
  const auto byte = [&](size_t n) { return static_cast<unsigned char>(s[n]); };
  const unsigned char c = byte(0);
  size_t len = 0;
  if (c >= 0xc2 && c <= 0xdf) {
    len = 2;
  } else if (c >= 0xe0 && c <= 0xef) {
    len = 3;
  } else if (c >= 0xf0 && c <= 0xf4) {
    len = 4;
  } else {
    return 0;
  }
  if (s.size() < len) return 0;
  for (size_t n = 1; n < len; ++n) {
    if ((byte(n) & 0xc0) != 0x80) return 0;
  }
  // Overlong forms and surrogates are not characters either.
  if ((c == 0xe0 && byte(1) < 0xa0) || (c == 0xed && byte(1) > 0x9f) ||
      (c == 0xf0 && byte(1) < 0x90) || (c == 0xf4 && byte(1) > 0x8f)) {
    return 0;
  }
  return len;
}

void AppendHex(unsigned char c, std::string* out) {
  static const char kHex[] = "0123456789abcdef";
  *out += "\\x";
  *out += kHex[c >> 4];
  *out += kHex[c & 15];
}

// Appends the escaped form of text to *out, at most `max` bytes of it (an escape or a
// character is never split); returns the number of input bytes taken.
size_t AppendEscaped(std::string_view text, size_t max, std::string* out) {
  const size_t start = out->size();
  size_t n = 0;
  std::string piece;
  while (n < text.size()) {
    const unsigned char c = static_cast<unsigned char>(text[n]);
    size_t len = 1;
    piece.clear();
    if (c >= 0x20 && c < 0x7f) {
      piece += static_cast<char>(c);
    } else if (c >= 0x80 && (len = Utf8Length(text.substr(n))) > 0) {
      piece.append(text.substr(n, len));
    } else if (c == '\n') {
      piece = "\\n";
    } else if (c == '\r') {
      piece = "\\r";
    } else if (c == '\t') {
      piece = "\\t";
    } else {
      len = 1;
      AppendHex(c, &piece);
    }
    if (out->size() - start + piece.size() > max) break;
    *out += piece;
    n += len;
  }
  return n;
}

}  // namespace

std::string Printable(std::string_view text, size_t max) {
  std::string out;
  if (AppendEscaped(text, max, &out) < text.size()) out += "…";
  return out;
}

std::string MessageLine(std::string_view message, size_t max) {
  std::string out;
  const size_t taken = AppendEscaped(message, max, &out);
  if (taken < message.size()) {
    out += "… (" + std::to_string(message.size() - taken) + " more bytes)";
  }
  return out;
}

}  // namespace sdhcal
