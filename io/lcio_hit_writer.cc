// The .slcio hit writer (io/lcio_hits.h): LCIO records the LCIO library reads, written
// atomically.
#include "io/lcio_hits.h"

#include <algorithm>
#include <climits>
#include <tuple>

#include "io/atomic_file.h"
#include "io/hit_checks.h"
#include "io/input_error.h"
#include "io/lcio_cellid.h"
#include "io/lcio_format.h"

namespace sdhcal {
namespace {

constexpr const char* kDetectorName = "SDHCAL";

class LcioHitWriter final : public HitWriter {
 public:
  LcioHitWriter(const std::string& path, const RunMetadata& metadata, bool with_segment,
                bool with_time, std::string collection)
      : out_(path), with_segment_(with_segment), with_time_(with_time),
        collection_(std::move(collection)),
        decoder_(lcio::CellIdEncoding::Parse(lcio::kSdhcalCellIdEncoding)),
        checks_(path, with_segment, std::nullopt, with_time) {
    // Our reader takes the segment parameter as the format's own: a key of that name would
    // not come back as metadata.
    const int64_t run =
        CheckMetadataForWriting(path, metadata, {kLcioSegmentParameter, kLcioTimeParameter});
    lcio::RunHeader h;
    h.run = CheckInt32(run, "run number");
    h.detector = kDetectorName;
    h.description = "sdhcal hits";
    for (const auto& [k, v] : metadata.entries()) h.parameters.strings.push_back({k, {v}});
    h.parameters.strings.push_back({kLcioSegmentParameter, {with_segment ? "1" : "0"}});
    // Only when times are written, so that files without them keep their bytes.
    if (with_time) h.parameters.strings.push_back({kLcioTimeParameter, {"1"}});
    body_.BeginBlock(lcio::kRunBlock, kLcioWriteVersion);
    lcio::WriteRunHeader(h, kLcioWriteVersion, &body_);
    body_.EndBlock();
    index_.push_back({h.run, -1, Position()});
    lcio::AppendRecord(lcio::kRunRecord, body_.bytes(), true, &buffer_);
    body_.clear();
  }

  void Write(const Event& event) override {
    checks_.Check(event);  // number in range and increasing, thresholds, segments, pads
    const int32_t run = CheckInt32(event.run, "run number");
    if (event.event > INT32_MAX) {
      throw OutputError(out_.final_path() + ": event number " + std::to_string(event.event) +
                        " does not fit LCIO's 32-bit field");
    }
    const int32_t number = static_cast<int32_t>(event.event);

    lcio::EventHeader h;
    h.run = run;
    h.event = number;
    if (with_time_) h.timestamp = *event.time_ns;
    h.detector = kDetectorName;
    h.collections.push_back({collection_, lcio::kCalorimeterHitType});
    body_.BeginBlock(lcio::kEventHeaderBlock, kLcioWriteVersion);
    lcio::WriteEventHeader(h, kLcioWriteVersion, &body_);
    body_.EndBlock();
    index_.push_back({run, number, Position()});
    lcio::AppendRecord(lcio::kEventHeaderRecord, body_.bytes(), true, &buffer_);
    body_.clear();

    body_.BeginBlock(collection_, kLcioWriteVersion);
    body_.U32(uint32_t{1} << lcio::kRchBitNoPtr);  // flag: no pointer tags, no position
    lcio::Parameters params;
    params.strings.push_back({lcio::kCellIdEncodingKey, {lcio::kSdhcalCellIdEncoding}});
    lcio::WriteParameters(params, kLcioWriteVersion, &body_);
    body_.U32(static_cast<uint32_t>(event.hits.size()));
    for (const Hit& hit : event.hits) {
      uint64_t id = 0;
      try {
        id = decoder_.Encode(hit.i, hit.j, hit.k);
      } catch (const std::out_of_range& e) {
        throw OutputError(out_.final_path() + ": event " + std::to_string(event.event) + ": " +
                          e.what());
      }
      body_.U32(static_cast<uint32_t>(id));
      body_.F32(static_cast<float>(hit.threshold));
      body_.I32(with_segment_ ? hit.segment : 0);  // type
      body_.U32(0);                                // rawHit pointer (none)
    }
    body_.EndBlock();
    lcio::AppendRecord(lcio::kEventRecord, body_.bytes(), true, &buffer_);
    body_.clear();
    if (buffer_.size() >= kFlushBytes) Flush();
  }

