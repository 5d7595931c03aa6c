#include "reco/io/lcio_hits.h"

#include <algorithm>
#include <bit>
#include <climits>
#include <optional>
#include <tuple>
#include <type_traits>

#include "reco/io/atomic_file.h"
#include "reco/io/input_error.h"
#include "reco/io/lcio_cellid.h"
#include "reco/io/lcio_format.h"
#include "reco/io/pad_set.h"

namespace sdhcal {
namespace {

using lcio::SioCursor;
using lcio::SioRecord;

constexpr const char* kDetectorName = "SDHCAL";

std::string Join(const std::vector<std::string>& v) {
  std::string s;
  for (size_t n = 0; n < v.size(); ++n) s += (n ? "," : "") + v[n];
  return s;
}

template <typename T>
std::string JoinNumbers(const std::vector<T>& v) {
  std::string s;
  for (size_t n = 0; n < v.size(); ++n) {
    if (n) s += ",";
    if constexpr (std::is_integral_v<T>) {
      s += std::to_string(v[n]);
    } else {
      s += FormatDouble(static_cast<double>(v[n]));
    }
  }
  return s;
}

// ---------------------------------------------------------------- reader

class LcioHitReader final : public HitReader {
 public:
  LcioHitReader(const std::string& path, const Geometry& geometry, std::string collection)
      : HitReader(path), sio_(path), geometry_(geometry), pads_(geometry),
        collection_(std::move(collection)) {
    ReadPreamble();
  }

  const RunMetadata& metadata() const override { return metadata_; }
  bool has_segment() const override { return has_segment_; }

  bool Next(Event* event) override {
    event->hits.clear();
    if (!pending_) {
      if (!NextEventHeader()) return false;
    }
    pending_ = false;
    // The LCEvent record of this header; unknown record types in between are skipped.
    SioRecord& record = event_record_;  // reused: keeps the body's capacity
    for (;;) {
      if (!sio_.Next(&record, WantBody)) {
        sio_.Fail(header_record_, "the file ends before the LCEvent record of event " +
                                      std::to_string(header_.event));
      }
      if (record.name == lcio::kEventRecord) break;
      if (record.name == lcio::kEventHeaderRecord || record.name == lcio::kRunRecord) {
        sio_.Fail(record, "expected the LCEvent record of event " +
                              std::to_string(header_.event) + " (header in record " +
                              std::to_string(header_record_.index) + ")");
      }
    }
    DecodeEvent(record, event);
    return true;
  }

 private:
  static bool WantBody(const std::string& name) {
    return name == lcio::kRunRecord || name == lcio::kEventHeaderRecord ||
           name == lcio::kEventRecord;
  }

  // Reads up to the first run header or event header so that metadata() is ready.
  void ReadPreamble() {
    SioRecord record;
    for (;;) {
      if (!sio_.Next(&record, WantBody)) {
        if (sio_.records_read() == 0) throw InputError(path_ + ": empty file: no SIO record");
        return;  // no event at all
      }
      if (record.name == lcio::kRunRecord) {
        ParseRunHeader(record);
        return;
      }
      if (record.name == lcio::kEventHeaderRecord) {
        ParseEventHeader(record);
        metadata_.Set("run", std::to_string(header_.run));
        pending_ = true;
        return;
      }
      if (record.name == lcio::kEventRecord) {
        sio_.Fail(record, "LCEvent record without an LCEventHeader record before it");
      }
    }
  }

  // Finds the next LCEventHeader (skipping run headers and unknown records).
  bool NextEventHeader() {
    SioRecord record;
    for (;;) {
      if (!sio_.Next(&record, WantBody)) return false;
      if (record.name == lcio::kEventHeaderRecord) {
        ParseEventHeader(record);
        return true;
      }
      if (record.name == lcio::kEventRecord) {
        sio_.Fail(record, "LCEvent record without an LCEventHeader record before it");
      }
    }
  }

