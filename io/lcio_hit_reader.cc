// The .slcio hit reader (io/lcio_hits.h): run header, event headers and the
// CalorimeterHit collection, decoded without the LCIO library.
#include "io/lcio_hits.h"

#include <bit>
#include <climits>
#include <optional>
#include <type_traits>

#include "io/input_error.h"
#include "io/lcio_cellid.h"
#include "io/lcio_format.h"
#include "io/pad_set.h"

namespace sdhcal {
namespace {

using lcio::SioCursor;
using lcio::SioRecord;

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

class LcioHitReader final : public HitReader {
 public:
  LcioHitReader(const std::string& path, const Geometry& geometry, std::string collection,
                OutOfGeometry policy)
      : HitReader(path, policy), sio_(path), geometry_(geometry), pads_(geometry),
        collection_(std::move(collection)) {
    ReadPreamble();
  }

  const RunMetadata& metadata() const override { return metadata_; }
  bool has_segment() const override { return has_segment_; }
  bool has_time() const override { return has_time_; }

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
    ParseRunParameters(record, h);
  }

  // Files we wrote carry kLcioSegmentParameter and exactly our metadata as string
  // parameters. Other files: run number first, then every parameter as text (vectors joined
  // by ','). Every entry follows the metadata rules (RunMetadata::AddFromFile), so that
  // whatever is read can be written again and reads back the same.
  void ParseRunParameters(const SioRecord& record, const lcio::RunHeader& h) {
    RunMetadata from_file;
    bool ours = false;
    const auto add = [&](const std::string& k, const std::string& v) {
      const std::string problem = from_file.AddFromFile(k, v);
      if (!problem.empty()) sio_.Fail(record, "run header parameter: " + problem);
    };
    for (const auto& [k, v] : h.parameters.strings) {
      if (k == kLcioSegmentParameter) {
        ours = true;
        has_segment_ = !v.empty() && v.front() == "1";
        continue;
      }
      if (k == kLcioTimeParameter) {
        has_time_ = !v.empty() && v.front() == "1";
        continue;
      }
      add(k, Join(v));
    }
    for (const auto& [k, v] : h.parameters.ints) add(k, JoinNumbers(v));
    for (const auto& [k, v] : h.parameters.floats) add(k, JoinNumbers(v));
    for (const auto& [k, v] : h.parameters.doubles) add(k, JoinNumbers(v));
    if (!ours && !from_file.Find("run")) metadata_.Set("run", std::to_string(h.run));
    for (const auto& [k, v] : from_file.entries()) {
      const std::string problem = metadata_.AddFromFile(k, v);
      if (!problem.empty()) sio_.Fail(record, "run header parameter: " + problem);
    }
    try {
      metadata_.run();
    } catch (const std::exception& e) {
      sio_.Fail(record, std::string("run header: ") + e.what());
    }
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
    if (has_time_) {
      event->time_ns = header_.timestamp;
    } else {
      event->time_ns.reset();
    }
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
        names += (names.empty() ? "" : ", ") + Printable(n) + " (" + Printable(t) + ")";
      }
      // A DAQ file holds readouts, not hits: say how to read it.
      const std::string* raw = header_.TypeOf("RU_XDAQ");
      const char* hint = raw && *raw == "LCGenericObject"
                             ? "; a raw DAQ file: read it with --raw_geometry=dif_geometry_X.csv"
                             : "; choose one with --lcio_collection";
      sio_.Fail(record, "event " + std::to_string(header_.event) + " has no collection '" +
                            collection_ + "' (its collections: " +
                            (names.empty() ? "none" : names) + ")" + hint);
    }
    seen_collection_ = true;
    const std::string* type = header_.TypeOf(collection_);
    if (!type || *type != lcio::kCalorimeterHitType) {
      sio_.Fail(record, "collection '" + collection_ + "' is of type " +
                            (type ? Printable(*type) : std::string("(not in the event header)")) +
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
        if (DropOutOfGeometry()) continue;
        fail("pad (i=" + std::to_string(i) + ", j=" + std::to_string(j) + ", k=" +
             std::to_string(k) + ") is outside the geometry (0-based; I, J, K in the file are " +
             "1-based)" + kOutOfGeometryHint);
      }
      if (!(energy == 1.0f || energy == 2.0f || energy == 3.0f)) {
        fail("energy " + FormatDouble(energy) + " is not a threshold 1, 2 or 3");
      }
      Hit hit;
      hit.i = static_cast<uint8_t>(i);
      hit.j = static_cast<uint8_t>(j);
      hit.k = static_cast<uint8_t>(k);
      hit.threshold = static_cast<uint8_t>(energy);
      if (has_segment_ && layout.type >= 0) {
        hit.segment = static_cast<int32_t>(word(layout.type));
        if (hit.segment < -1) {
          fail("type " + std::to_string(hit.segment) + " is not a truth segment (-1 or an id >= " +
               "0, as " + kLcioSegmentParameter + "=1 says)");
        }
      }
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
  bool has_time_ = false;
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


}  // namespace

std::unique_ptr<HitReader> OpenLcioHitReader(const std::string& path, const Geometry& geometry,
                                             const std::string& collection,
                                             OutOfGeometry policy) {
  return std::make_unique<LcioHitReader>(path, geometry, collection, policy);
}

}  // namespace sdhcal
