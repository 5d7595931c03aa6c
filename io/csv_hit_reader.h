// The hits CSV reader's class (io/csv_hit_reader.cc; users call OpenCsvHitReader,
// io/csv_hits.h). Each row first tries the fast path (io/csv_fast_row.h, an event number the
// same as the row before, checks as unsigned compares); whatever it does not take goes the
// plain way (ReadRowReference, AddReference), which is the code before issue 18 and so gives
// every error message as before. CsvHitReader<false> is that plain reader alone: the oracle
// of tests/io/csv_fast_oracle_test.cc (tests/io/csv_hits_reference.h), which io itself never
// instantiates. Internal to io and its tests.
#pragma once

#include <algorithm>
#include <charconv>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

#include "core/printable.h"
#include "io/csv_fast_row.h"
#include "io/csv_hits.h"
#include "io/csv_metadata.h"
#include "io/input_error.h"
#include "io/line_reader.h"
#include "io/pad_set.h"

namespace sdhcal::csv_detail {

static_assert(offsetof(Hit, i) == 0 && offsetof(Hit, j) == 1 && offsetof(Hit, k) == 2 &&
                  offsetof(Hit, threshold) == 3 && offsetof(Hit, segment) == 4 &&
                  sizeof(Hit) == 8 && std::is_trivially_copyable_v<Hit>,
              "AddFastRows writes a Hit as i, j, k, threshold and segment in 8 bytes");

enum Column { kEvent, kI, kJ, kK, kThreshold, kSegment, kTime, kNumColumns };
constexpr const char* kColumnNames[kNumColumns] = {"event", "i",       "j",      "k",
                                                   "threshold", "segment", "time_ns"};

// One parsed CSV row, before it is turned into a Hit.
struct Row {
  uint64_t event = 0;
  int64_t v[kNumColumns] = {};
  long line = 0;
};

template <bool kFast>
class CsvHitReader final : public HitReader {
 public:
  CsvHitReader(const std::string& path, const Geometry& geometry, OutOfGeometry policy)
      : HitReader(path, policy),
        geometry_(geometry),
        pads_(geometry),
        lines_(path, "hits CSV", kMaxCsvLineBytes) {
    // The file belongs to the member `lines_`: when ReadHeader throws, no destructor of this
    // class runs, but members are destroyed, so the descriptor is not leaked (the CSV fuzzer
    // once found EMFILE after ~1000 bad files with a raw FILE*).
    ReadHeader();
  }

  const RunMetadata& metadata() const override { return metadata_; }
  bool has_segment() const override { return has_segment_; }
  bool has_time() const override { return has_time_; }

  bool Next(Event* event) override {
    event->run = run_;
    event->hits.clear();
    if (!has_pending_ && !ReadRowReference(&pending_)) return false;
    has_pending_ = false;
    event->event = pending_.event;
    if (pending_.event > kMaxEventNumber) {
      throw InputError::AtLine(path_, pending_.line,
                               "column 'event': " + EventOutOfRange(pending_.event));
    }
    if (have_previous_ && pending_.event <= previous_event_) {
      throw InputError::AtLine(path_, pending_.line,
                               "event " + std::to_string(pending_.event) + " after event " +
                                   std::to_string(previous_event_) +
                                   ": event numbers must increase and each event's rows "
                                   "must be contiguous");
    }
    if (has_time_) {
      event->time_ns = pending_.v[kTime];
    } else {
      event->time_ns.reset();
    }
    AddReference(pending_, event);
    Row row;
    for (;;) {
#if SDHCAL_CSV_FAST
      if constexpr (kFast) {
        if (fast_columns_) {
          if (has_segment_) crlf_ ? AddFastRows<5, true>(event) : AddFastRows<5, false>(event);
          if (!has_segment_) crlf_ ? AddFastRows<4, true>(event) : AddFastRows<4, false>(event);
        }
      }
#endif
      if (!ReadRowReference(&row)) break;
      if (row.event != event->event) {
        pending_ = row;
        has_pending_ = true;
        break;
      }
      AddReference(row, event);
    }
    pads_.Clear(event->hits);
    previous_event_ = event->event;
    have_previous_ = true;
    return true;
  }

