// The fast path of the hits CSV reader (issue 18): parses the rest of a row after its event
// number as the writers produce it, "I,J,K,T[,S]\n" (or "\r\n", chosen per file), with SSSE3
// over 16 bytes at once instead of a loop per byte. It takes 1 or 2 digits for I, J, K, T
// (the geometries in use have fewer than 100 pads a side and layers) and 1 … 4 bytes for the
// last field, which only as S may be led by '-'. Anything else gives 0, and the reader falls back
// to its plain parser (ReadRowReference), which then accepts the line or gives its exact error: the
// fast path only has to agree with it on the lines it accepts. Without SSSE3 (x86 CPUs before
// 2006–2011, other architectures) there is no fast path: Available() is false and the plain
// parser reads every row.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#include <immintrin.h>
#define SDHCAL_CSV_FAST 1
// Each function of the fast path is compiled for SSSE3 (pshufb, pmaddubsw) whatever the
// build's baseline; callers check Available() first.
#define SDHCAL_SSSE3 __attribute__((target("ssse3")))
#else
#define SDHCAL_CSV_FAST 0
#endif

namespace sdhcal::csv_fast {

/// Bytes ParseRow reads at its argument: the line and whatever the buffer holds next.
inline constexpr size_t kWindow = 16;

/// True when this build and CPU have the fast path.
inline bool Available() {
#if SDHCAL_CSV_FAST
  static const bool available = __builtin_cpu_supports("ssse3");
  return available;
#else
  return false;
#endif
}

/// The line shapes ParseRow takes for n fields, by the bits of their commas and their end
/// (`key`): fields 1 … n − 1 of 1 or 2 bytes, the last of 1 … 4.
/// A hash table, so that a line's field positions are one look-up instead of a search bit
/// by bit. Each shape carries the pshufb control that gathers its digits into 16-bit lanes
/// as (tens, ones) byte pairs: lane f < n − 1 is field f; the last field is lanes n − 1
/// (its last two digits) and n (the two before), so that its value is lane n − 1 + 100 ·
/// lane n. Lanes above hold 0.
struct Shapes {
  static constexpr int kBits = 10;
  struct Entry {
    uint32_t key = 0;       // 0: empty (a real key has the end bit)
    uint32_t sign_bit = 0;  // the last field's first byte, when it may be '-' (≥ 2 bytes)
    alignas(16) uint8_t gather[16] = {};
  };
  uint32_t multiplier = 0;
  Entry entry[1 << kBits];

  static uint32_t Slot(uint32_t key, uint32_t multiplier) {
    return (key * multiplier) >> (32 - kBits);
  }
  /// The table by value, for a loop to keep in registers (a Hit's bytes may alias anything,
  /// so a loop that stores hits would reload the multiplier from the table after each).
  struct Index {
    const Entry* entry;
    uint32_t multiplier;
    const Entry& Find(uint32_t key) const { return entry[Slot(key, multiplier)]; }
  };
  Index index() const { return Index{entry, multiplier}; }

