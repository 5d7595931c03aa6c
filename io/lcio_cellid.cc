#include "io/lcio_cellid.h"

#include <charconv>
#include <stdexcept>

#include "core/printable.h"

namespace sdhcal::lcio {
namespace {

std::string_view Trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

int ParseInt(std::string_view s, std::string_view field) {
  s = Trim(s);
  int v = 0;
  const char* b = s.data();
  const char* e = s.data() + s.size();
  if (!s.empty() && *b == '+') ++b;
  const auto [p, ec] = std::from_chars(b, e, v);
  if (s.empty() || ec != std::errc() || p != e) {
    throw std::invalid_argument("CellIDEncoding field '" + Printable(field) + "': '" +
                                Printable(s) + "' is not an integer");
  }
  return v;
}

uint64_t Mask(int width) { return width >= 64 ? ~uint64_t{0} : (uint64_t{1} << width) - 1; }

}  // namespace

CellIdEncoding CellIdEncoding::Parse(std::string_view text) {
  CellIdEncoding enc;
  int next_offset = 0;
  uint64_t used = 0;
  size_t start = 0;
  if (Trim(text).empty()) throw std::invalid_argument("empty CellIDEncoding");
  while (start <= text.size()) {
    size_t comma = text.find(',', start);
    if (comma == std::string_view::npos) comma = text.size();
    const std::string_view item = Trim(text.substr(start, comma - start));
    start = comma + 1;
    if (item.empty()) throw std::invalid_argument("CellIDEncoding has an empty field");
    std::vector<std::string_view> parts;
    size_t s = 0;
    while (s <= item.size()) {
      size_t c = item.find(':', s);
      if (c == std::string_view::npos) c = item.size();
      parts.push_back(item.substr(s, c - s));
      s = c + 1;
    }
    if (parts.size() != 2 && parts.size() != 3) {
      throw std::invalid_argument("CellIDEncoding field '" + Printable(item) +
                                  "' is not name:width or name:offset:width");
    }
    CellIdField f;
    f.name = std::string(Trim(parts[0]));
    if (f.name.empty()) {
      throw std::invalid_argument("CellIDEncoding field '" + Printable(item) + "' has no name");
    }
    f.offset = parts.size() == 3 ? ParseInt(parts[1], item) : next_offset;
    const int signed_width = ParseInt(parts.back(), item);
    f.is_signed = signed_width < 0;
    // Range-check before any arithmetic (no int overflow on e.g. "I:2147483647:-2147483648").
    const bool sane = f.offset >= 0 && f.offset <= 64 && signed_width >= -64 && signed_width <= 64;
    f.width = !sane ? 0 : signed_width < 0 ? -signed_width : signed_width;
    if (!sane || f.width == 0 || f.offset + f.width > 64) {
      throw std::invalid_argument("CellIDEncoding field '" + Printable(item) +
                                  "': bits " + std::to_string(f.offset) + " … " +
                                  std::to_string(int64_t{f.offset} + f.width - 1) +
                                  " are not within 0 … 63 (or the width is 0)");
    }
    const uint64_t bits = Mask(f.width) << f.offset;
    if (used & bits) {
      throw std::invalid_argument("CellIDEncoding field '" + Printable(item) +
                                  "' overlaps an earlier field");
    }
    if (enc.Find(f.name) >= 0) {
      throw std::invalid_argument("CellIDEncoding field name '" + Printable(f.name) + "' appears twice");
    }
    used |= bits;
    next_offset = f.offset + f.width;
    enc.fields_.push_back(std::move(f));
  }
  return enc;
}

int CellIdEncoding::Find(std::string_view name) const {
  for (size_t n = 0; n < fields_.size(); ++n) {
    if (fields_[n].name == name) return static_cast<int>(n);
  }
  return -1;
}

int64_t CellIdEncoding::Get(uint64_t cell_id, const CellIdField& f) {
  const uint64_t raw = (cell_id >> f.offset) & Mask(f.width);
  if (f.is_signed && f.width < 64 && (raw >> (f.width - 1)) & 1) {
    return static_cast<int64_t>(raw | ~Mask(f.width));
  }
  return static_cast<int64_t>(raw);
}

void CellIdEncoding::Set(uint64_t* cell_id, const CellIdField& f, int64_t value) {
  if (f.width < 64) {
    const int64_t lo = f.is_signed ? -(int64_t{1} << (f.width - 1)) : 0;
    const int64_t hi = f.is_signed ? (int64_t{1} << (f.width - 1)) - 1
                                   : static_cast<int64_t>(Mask(f.width));
    if (value < lo || value > hi) {
      throw std::out_of_range("value " + std::to_string(value) + " does not fit in cell ID field " +
                              f.name + " (" + std::to_string(lo) + " … " + std::to_string(hi) +
                              ")");
    }
  }
  const uint64_t bits = Mask(f.width) << f.offset;
  *cell_id = (*cell_id & ~bits) | ((static_cast<uint64_t>(value) << f.offset) & bits);
}

PadDecoder::PadDecoder(const CellIdEncoding& encoding) {
  const char* names[3] = {"I", "J", "K"};
  for (int c = 0; c < 3; ++c) {
    int n = encoding.Find(names[c]);
    if (n >= 0) {
      bias_[c] = -1;  // stores X (1-based): index = X - 1
    } else {
      n = encoding.Find(std::string(names[c]) + "-1");
      if (n < 0) {
        throw std::invalid_argument(std::string("CellIDEncoding has no field ") + names[c] +
                                    " or " + names[c] + "-1");
      }
      bias_[c] = 0;  // stores X - 1 = the 0-based index
    }
    fields_[c] = encoding.fields()[n];
  }
}

uint64_t PadDecoder::Encode(int64_t i, int64_t j, int64_t k) const {
  uint64_t id = 0;
  const int64_t v[3] = {i, j, k};
  for (int c = 0; c < 3; ++c) CellIdEncoding::Set(&id, fields_[c], v[c] - bias_[c]);
  return id;
}

}  // namespace sdhcal::lcio
