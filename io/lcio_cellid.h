// LCIO CellIDEncoding strings: a 64-bit cell ID (cellID0 = bits 0-31, cellID1 = bits 32-63)
// split into named bit fields, e.g. "M:3,S-1:3,I:9,J:9,K-1:6" (SDHCAL, SPEC §7).
//   field  = name ":" width            (starts where the previous field ended)
//          | name ":" offset ":" width (starts at bit `offset`)
//   width < 0 marks a signed (two's complement) field of |width| bits.
// A name ending in "-1" (K-1) stores that quantity minus one.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/event.h"

namespace sdhcal::lcio {

/// The SDHCAL convention: module, stave − 1, pad I and J (1 … 96), layer K − 1 (K = 1 … 48).
inline constexpr const char* kSdhcalCellIdEncoding = "M:3,S-1:3,I:9,J:9,K-1:6";

/// One bit field of a cell ID.
struct CellIdField {
  std::string name;
  int offset = 0;         ///< first bit, 0 … 63
  int width = 0;          ///< number of bits, 1 … 64
  bool is_signed = false; ///< two's complement when true
};

/// A parsed CellIDEncoding.
class CellIdEncoding {
 public:
  /// Parses `text`. Throws std::invalid_argument naming the bad field (syntax, width 0,
  /// beyond bit 63, overlapping fields, duplicate names).
  static CellIdEncoding Parse(std::string_view text);

  const std::vector<CellIdField>& fields() const { return fields_; }
  /// Index of the field called `name`, or -1.
  int Find(std::string_view name) const;
  /// Value of field `f` in `cell_id` (sign-extended for signed fields).
  static int64_t Get(uint64_t cell_id, const CellIdField& f);
  /// Sets field `f` of *cell_id to `value`. Throws std::out_of_range if it does not fit.
  static void Set(uint64_t* cell_id, const CellIdField& f, int64_t value);
  /// The 64-bit ID from LCIO's two 32-bit words.
  static uint64_t Combine(int32_t cell_id0, int32_t cell_id1) {
    return uint64_t{static_cast<uint32_t>(cell_id0)} |
           uint64_t{static_cast<uint32_t>(cell_id1)} << 32;
  }

 private:
  std::vector<CellIdField> fields_;
};

/// Maps cell IDs to the toolkit's 0-based pads (i, j, k) through the fields I, J, K, each
/// found as "X" (stores X) or "X-1" (stores X − 1), with X 1-based (I, J = 1 … 96, K = 1 … 48):
/// i = I − 1, j = J − 1, k = K − 1.
class PadDecoder {
 public:
  /// Throws std::invalid_argument if the encoding lacks one of I, J, K (as X or X-1).
  explicit PadDecoder(const CellIdEncoding& encoding);
  /// 0-based (i, j, k); may be out of any geometry (the caller validates).
  void Decode(uint64_t cell_id, int64_t* i, int64_t* j, int64_t* k) const {
    // Wrapping addition: a 64-bit field holding INT64_MIN must not overflow (the result is
    // outside any geometry either way).
    const auto add = [](int64_t v, int64_t bias) {
      return static_cast<int64_t>(static_cast<uint64_t>(v) + static_cast<uint64_t>(bias));
    };
    *i = add(CellIdEncoding::Get(cell_id, fields_[0]), bias_[0]);
    *j = add(CellIdEncoding::Get(cell_id, fields_[1]), bias_[1]);
    *k = add(CellIdEncoding::Get(cell_id, fields_[2]), bias_[2]);
  }
  /// Inverse of Decode (other fields 0). Throws std::out_of_range if a value does not fit.
  uint64_t Encode(int64_t i, int64_t j, int64_t k) const;

 private:
  CellIdField fields_[3];
  int64_t bias_[3] = {0, 0, 0};  // added to the stored value to get the 0-based index
};

}  // namespace sdhcal::lcio