 private:
  void ReadHeader() {
    std::string_view line;
    for (;;) {
      if (!lines_.Next(&line)) throw lines_.NoHeader("header line");
      if (line.empty() || line[0] != '#') break;
      std::string_view body = line.substr(1);
      while (!body.empty() && body.front() == ' ') body.remove_prefix(1);
      const size_t eq = body.find('=');
      if (eq == 0 || eq == std::string_view::npos) {
        throw InputError::AtLine(path_, lines_.line(), "metadata line must be '# key=value'");
      }
      const std::string problem = metadata_.AddFromFile(UnescapeMetadata(body.substr(0, eq)),
                                                        UnescapeMetadata(body.substr(eq + 1)));
      if (!problem.empty()) throw InputError::AtLine(path_, lines_.line(), problem);
    }
    try {
      run_ = metadata_.run();
    } catch (const std::exception& e) {
      throw InputError(path_ + ": " + e.what());
    }
    size_t start = 0;
    bool seen[kNumColumns] = {};
    while (start <= line.size()) {
      size_t comma = line.find(',', start);
      if (comma == std::string_view::npos) comma = line.size();
      const std::string_view name = line.substr(start, comma - start);
      int c = 0;
      while (c < kNumColumns && name != kColumnNames[c]) ++c;
      if (c == kNumColumns) {
        throw InputError::AtLine(
            path_, lines_.line(),
            "unknown column '" + Printable(name) +
                "' (expected event,i,j,k,threshold[,segment][,time_ns])");
      }
      if (seen[c]) {
        throw InputError::AtLine(path_, lines_.line(),
                                 "duplicate column '" + Printable(name) + "'");
      }
      seen[c] = true;
      order_.push_back(static_cast<Column>(c));
      start = comma + 1;
    }
    for (int c = 0; c < kSegment; ++c) {
      if (!seen[c]) {
        throw InputError::AtLine(path_, lines_.line(),
                                 std::string("missing column '") + kColumnNames[c] + "'");
      }
    }
    has_segment_ = seen[kSegment];
    has_time_ = seen[kTime];
    // The fast path knows the 4- and 5-field rows only; a file with times goes the plain way.
    fast_columns_ = csv_fast::Available() && !has_time_;  // and only the writers' column order
    // The rows are expected to end as the header does (the line reader keeps what follows
    // the view, "\n" or "\r\n"); a row that ends otherwise goes the plain way.
    crlf_ = line.data()[line.size()] == '\r';
    for (size_t f = 0; f < order_.size(); ++f) fast_columns_ &= order_[f] == Column(f);
  }

#if SDHCAL_CSV_FAST
  // Adds the rows of `event` that need nothing but the fast path, straight from the line
  // reader's buffer: the row's first 16 bytes compared with the event number's text (with
  // its comma) of the row before, the rest by csv_fast::ParseRow, every check of
  // AddReference for a hit that passes them all as one compare of the digit lanes with
  // their ranges. Stops before the first row that needs more (another event, any other
  // shape, a failed check, the buffer's end): the plain path reads it as before. What the
  // loop uses is in locals and the hits go to a local batch first: a Hit's bytes may alias
  // anything, so a store straight into the vector would make the compiler reload it all.
  template <int n_fields, bool crlf>
  SDHCAL_SSSE3 void AddFastRows(Event* event) {
    const char* const start = lines_.buffered();
    const char* p = start;
    long rows = 0;
    if (prefix_event_ != event->event) prefix_len_ = 0;  // the text of an earlier event
    const csv_fast::Shapes::Index shapes = csv_fast::ShapesOf<n_fields>().index();
    // Each lane's value v passes when low < v < high (Shapes has the lanes): I, J, K within
    // the geometry, T in 1 … 3 (with no digits before its last two when it is the last
    // field), S's two pairs of digits, and 0 in the lanes above.
    const auto bound = [](int n) { return static_cast<int16_t>(std::clamp(n, 0, 32767)); };
    const int16_t nx = bound(geometry_.n_pads_x), ny = bound(geometry_.n_pads_y);
    const __m128i low = _mm_setr_epi16(-1, -1, -1, 0, -1, -1, -1, -1);
    const __m128i high = n_fields == 5
                             ? _mm_setr_epi16(nx, ny, bound(geometry_.n_layers), 4, 100, 100, 1, 1)
                             : _mm_setr_epi16(nx, ny, bound(geometry_.n_layers), 4, 1, 1, 1, 1);
    // pmaddwd: i + nx · j, k (times nx · ny below: it may not fit 16 bits), S, 0.
    const __m128i weights = _mm_setr_epi16(1, nx, 1, 0, 1, 100, 0, 0);
    const uint32_t layer_pads = static_cast<uint32_t>(nx) * static_cast<uint32_t>(ny);
    uint64_t* const pad_bits = pads_.words();
    // Raw storage: the hits are written whole (no default values first) and then copied.
    constexpr size_t kBatch = 256;
    alignas(Hit) unsigned char batch_bytes[kBatch * sizeof(Hit)];
    Hit* const batch = reinterpret_cast<Hit*>(batch_bytes);
    // The inner loop makes no call, so that all of this stays in registers; the outer one
    // takes a new event text and empties the batch.
    for (bool more = true; more;) {
      if (prefix_len_ == 0 || !PrefixMatches(p)) {
        if (!NewPrefix(p, event->event)) break;
      }
      const __m128i prefix = _mm_load_si128(reinterpret_cast<const __m128i*>(prefix_));
      const __m128i after_prefix = _mm_load_si128(reinterpret_cast<const __m128i*>(prefix_after_));
      const size_t prefix_len = prefix_len_;
      size_t batched = 0;
      more = false;
      while (batched < kBatch) {
        // Within the buffer's slack; '\0' ends the data.
        const __m128i head = _mm_loadu_si128(reinterpret_cast<const __m128i*>(p));
        if (_mm_movemask_epi8(_mm_or_si128(_mm_cmpeq_epi8(head, prefix), after_prefix)) != 0xFFFF) {
          more = true;  // perhaps the next event's first row, perhaps more of this event
          break;
        }
        __m128i lanes;
        bool negative = false;
        const size_t len = csv_fast::ParseRow<n_fields, n_fields == 5, crlf>(p + prefix_len, shapes,
                                                                             &lanes, &negative);
        if (len == 0) break;
        const __m128i in_range =
            _mm_and_si128(_mm_cmpgt_epi16(lanes, low), _mm_cmpgt_epi16(high, lanes));
        if (_mm_movemask_epi8(in_range) != 0xFFFF) break;
        const __m128i sums = _mm_madd_epi16(lanes, weights);
        uint64_t segment = static_cast<uint32_t>(-1);
        if constexpr (n_fields == 5) {
          const int32_t s = _mm_cvtsi128_si32(_mm_shuffle_epi32(sums, 2));
          if (negative && s > 1) break;  // below -1
          segment = static_cast<uint32_t>(negative ? -s : s);
        }
        const uint32_t pad = static_cast<uint32_t>(_mm_cvtsi128_si32(sums)) +
                             static_cast<uint32_t>(_mm_extract_epi16(lanes, 2)) * layer_pads;
        uint64_t& word = pad_bits[pad >> 6];
        const uint64_t bit = uint64_t{1} << (pad & 63);
        if (word & bit) break;  // twice in the event: the plain path gives the error
        word |= bit;
        // Lanes 0 … 3 as bytes are i, j, k, threshold, a Hit's first four bytes; then S.
        const uint64_t hit =
            static_cast<uint32_t>(_mm_cvtsi128_si32(_mm_packus_epi16(lanes, lanes))) | segment
                                                                                           << 32;
        std::memcpy(batch_bytes + batched * sizeof(Hit), &hit, sizeof hit);
        ++batched;
        ++rows;
        p += prefix_len + len;
      }
      event->hits.insert(event->hits.end(), batch, batch + batched);
      more = more || batched == kBatch;
    }
    lines_.Skip(static_cast<size_t>(p - start), rows);
  }

