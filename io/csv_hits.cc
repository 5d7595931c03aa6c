#include "io/csv_hits.h"

#include <charconv>
#include <cstring>
#include <vector>

#include "core/printable.h"
#include "io/atomic_file.h"
#include "io/hit_checks.h"
#include "io/input_error.h"
#include "io/line_reader.h"
#include "io/pad_set.h"

namespace sdhcal {
namespace {

enum Column { kEvent, kI, kJ, kK, kThreshold, kSegment, kNumColumns };
constexpr const char* kColumnNames[kNumColumns] = {"event", "i",         "j",
                                                   "k",     "threshold", "segment"};

// Metadata lines are "# key=value" (docs/FORMAT.md): the bytes such a line cannot carry are
// written as %XX (two hex digits): control bytes (newline, CR, tab, NUL, …), DEL and '%'
// itself; in a key also '=' and a leading space (the reader splits at the first '=' and skips
// the spaces after '#'). Bytes 0x80 and above (UTF-8 or not) are written as they are.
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
    if (!has_pending_ && !ReadRow(&pending_)) return false;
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
    Add(pending_, event);
    Row row;
    while (ReadRow(&row)) {
      if (row.event != event->event) {
        pending_ = row;
        has_pending_ = true;
        break;
      }
      Add(row, event);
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
        throw InputError::AtLine(path_, lines_.line(),
                                 "unknown column '" + Printable(name) +
                                     "' (expected event,i,j,k,threshold[,segment])");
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
  }

  bool ReadRow(Row* row) {
    std::string_view line;
    if (!lines_.Next(&line)) return false;
    row->line = lines_.line();
    const char* p = line.data();
    const char* end = p + line.size();
    const size_t n = order_.size();
    // Hot loop: from_chars stops at the first non-digit, which must be the separator.
    for (size_t f = 0; f < n; ++f) {
      const Column c = order_[f];
      const std::from_chars_result r = c == kEvent ? std::from_chars(p, end, row->event)
                                                   : std::from_chars(p, end, row->v[c]);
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
      const char* what = r.ec == std::errc::result_out_of_range ? "' is out of range"
                                                                : "' is not an integer";
      throw InputError::AtLine(path_, lines_.line(),
                               std::string("column '") + kColumnNames[c] + "': '" +
                                   Printable(std::string_view(p, field_end - p)) + what);
    }
    return true;
  }

  void Add(const Row& row, Event* event) {
    const int64_t i = row.v[kI], j = row.v[kJ], k = row.v[kK], t = row.v[kThreshold];
    if (!geometry_.Contains(i, j, k)) {
      if (DropOutOfGeometry()) return;
      std::string reason;
      if (i < 0 || i >= geometry_.n_pads_x) {
        reason = "i=" + std::to_string(i) + " is outside 0 … " +
                 std::to_string(geometry_.n_pads_x - 1);
      } else if (j < 0 || j >= geometry_.n_pads_y) {
        reason = "j=" + std::to_string(j) + " is outside 0 … " +
                 std::to_string(geometry_.n_pads_y - 1);
      } else {
        reason = "k=" + std::to_string(k) + " is outside 0 … " +
                 std::to_string(geometry_.n_layers - 1);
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
};

// Writes the decimal digits of u at p (at most 20 characters); returns the end.
char* WriteUint(char* p, uint64_t u) {
  char digits[20];
  int n = 0;
  do {
    digits[n++] = static_cast<char>('0' + u % 10);
    u /= 10;
  } while (u != 0);
  while (n > 0) *p++ = digits[--n];
  return p;
}

char* WriteInt(char* p, int64_t v) {
  if (v >= 0) return WriteUint(p, static_cast<uint64_t>(v));
  *p++ = '-';
  return WriteUint(p, ~static_cast<uint64_t>(v) + 1);
}

class CsvHitWriter final : public HitWriter {
 public:
  CsvHitWriter(const std::string& path, const RunMetadata& metadata, bool with_segment)
      : out_(path),
        with_segment_(with_segment),
        checks_(path, with_segment, CheckMetadataForWriting(path, metadata, {})) {
    std::string head;
    for (const auto& [k, v] : metadata.entries()) {
      head += "# " + EscapeMetadata(k, true) + "=" + EscapeMetadata(v, false) + "\n";
    }
    head += with_segment ? "event,i,j,k,threshold,segment\n" : "event,i,j,k,threshold\n";
    out_.Write(head);
    buffer_.reserve(kFlushBytes + 256);
  }

  void Write(const Event& event) override {
    checks_.Check(event);
    char ev[24];
    const size_t ev_len = WriteUint(ev, event.event) - ev;
    for (const Hit& h : event.hits) {
      char line[96];
      char* p = line;
      std::memcpy(p, ev, ev_len);
      p += ev_len;
      *p++ = ',';
      p = WriteInt(p, h.i);
      *p++ = ',';
      p = WriteInt(p, h.j);
      *p++ = ',';
      p = WriteInt(p, h.k);
      *p++ = ',';
      p = WriteInt(p, h.threshold);
      if (with_segment_) {
        *p++ = ',';
        p = WriteInt(p, h.segment);
      }
      *p++ = '\n';
      buffer_.append(line, p - line);
    }
    if (buffer_.size() >= kFlushBytes) Flush();
  }

  void Close() override {
    Flush();
    out_.Commit();
  }

 private:
  static constexpr size_t kFlushBytes = 1 << 20;
  void Flush() {
    out_.Write(buffer_);
    buffer_.clear();
  }
  AtomicFile out_;
  bool with_segment_;
  WrittenEventChecks checks_;
  std::string buffer_;
};

}  // namespace

std::unique_ptr<HitReader> OpenCsvHitReader(const std::string& path, const Geometry& geometry,
                                            OutOfGeometry policy) {
  return std::make_unique<CsvHitReader>(path, geometry, policy);
}

std::unique_ptr<HitWriter> CreateCsvHitWriter(const std::string& path,
                                              const RunMetadata& metadata, bool with_segment) {
  return std::make_unique<CsvHitWriter>(path, metadata, with_segment);
}

}  // namespace sdhcal
