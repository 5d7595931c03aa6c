// The hits CSV writer; the reader is io/csv_hit_reader.cc.
#include "io/csv_hits.h"

#include <cstring>

#include "io/atomic_file.h"
#include "io/csv_metadata.h"
#include "io/hit_checks.h"

namespace sdhcal {
namespace {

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
  CsvHitWriter(const std::string& path, const RunMetadata& metadata, bool with_segment,
               bool with_time)
      : out_(path),
        with_segment_(with_segment),
        with_time_(with_time),
        checks_(path, with_segment, CheckMetadataForWriting(path, metadata, {}), with_time) {
    std::string head;
    for (const auto& [k, v] : metadata.entries()) {
      head += "# " + EscapeMetadata(k, true) + "=" + EscapeMetadata(v, false) + "\n";
    }
    head += with_segment ? "event,i,j,k,threshold,segment" : "event,i,j,k,threshold";
    head += with_time ? ",time_ns\n" : "\n";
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
      if (with_time_) {
        *p++ = ',';
        p = WriteInt(p, *event.time_ns);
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
  bool with_time_;
  WrittenEventChecks checks_;
  std::string buffer_;
};

}  // namespace

std::unique_ptr<HitWriter> CreateCsvHitWriter(const std::string& path, const RunMetadata& metadata,
                                              bool with_segment, bool with_time) {
  return std::make_unique<CsvHitWriter>(path, metadata, with_segment, with_time);
}

}  // namespace sdhcal
