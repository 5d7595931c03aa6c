// The escaping of metadata lines: written by io/csv_hits.cc, read by io/csv_hit_reader.cc.
#include "io/csv_metadata.h"

namespace sdhcal {
namespace {

int HexDigit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  return -1;
}

}  // namespace

std::string EscapeMetadata(std::string_view s, bool key) {
  static const char kHex[] = "0123456789ABCDEF";
  std::string out;
  out.reserve(s.size());
  for (size_t n = 0; n < s.size(); ++n) {
    const unsigned char c = static_cast<unsigned char>(s[n]);
    if (c < 0x20 || c == 0x7f || c == '%' || (key && (c == '=' || (n == 0 && c == ' ')))) {
      out += '%';
      out += kHex[c >> 4];
      out += kHex[c & 15];
    } else {
      out += static_cast<char>(c);
    }
  }
  return out;
}

std::string UnescapeMetadata(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  for (size_t n = 0; n < s.size(); ++n) {
    if (s[n] == '%' && n + 2 < s.size() && HexDigit(s[n + 1]) >= 0 && HexDigit(s[n + 2]) >= 0) {
      out += static_cast<char>(HexDigit(s[n + 1]) * 16 + HexDigit(s[n + 2]));
      n += 2;
    } else {
      out += s[n];
    }
  }
  return out;
}

}  // namespace sdhcal