  // Whether the row at p starts with the event text of the rows before.
  SDHCAL_SSSE3 bool PrefixMatches(const char* p) const {
    const __m128i head = _mm_loadu_si128(reinterpret_cast<const __m128i*>(p));
    const __m128i prefix = _mm_load_si128(reinterpret_cast<const __m128i*>(prefix_));
    const __m128i after = _mm_load_si128(reinterpret_cast<const __m128i*>(prefix_after_));
    return _mm_movemask_epi8(_mm_or_si128(_mm_cmpeq_epi8(head, prefix), after)) == 0xFFFF;
  }
#endif

  // For a row whose event text differs from the last one: true, remembering its text, when
  // it is the number `event`.
  bool NewPrefix(const char* p, uint64_t event) {
    const size_t avail = static_cast<size_t>(lines_.buffered_end() - p);
    const char* comma =
        static_cast<const char*>(std::memchr(p, ',', std::min(avail, sizeof prefix_)));
    if (!comma) return false;
    uint64_t value = 0;
    const std::from_chars_result r = std::from_chars(p, comma, value);
    if (r.ec != std::errc() || r.ptr != comma || value != event) return false;
    prefix_len_ = static_cast<size_t>(comma + 1 - p);
    for (size_t b = 0; b < sizeof prefix_; ++b) {
      prefix_[b] = b < prefix_len_ ? p[b] : 0;
      prefix_after_[b] = b < prefix_len_ ? 0 : 0xFF;
    }
    prefix_event_ = event;
    return true;
  }

