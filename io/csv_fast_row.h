// The fast path of the hits CSV reader (issue 18): parses the rest of a row after its event
// number as the writers produce it, "I,J,K,T[,S]\n" (or "\r\n"), with SSE2 over 16 bytes at
// once instead of a loop per byte. It takes 1 or 2 digits for I, J, K, T (the geometries in
// use have fewer than 100 pads a side and layers) and 1 … 4 for the last field, which only
// as S may be led by '-'. Anything else gives 0, and the reader falls back to its plain
// parser (ReadRowReference), which then accepts the line or gives its exact error: the fast
// path only has to agree with it on the lines it accepts.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace sdhcal::csv_fast {

/// Bytes ParseFields reads at its argument: the line and whatever the buffer holds next.
inline constexpr size_t kWindow = 16;

/// One bit per byte of the window (bit b: byte b), and at each digit the value of the run of
/// up to 4 digits that ends there as low + 100 · high (unspecified at other bytes).
struct Window {
  uint32_t digit = 0, comma = 0, minus = 0, newline = 0, cr = 0;
  alignas(16) uint8_t low[kWindow] = {};
  alignas(16) uint8_t high[kWindow] = {};
};

/// Byte by byte: the portable version and the oracle of the SSE2 one.
inline void ScanPlain(const char* q, Window* w) {
  *w = Window();
  for (size_t b = 0; b < kWindow; ++b) {
    const char c = q[b];
    const uint32_t bit = uint32_t{1} << b;
    if (c >= '0' && c <= '9') w->digit |= bit;
    if (c == ',') w->comma |= bit;
    if (c == '-') w->minus |= bit;
    if (c == '\n') w->newline |= bit;
    if (c == '\r') w->cr |= bit;
    if (!(w->digit & bit)) continue;
    unsigned v = 0, scale = 1;
    for (size_t n = 0; n < 4 && n <= b && q[b - n] >= '0' && q[b - n] <= '9'; ++n, scale *= 10) {
      v += static_cast<unsigned>(q[b - n] - '0') * scale;
    }
    w->low[b] = static_cast<uint8_t>(v % 100);
    w->high[b] = static_cast<uint8_t>(v / 100);
  }
}

inline void Scan(const char* q, Window* w) {
#if defined(__SSE2__)
  const __m128i x = _mm_loadu_si128(reinterpret_cast<const __m128i*>(q));
  const auto mask = [](__m128i m) { return static_cast<uint32_t>(_mm_movemask_epi8(m)); };
  const auto eq = [&](char c) { return _mm_cmpeq_epi8(x, _mm_set1_epi8(c)); };
  // Signed compares: bytes ≥ 0x80 are negative, so below '0'.
  const __m128i is_digit = _mm_and_si128(_mm_cmpgt_epi8(x, _mm_set1_epi8('0' - 1)),
                                         _mm_cmplt_epi8(x, _mm_set1_epi8('9' + 1)));
  w->digit = mask(is_digit);
  w->comma = mask(eq(','));
  w->minus = mask(eq('-'));
  w->newline = mask(eq('\n'));
  w->cr = mask(eq('\r'));
  // d[b] = digit value or 0; dn[b] = d[b − n] while bytes b − 1 … b − n + 1 are digits, so the
  // run's value ending at b is (d + 10·d1) + 100·(d2 + 10·d3), each bracket ≤ 99.
  const __m128i d = _mm_and_si128(_mm_sub_epi8(x, _mm_set1_epi8('0')), is_digit);
  const __m128i run1 = _mm_slli_si128(is_digit, 1);
  const __m128i run2 = _mm_and_si128(run1, _mm_slli_si128(is_digit, 2));
  const __m128i d1 = _mm_slli_si128(d, 1);
  const __m128i d2 = _mm_and_si128(_mm_slli_si128(d, 2), run1);
  const __m128i d3 = _mm_and_si128(_mm_slli_si128(d, 3), run2);
  // ×10 as ×8 + ×2 in 16-bit lanes: no byte exceeds 90, so no bit crosses into the next.
  const auto times10 = [](__m128i v) {
    return _mm_add_epi8(_mm_slli_epi16(v, 3), _mm_slli_epi16(v, 1));
  };
  _mm_store_si128(reinterpret_cast<__m128i*>(w->low), _mm_add_epi8(d, times10(d1)));
  _mm_store_si128(reinterpret_cast<__m128i*>(w->high), _mm_add_epi8(d2, times10(d3)));
#else
  ScanPlain(q, w);
#endif
}

