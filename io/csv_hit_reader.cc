// The hits CSV reader. Each row first tries the fast path (io/csv_fast_row.h, an event
// number the same as the row before, checks as unsigned compares); whatever it does not take
// goes the plain way (ReadRowReference, AddReference), which is the code before issue 18 and
// so gives every error message as before. CsvHitReader<false> is that plain reader alone.
#include <algorithm>
#include <charconv>
#include <cstring>
#include <vector>

#include "core/printable.h"
#include "io/csv_fast_row.h"
#include "io/csv_hits.h"
#include "io/csv_hits_reference.h"
#include "io/input_error.h"
#include "io/line_reader.h"
#include "io/pad_set.h"

namespace sdhcal {
namespace {

enum Column { kEvent, kI, kJ, kK, kThreshold, kSegment, kNumColumns };
constexpr const char* kColumnNames[kNumColumns] = {"event", "i", "j", "k", "threshold", "segment"};

int HexDigit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  return -1;
}

// The inverse of EscapeMetadata. A '%' without two hex digits after it is kept as it is, so
// that files written before escaping ("efficiency=96%") read as before.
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
    AddReference(pending_, event);
    Row row;
    for (;;) {
      if constexpr (kFast) {
        if (fast_columns_ && has_segment_) AddFastRows<5>(event);
        if (fast_columns_ && !has_segment_) AddFastRows<4>(event);
      }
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
            "unknown column '" + Printable(name) + "' (expected event,i,j,k,threshold[,segment])");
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
    fast_columns_ = true;  // the fast path takes the writers' column order only
    for (size_t f = 0; f < order_.size(); ++f) fast_columns_ &= order_[f] == Column(f);
  }

  // Adds the rows of `event` that need nothing but the fast path, straight from the line
  // reader's buffer: the event number's text (with its comma) compared with that of the row
  // before as two words, the rest by csv_fast::ParseFields, every check of AddReference for
  // a hit that passes them all (a negative index wraps to a large unsigned one, so each range
  // is one compare). Stops before the first row that needs more (another event, any other
  // shape, a failed check, the buffer's end): the plain path reads it as before.
  template <int n_fields>
  void AddFastRows(Event* event) {
    const char* const start = lines_.buffered();
    const char* p = start;
    long rows = 0;
    if (prefix_event_ != event->event) prefix_len_ = 0;  // the text of an earlier event
    const csv_fast::Shapes& shapes = csv_fast::ShapesOf<n_fields>();
    for (;; ++rows) {
      uint64_t w[2];
      std::memcpy(w, p, sizeof w);  // within the buffer's slack; '\0' ends the data
      if ((((w[0] ^ prefix_[0]) & prefix_mask_[0]) | ((w[1] ^ prefix_[1]) & prefix_mask_[1])) !=
              0 ||
          prefix_len_ == 0) {
        if (!NewPrefix(p, w, event->event)) break;
      }
      int64_t v[n_fields];
      const size_t len = csv_fast::ParseFields<n_fields, n_fields == 5>(p + prefix_len_, shapes, v);
      if (len == 0) break;
      const uint64_t i = static_cast<uint64_t>(v[0]), j = static_cast<uint64_t>(v[1]),
                     k = static_cast<uint64_t>(v[2]), t = static_cast<uint64_t>(v[3]) - 1;
      if (i >= nx_ || j >= ny_ || k >= nk_ || t > 2) break;
      Hit h;
      h.i = static_cast<uint8_t>(i);
      h.j = static_cast<uint8_t>(j);
      h.k = static_cast<uint8_t>(k);
      h.threshold = static_cast<uint8_t>(t + 1);
      if constexpr (n_fields == 5) {
        if (v[4] < -1) break;  // and ≤ 9999 (4 digits), so within int32
        h.segment = static_cast<int32_t>(v[4]);
      }
      if (!pads_.Insert(h)) break;
      event->hits.push_back(h);
      p += prefix_len_ + len;
    }
    lines_.Skip(static_cast<size_t>(p - start), rows);
  }

  // For a row whose event text differs from the last one: true, remembering its text, when
  // it is the number `event`.
  bool NewPrefix(const char* p, const uint64_t (&w)[2], uint64_t event) {
    const size_t avail = static_cast<size_t>(lines_.buffered_end() - p);
    const char* comma = static_cast<const char*>(std::memchr(p, ',', std::min(avail, sizeof w)));
    if (!comma) return false;
    uint64_t value = 0;
    const std::from_chars_result r = std::from_chars(p, comma, value);
    if (r.ec != std::errc() || r.ptr != comma || value != event) return false;
    prefix_len_ = static_cast<size_t>(comma + 1 - p);
    char mask[sizeof w] = {};
    std::memset(mask, 0xFF, prefix_len_);
    std::memcpy(prefix_mask_, mask, sizeof w);
    prefix_[0] = w[0] & prefix_mask_[0];
    prefix_[1] = w[1] & prefix_mask_[1];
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
  // The geometry's ranges as unsigned bounds (a negative size is an empty range, as in
  // Geometry::Contains).
  uint64_t nx_ = static_cast<uint64_t>(std::max(0, geometry_.n_pads_x));
  uint64_t ny_ = static_cast<uint64_t>(std::max(0, geometry_.n_pads_y));
  uint64_t nk_ = static_cast<uint64_t>(std::max(0, geometry_.n_layers));
  PadSet pads_;
  LineReader lines_;
  RunMetadata metadata_;
  int64_t run_ = 0;
  std::vector<Column> order_;
  bool has_segment_ = false;
  Row pending_;
  bool has_pending_ = false;
  uint64_t previous_event_ = 0;
  bool have_previous_ = false;
  bool fast_columns_ = false;
  // The text "EVENT," of the last event number read by AddFastRows, as it lies in memory.
  uint64_t prefix_[2] = {}, prefix_mask_[2] = {};
  size_t prefix_len_ = 0;  // 0: none
  uint64_t prefix_event_ = 0;
};

}  // namespace

std::unique_ptr<HitReader> OpenCsvHitReader(const std::string& path, const Geometry& geometry,
                                            OutOfGeometry policy) {
  return std::make_unique<CsvHitReader<true>>(path, geometry, policy);
}

std::unique_ptr<HitReader> OpenCsvHitReaderReference(const std::string& path,
                                                     const Geometry& geometry,
                                                     OutOfGeometry policy) {
  return std::make_unique<CsvHitReader<false>>(path, geometry, policy);
}

}  // namespace sdhcal