  // The plain row parser: one std::from_chars per field.
  bool ReadRowReference(Row* row) {
    std::string_view line;
    if (!lines_.Next(&line)) return false;
    row->line = lines_.line();
    const char* p = line.data();
    const char* end = p + line.size();
    const size_t n = order_.size();
    // Hot loop: from_chars stops at the first non-digit, which must be the separator.
    for (size_t f = 0; f < n; ++f) {
      const Column c = order_[f];
      const std::from_chars_result r =
          c == kEvent ? std::from_chars(p, end, row->event) : std::from_chars(p, end, row->v[c]);
      const bool last = f + 1 == n;
      if (r.ec == std::errc() && (last ? r.ptr == end : (r.ptr != end && *r.ptr == ','))) {
        p = r.ptr + 1;
        continue;
      }
      const char* field_end = static_cast<const char*>(std::memchr(p, ',', end - p));
      if (!field_end) field_end = end;
      if (r.ec == std::errc() && r.ptr == field_end) {
        throw InputError::AtLine(path_, lines_.line(),
                                 "expected " + std::to_string(n) + " fields, found " +
                                     (last ? std::string("more") : std::to_string(f + 1)));
      }
      const char* what =
          r.ec == std::errc::result_out_of_range ? "' is out of range" : "' is not an integer";
      throw InputError::AtLine(path_, lines_.line(),
                               std::string("column '") + kColumnNames[c] + "': '" +
                                   Printable(std::string_view(p, field_end - p)) + what);
    }
    return true;
  }

  // The plain checks, each with its message, in the order of the format's rules.
  void AddReference(const Row& row, Event* event) {
    const int64_t i = row.v[kI], j = row.v[kJ], k = row.v[kK], t = row.v[kThreshold];
    if (!geometry_.Contains(i, j, k)) {
      if (DropOutOfGeometry()) return;
      std::string reason;
      if (i < 0 || i >= geometry_.n_pads_x) {
        reason =
            "i=" + std::to_string(i) + " is outside 0 … " + std::to_string(geometry_.n_pads_x - 1);
      } else if (j < 0 || j >= geometry_.n_pads_y) {
        reason =
            "j=" + std::to_string(j) + " is outside 0 … " + std::to_string(geometry_.n_pads_y - 1);
      } else {
        reason =
            "k=" + std::to_string(k) + " is outside 0 … " + std::to_string(geometry_.n_layers - 1);
      }
      throw InputError::AtLine(path_, row.line, reason + kOutOfGeometryHint);
    }
    if (t < 1 || t > 3) {
      throw InputError::AtLine(path_, row.line,
                               "threshold=" + std::to_string(t) + " is outside 1 … 3");
    }
    if (has_time_ && row.v[kTime] != *event->time_ns) {
      throw InputError::AtLine(path_, row.line,
                               "time_ns=" + std::to_string(row.v[kTime]) + " differs from " +
                                   std::to_string(*event->time_ns) + " on the event's first row: "
                                   "an event has one time");
    }
    Hit h;
    h.i = static_cast<uint8_t>(i);
    h.j = static_cast<uint8_t>(j);
    h.k = static_cast<uint8_t>(k);
    h.threshold = static_cast<uint8_t>(t);
    if (has_segment_) {
      const int64_t s = row.v[kSegment];
      if (s < -1 || s > INT32_MAX) {
        throw InputError::AtLine(path_, row.line,
                                 "segment=" + std::to_string(s) + " must be -1 or a segment id");
      }
      h.segment = static_cast<int32_t>(s);
    }
    if (!pads_.Insert(h)) {
      pads_.Clear(event->hits);  // keep the set consistent for a caller that goes on
      throw InputError::AtLine(path_, row.line,
                               "pad (i=" + std::to_string(i) + ", j=" + std::to_string(j) +
                                   ", k=" + std::to_string(k) + ") appears twice in event " +
                                   std::to_string(row.event));
    }
    event->hits.push_back(h);
  }

  Geometry geometry_;
  PadSet pads_;
  LineReader lines_;
  RunMetadata metadata_;
  int64_t run_ = 0;
  std::vector<Column> order_;
  bool has_segment_ = false;
  bool has_time_ = false;
  Row pending_;
  bool has_pending_ = false;
  uint64_t previous_event_ = 0;
  bool have_previous_ = false;
  bool fast_columns_ = false;
  bool crlf_ = false;  // the header line ends with "\r\n"
  // The text "EVENT," of the last event number read by AddFastRows, as it lies in memory,
  // and 0xFF at each byte after it.
  alignas(16) char prefix_[16] = {};
  alignas(16) uint8_t prefix_after_[16] = {};
  size_t prefix_len_ = 0;  // 0: none
  uint64_t prefix_event_ = 0;
};

}  // namespace sdhcal::csv_detail