/// The line shapes ParseFields takes for n fields, by the bits of their commas and their end
/// (`key`): fields 1 … n − 1 of 1 or 2 bytes, the last of 1 … 5 (5 only as '-' and 4 digits).
/// A hash table, so that a line's field ends are one look-up instead of a search bit by bit.
struct Shapes {
  static constexpr int kBits = 10;
  struct Entry {
    uint32_t key = 0;      // 0: empty (a real key has the end bit)
    uint8_t last[5] = {};  // the last byte of each field
    bool sign = false;     // the last field must start with '-'
  };
  uint32_t multiplier = 0;
  Entry entry[1 << kBits];

  static uint32_t Slot(uint32_t key, uint32_t multiplier) {
    return (key * multiplier) >> (32 - kBits);
  }
  const Entry& Find(uint32_t key) const { return entry[Slot(key, multiplier)]; }

  explicit Shapes(int n) {
    std::vector<Entry> all;
    for (uint32_t lengths = 0; lengths < (1u << (n - 1)) * 5; ++lengths) {
      Entry e;
      int at = -1;  // the separator before the field
      for (int f = 0; f < n; ++f) {
        at += 1 + (f < n - 1 ? 1 + (lengths >> f & 1) : 1 + static_cast<int>(lengths >> (n - 1)));
        e.last[f] = static_cast<uint8_t>(at - 1);
        e.key |= uint32_t{1} << at;
      }
      e.sign = lengths >> (n - 1) == 4;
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

/// Parses the n fields of "F1,…,Fn\n" (or "\r\n") at q into v[0 … n) as std::from_chars
/// reads int64s, when the first n − 1 fields are 1 or 2 digits and the last 1 … 4 (led by
/// '-' when `signed_last`), and the line is within the window. Returns the bytes up to and
/// with the newline, or 0 for any other line. `shapes` is ShapesOf<n>().
template <int n, bool signed_last>
__attribute__((always_inline)) inline size_t ParseFields(const char* q, const Shapes& shapes,
                                                         int64_t* v) {
  Window w;
  Scan(q, &w);
  const uint32_t newline = w.newline & (0u - w.newline);  // the first one
  if (newline == 0) return 0;
  const int end = __builtin_ctz(newline) - ((w.cr << 1) & newline ? 1 : 0);
  const uint32_t content = (uint32_t{1} << end) - 1;
  const uint32_t comma = w.comma & content;
  const Shapes::Entry& shape = shapes.Find(comma | (uint32_t{1} << end));
  const uint32_t sign = signed_last ? w.minus & (uint32_t{4} << shape.last[n - 2]) : 0;
  // The commas are the shape's; every other byte is a digit but a sign that leads the last
  // field and is followed by a digit.
  if (shape.key != (comma | (uint32_t{1} << end)) ||
      ((w.digit & content) | comma | sign) != content || ((sign << 1) & ~w.digit) != 0 ||
      (shape.sign && sign == 0)) {
    return 0;
  }
  for (int f = 0; f < n - 1; ++f) v[f] = w.low[shape.last[f]];
  const int64_t last = w.low[end - 1] + 100 * w.high[end - 1];
  v[n - 1] = sign ? -last : last;
  return static_cast<size_t>(__builtin_ctz(newline)) + 1;
}

}  // namespace sdhcal::csv_fast