  // The single block of a header record, named `block_name`.
  lcio::SioBlock FindBlock(SioRecord& record, const char* block_name) {
    std::vector<lcio::SioBlock> blocks = Blocks(record);
    for (lcio::SioBlock& b : blocks) {
      if (b.name == block_name) return std::move(b);
    }
    sio_.Fail(record, std::string("no '") + block_name + "' block in the record");
  }

  std::vector<lcio::SioBlock> Blocks(const SioRecord& record) {
    try {
      return lcio::SplitBlocks(record.body);
    } catch (const lcio::SioError& e) {
      sio_.Fail(record, e.what(), static_cast<long long>(e.offset()));
    }
  }

  void ParseRunHeader(SioRecord& record) {
    lcio::SioBlock block = FindBlock(record, lcio::kRunBlock);
    lcio::RunHeader h;
    try {
      h = lcio::ReadRunHeader(&block.data, block.version);
    } catch (const lcio::SioError& e) {
      sio_.Fail(record, std::string("run header: ") + e.what(), static_cast<long long>(e.offset()));
    }
    // Files we wrote carry kLcioSegmentParameter and exactly our metadata as string
    // parameters. Other files: run number first, then every parameter as text.
    RunMetadata from_file;
    bool ours = false;
    for (const auto& [k, v] : h.parameters.strings) {
      if (k == kLcioSegmentParameter) {
        ours = true;
        has_segment_ = !v.empty() && v.front() == "1";
        continue;
      }
      from_file.Set(k, Join(v));
    }
    for (const auto& [k, v] : h.parameters.ints) from_file.Set(k, JoinNumbers(v));
    for (const auto& [k, v] : h.parameters.floats) from_file.Set(k, JoinNumbers(v));
    for (const auto& [k, v] : h.parameters.doubles) from_file.Set(k, JoinNumbers(v));
    if (!ours && !from_file.Find("run")) metadata_.Set("run", std::to_string(h.run));
    for (const auto& [k, v] : from_file.entries()) metadata_.Set(k, v);
  }

  void ParseEventHeader(SioRecord& record) {
    lcio::SioBlock block = FindBlock(record, lcio::kEventHeaderBlock);
    try {
      header_ = lcio::ReadEventHeader(&block.data, block.version);
    } catch (const lcio::SioError& e) {
      sio_.Fail(record, std::string("event header: ") + e.what(),
                static_cast<long long>(e.offset()));
    }
    if (header_.event < 0) {
      sio_.Fail(record, "negative event number " + std::to_string(header_.event));
    }
    const uint64_t number = static_cast<uint64_t>(header_.event);
    if (have_previous_ && number <= previous_event_) {
      sio_.Fail(record, "event " + std::to_string(number) + " after event " +
                            std::to_string(previous_event_) + ": event numbers must increase");
    }
    header_record_ = std::move(record);
    header_record_.body.clear();
  }

  void DecodeEvent(const SioRecord& record, Event* event) {
    event->run = header_.run;
    event->event = static_cast<uint64_t>(header_.event);
    previous_event_ = event->event;
    have_previous_ = true;
    std::vector<lcio::SioBlock> blocks = Blocks(record);
    lcio::SioBlock* block = nullptr;
    for (lcio::SioBlock& b : blocks) {
      if (b.name == collection_) block = &b;
    }
    if (!block) {
      if (seen_collection_) return;  // an event without hits
      std::string names;
      for (const auto& [n, t] : header_.collections) {
        names += (names.empty() ? "" : ", ") + n + " (" + t + ")";
      }
      sio_.Fail(record, "event " + std::to_string(header_.event) + " has no collection '" +
                            collection_ + "' (its collections: " +
                            (names.empty() ? "none" : names) +
                            "); choose one with --lcio_collection");
    }
    seen_collection_ = true;
    const std::string* type = header_.TypeOf(collection_);
    if (!type || *type != lcio::kCalorimeterHitType) {
      sio_.Fail(record, "collection '" + collection_ + "' is of type " +
                            (type ? *type : std::string("(not in the event header)")) +
                            ", not CalorimeterHit");
    }
    try {
      DecodeHits(record, block, event);
    } catch (const lcio::SioError& e) {
      sio_.Fail(record, "collection '" + collection_ + "': " + e.what(),
                static_cast<long long>(e.offset()));
    }
    pads_.Clear(event->hits);
  }

