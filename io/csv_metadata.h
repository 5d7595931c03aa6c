// The escaping of the hits CSV's "# key=value" metadata lines (docs/FORMAT.md), both ways.
#pragma once

#include <string>
#include <string_view>

namespace sdhcal {

/// The bytes a metadata line cannot carry written as %XX (two hex digits): control bytes
/// (newline, CR, tab, NUL, …), DEL and '%' itself; in a key (`key`) also '=' and a leading
/// space (the reader splits at the first '=' and skips the spaces after '#'). Bytes 0x80 and
/// above (UTF-8 or not) are kept as they are.
std::string EscapeMetadata(std::string_view s, bool key);

/// The inverse of EscapeMetadata. A '%' without two hex digits after it is kept as it is, so
/// that files written before escaping ("efficiency=96%") read as before.
std::string UnescapeMetadata(std::string_view s);

}  // namespace sdhcal