  explicit Shapes(int n) {
    std::vector<Entry> all;
    for (uint32_t lengths = 0; lengths < (1u << (n - 1)) * 4; ++lengths) {
      Entry e;
      for (uint8_t& g : e.gather) g = 0x80;  // pshufb: 0
      // Byte f of a position list: that byte of the window; kNone: a 0.
      constexpr int kNone = -1;
      const auto set = [&](int lane, int tens, int ones) {
        e.gather[2 * lane] = tens == kNone ? 0x80 : static_cast<uint8_t>(tens);
        e.gather[2 * lane + 1] = ones == kNone ? 0x80 : static_cast<uint8_t>(ones);
      };
      int start = 0;  // the field's first byte
      for (int f = 0; f < n; ++f) {
        const int length = f < n - 1 ? 1 + (lengths >> f & 1) : 1 + static_cast<int>(lengths >> f);
        const int last = start + length - 1;
        const auto digit = [&](int back) { return last - back >= start ? last - back : kNone; };
        if (f < n - 1) {
          set(f, digit(1), last);
        } else {
          set(f, digit(1), last);
          set(f + 1, digit(3), digit(2));
          if (length >= 2) e.sign_bit = uint32_t{1} << start;
        }
        e.key |= uint32_t{1} << (last + 1);  // the comma, or the end of the line
        start = last + 2;
      }
      all.push_back(e);
    }
    // The first multiplier that puts every shape in a slot of its own (found in ~20 tries).
    for (uint32_t m = 0x9E3779B1u;; m += 2) {
      std::vector<bool> used(1 << kBits);
      bool ok = true;
      for (const Entry& e : all) {
        ok = ok && !used[Slot(e.key, m)];
        if (ok) used[Slot(e.key, m)] = true;
      }
      if (!ok) continue;
      multiplier = m;
      for (const Entry& e : all) entry[Slot(e.key, m)] = e;
      return;
    }
  }
};

template <int n>
const Shapes& ShapesOf() {
  static const Shapes shapes(n);
  return shapes;
}

#if SDHCAL_CSV_FAST
/// Parses the n fields of "F1,…,Fn\n" (or "\r\n" when `crlf`) at q, when the first n − 1
/// fields are 1 or 2 digits and the last 1 … 4 bytes of digits (led by '-' when
/// `signed_last`), and the line is within the window: returns the bytes up to and with the
/// newline, the digits in *lanes as Shapes describes, and in *negative whether the last field
/// has a '-'. Returns 0 for any other line. `shapes` is ShapesOf<n>().index().
template <int n, bool signed_last, bool crlf>
SDHCAL_SSSE3 __attribute__((always_inline)) inline size_t ParseRow(const char* q,
                                                                   Shapes::Index shapes,
                                                                   __m128i* lanes, bool* negative) {
  const __m128i x = _mm_loadu_si128(reinterpret_cast<const __m128i*>(q));
  const auto mask = [](__m128i m) { return static_cast<uint32_t>(_mm_movemask_epi8(m)); };
  const auto eq = [&](char c) { return _mm_cmpeq_epi8(x, _mm_set1_epi8(c)); };
  const uint32_t newline = mask(eq('\n'));
  if (newline == 0) return 0;
  const int stop = __builtin_ctz(newline);
  int end = stop;
  if constexpr (crlf) {
    if (stop == 0 || !(mask(eq('\r')) >> (stop - 1) & 1)) return 0;
    end = stop - 1;
  }
  const uint32_t content = (uint32_t{1} << end) - 1;
  // A digit's value, or another byte wrapped above 9.
  const __m128i value = _mm_sub_epi8(x, _mm_set1_epi8('0'));
  const __m128i is_digit = _mm_cmpeq_epi8(_mm_min_epu8(value, _mm_set1_epi8(9)), value);
  const uint32_t comma = mask(eq(',')) & content;
  const uint32_t key = comma | (uint32_t{1} << end);
  const Shapes::Entry& shape = shapes.Find(key);
  const uint32_t sign = signed_last ? mask(eq('-')) & shape.sign_bit : 0;
  // The commas are the shape's; every other byte is a digit but a sign that leads the last
  // field (of ≥ 2 bytes, so a digit follows it).
  if (shape.key != key || ((mask(is_digit) & content) | comma | sign) != content) return 0;
  const __m128i gathered =
      _mm_shuffle_epi8(_mm_and_si128(value, is_digit),
                       _mm_load_si128(reinterpret_cast<const __m128i*>(shape.gather)));
  *lanes = _mm_maddubs_epi16(gathered, _mm_set1_epi16(0x010A));  // 10 · tens + ones
  *negative = sign != 0;
  return static_cast<size_t>(stop) + 1;
}

/// ParseRow with the fields as std::from_chars reads them into int64s (the tests' view).
template <int n, bool signed_last, bool crlf>
SDHCAL_SSSE3 inline size_t ParseFields(const char* q, const Shapes& shapes, int64_t* v) {
  __m128i lanes;
  bool negative = false;
  const size_t length = ParseRow<n, signed_last, crlf>(q, shapes.index(), &lanes, &negative);
  if (length == 0) return 0;
  alignas(16) int16_t lane[8];
  _mm_store_si128(reinterpret_cast<__m128i*>(lane), lanes);
  for (int f = 0; f < n - 1; ++f) v[f] = lane[f];
  const int64_t last = lane[n - 1] + 100 * lane[n];
  v[n - 1] = negative ? -last : last;
  return length;
}
#endif

}  // namespace sdhcal::csv_fast