  const lcio::PadDecoder& DecoderFor(const SioRecord& record, const std::string& encoding) {
    if (!decoder_ || encoding != encoding_text_) {
      try {
        decoder_.emplace(lcio::CellIdEncoding::Parse(encoding));
      } catch (const std::invalid_argument& e) {
        sio_.Fail(record, "collection '" + collection_ + "': " + e.what());
      }
      encoding_text_ = encoding;
    }
    return *decoder_;
  }

  void DecodeHits(const SioRecord& record, lcio::SioBlock* block, Event* event) {
    SioCursor& in = block->data;
    const lcio::CollectionHeader ch = lcio::ReadCollectionHeader(&in, block->version);
    if (ch.subset()) {
      in.Fail("is a subset collection (pointers into another collection); read that one");
    }
    const std::string* enc = ch.parameters.FindString(lcio::kCellIdEncodingKey);
    const lcio::PadDecoder& decoder =
        DecoderFor(record, enc ? *enc : std::string(lcio::kSdhcalCellIdEncoding));
    const lcio::CalorimeterHitLayout layout(ch.flag, block->version);
    const size_t stride = 4 * static_cast<size_t>(layout.words);
    if (static_cast<uint64_t>(ch.n_elements) * stride > in.remaining()) {
      in.Fail(std::to_string(ch.n_elements) + " hits of " + std::to_string(stride) +
              " bytes do not fit in the " + std::to_string(in.remaining()) +
              " bytes left in the block");
    }
    event->hits.reserve(ch.n_elements);
    const uint8_t* p = in.data() + in.pos();
    const auto word = [&](int w) {
      const uint8_t* q = p + 4 * w;
      return uint32_t{q[0]} << 24 | uint32_t{q[1]} << 16 | uint32_t{q[2]} << 8 | q[3];
    };
    for (uint32_t n = 0; n < ch.n_elements; ++n, p += stride) {
      const int32_t id0 = static_cast<int32_t>(word(0));
      const int32_t id1 = layout.cell_id1 >= 0 ? static_cast<int32_t>(word(layout.cell_id1)) : 0;
      int64_t i, j, k;
      decoder.Decode(lcio::CellIdEncoding::Combine(id0, id1), &i, &j, &k);
      const float energy = std::bit_cast<float>(word(layout.energy));
      const auto fail = [&](const std::string& reason) {
        sio_.Fail(record,
                  "collection '" + collection_ + "' hit " + std::to_string(n) + ": " + reason,
                  static_cast<long long>(in.body_offset() + (p - (in.data() + in.pos()))));
      };
      if (!geometry_.Contains(i, j, k)) {
        fail("pad (i=" + std::to_string(i) + ", j=" + std::to_string(j) + ", k=" +
             std::to_string(k) + ") is outside the geometry (0-based; I, J, K in the file are " +
             "1-based)");
      }
      if (!(energy == 1.0f || energy == 2.0f || energy == 3.0f)) {
        fail("energy " + FormatDouble(energy) + " is not a threshold 1, 2 or 3");
      }
      Hit hit;
      hit.i = static_cast<uint8_t>(i);
      hit.j = static_cast<uint8_t>(j);
      hit.k = static_cast<uint8_t>(k);
      hit.threshold = static_cast<uint8_t>(energy);
      if (has_segment_ && layout.type >= 0) hit.segment = static_cast<int32_t>(word(layout.type));
      if (!pads_.Insert(hit)) {
        event->hits.push_back(hit);  // so that Clear() removes its bit too
        pads_.Clear(event->hits);
        fail("pad (i=" + std::to_string(i) + ", j=" + std::to_string(j) + ", k=" +
             std::to_string(k) + ") appears twice in event " + std::to_string(event->event));
      }
      event->hits.push_back(hit);
    }
    const size_t left = in.remaining() - static_cast<size_t>(ch.n_elements) * stride;
    if (left != 0) {
      sio_.Fail(record,
                "collection '" + collection_ + "': " + std::to_string(left) +
                    " bytes left after hit " + std::to_string(ch.n_elements) +
                    " (the element count or flag does not match the block)",
                static_cast<long long>(in.body_offset() + ch.n_elements * stride));
    }
  }