  void Close() override {
    WriteRandomAccessRecords();
    Flush();
    out_.Commit();
  }

 private:
  static constexpr size_t kFlushBytes = 1 << 20;
  struct IndexEntry {
    int32_t run, event;  // event -1 for a run header
    int64_t position;    // file offset of the LCRunHeader / LCEventHeader record
  };

  int32_t CheckInt32(int64_t v, const char* what) const {
    if (v < INT32_MIN || v > INT32_MAX) {
      throw OutputError(out_.final_path() + ": " + what + " " + std::to_string(v) +
                        " does not fit LCIO's 32-bit field");
    }
    return static_cast<int32_t>(v);
  }
  int64_t Position() const { return static_cast<int64_t>(flushed_ + buffer_.size()); }
  void Flush() {
    out_.Write(std::string_view(reinterpret_cast<const char*>(buffer_.data()), buffer_.size()));
    flushed_ += buffer_.size();
    buffer_.clear();
  }

  // LCIOIndex (run/event -> record offset) and two LCIORandomAccess records (this file's
  // part, then the file record that LCIO looks for 136 bytes before the end), uncompressed.
  void WriteRandomAccessRecords() {
    std::sort(index_.begin(), index_.end(), [](const IndexEntry& a, const IndexEntry& b) {
      return std::tie(a.run, a.event) < std::tie(b.run, b.event);
    });
    const IndexEntry& lo = index_.front();
    const IndexEntry& hi = index_.back();
    const bool one_run = lo.run == hi.run;
    const int64_t base = lo.position;
    bool long_offset = false;
    for (const IndexEntry& e : index_) {
      const int64_t d = e.position - base;
      if (d > INT32_MAX || d < INT32_MIN) long_offset = true;
    }
    int32_t n_runs = 0, n_events = 0;
    body_.BeginBlock(lcio::kIndexRecord, kLcioWriteVersion);
    body_.U32((one_run ? 1u : 0u) | (long_offset ? 2u : 0u));
    body_.I32(lo.run);
    body_.I64(base);
    body_.I32(static_cast<int32_t>(index_.size()));
    for (const IndexEntry& e : index_) {
      if (!one_run) body_.I32(e.run - lo.run);
      body_.I32(e.event);
      if (long_offset) {
        body_.I64(e.position - base);
      } else {
        body_.I32(static_cast<int32_t>(e.position - base));
      }
      (e.event < 0 ? n_runs : n_events)++;
    }
    body_.EndBlock();
    const int64_t index_position = Position();
    lcio::AppendRecord(lcio::kIndexRecord, body_.bytes(), false, &buffer_);
    body_.clear();

    const int64_t this_position = Position();
    AppendRandomAccess(lo, hi, n_runs, n_events, index_position, 0, 0, this_position);
    AppendRandomAccess(lo, hi, n_runs, n_events, 0, this_position, this_position, 0);
  }

  void AppendRandomAccess(const IndexEntry& lo, const IndexEntry& hi, int32_t n_runs,
                          int32_t n_events, int64_t index, int64_t prev, int64_t next,
                          int64_t first) {
    body_.BeginBlock(lcio::kRandomAccessRecord, kLcioWriteVersion);
    body_.I32(lo.run);
    body_.I32(lo.event);
    body_.I32(hi.run);
    body_.I32(hi.event);
    body_.I32(n_runs);
    body_.I32(n_events);
    body_.I32(1);  // records are in order
    body_.I64(index);
    body_.I64(prev);
    body_.I64(next);
    body_.I64(first);
    body_.U32(0xabcd0000u | lcio::kRandomAccessRecordBytes);
    body_.EndBlock();
    lcio::AppendRecord(lcio::kRandomAccessRecord, body_.bytes(), false, &buffer_);
    body_.clear();
  }

  AtomicFile out_;
  bool with_segment_;
  bool with_time_;
  std::string collection_;
  lcio::PadDecoder decoder_;
  lcio::SioWriter body_;
  std::vector<uint8_t> buffer_;
  uint64_t flushed_ = 0;
  std::vector<IndexEntry> index_;
  WrittenEventChecks checks_;
};


}  // namespace

std::unique_ptr<HitWriter> CreateLcioHitWriter(const std::string& path,
                                               const RunMetadata& metadata, bool with_segment,
                                               bool with_time,
                                               const std::string& collection) {
  return std::make_unique<LcioHitWriter>(path, metadata, with_segment, with_time, collection);
}

}  // namespace sdhcal