  lcio::SioReader sio_;
  Geometry geometry_;
  PadSet pads_;
  std::string collection_;
  RunMetadata metadata_;
  bool has_segment_ = false;
  lcio::EventHeader header_;
  SioRecord header_record_;  // the current event header's record (without body)
  SioRecord event_record_;   // the current LCEvent record
  bool pending_ = false;     // header_ read, its LCEvent not yet
  bool seen_collection_ = false;
  bool have_previous_ = false;
  uint64_t previous_event_ = 0;
  std::optional<lcio::PadDecoder> decoder_;
  std::string encoding_text_;
};

// ---------------------------------------------------------------- writer

class LcioHitWriter final : public HitWriter {
 public:
  LcioHitWriter(const std::string& path, const RunMetadata& metadata, bool with_segment,
                std::string collection)
      : out_(path), with_segment_(with_segment), collection_(std::move(collection)),
        decoder_(lcio::CellIdEncoding::Parse(lcio::kSdhcalCellIdEncoding)) {
    int64_t run = 0;
    try {
      run = metadata.run();
    } catch (const std::exception& e) {
      throw OutputError(path + ": " + e.what());
    }
    lcio::RunHeader h;
    h.run = CheckInt32(run, "run number");
    h.detector = kDetectorName;
    h.description = "sdhcal hits";
    for (const auto& [k, v] : metadata.entries()) h.parameters.strings.push_back({k, {v}});
    h.parameters.strings.push_back({kLcioSegmentParameter, {with_segment ? "1" : "0"}});
    body_.BeginBlock(lcio::kRunBlock, kLcioWriteVersion);
    lcio::WriteRunHeader(h, kLcioWriteVersion, &body_);
    body_.EndBlock();
    index_.push_back({h.run, -1, Position()});
    lcio::AppendRecord(lcio::kRunRecord, body_.bytes(), true, &buffer_);
    body_.clear();
  }

  void Write(const Event& event) override {
    if (have_previous_ && event.event <= previous_event_) {
      throw OutputError(out_.final_path() + ": event " + std::to_string(event.event) +
                        " after event " + std::to_string(previous_event_) +
                        ": event numbers must increase");
    }
    const int32_t run = CheckInt32(event.run, "run number");
    const int32_t number = CheckInt32(static_cast<int64_t>(std::min<uint64_t>(
                                          event.event, uint64_t{INT64_MAX})),
                                      "event number");
    previous_event_ = event.event;
    have_previous_ = true;

    lcio::EventHeader h;
    h.run = run;
    h.event = number;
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
  std::string collection_;
  lcio::PadDecoder decoder_;
  lcio::SioWriter body_;
  std::vector<uint8_t> buffer_;
  uint64_t flushed_ = 0;
  std::vector<IndexEntry> index_;
  bool have_previous_ = false;
  uint64_t previous_event_ = 0;
};

}  // namespace

std::unique_ptr<HitReader> OpenLcioHitReader(const std::string& path, const Geometry& geometry,
                                             const std::string& collection) {
  return std::make_unique<LcioHitReader>(path, geometry, collection);
}

std::unique_ptr<HitWriter> CreateLcioHitWriter(const std::string& path,
                                               const RunMetadata& metadata, bool with_segment,
                                               const std::string& collection) {
  return std::make_unique<LcioHitWriter>(path, metadata, with_segment, collection);
}

}  // namespace sdhcal
