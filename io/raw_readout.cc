#include "io/raw_readout.h"

#include "core/printable.h"
#include "io/input_error.h"

namespace sdhcal::raw {
namespace {

constexpr const char* kGenericObjectType = "LCGenericObject";
constexpr int kBitFixedSize = 31;  // LCIO::GOBIT_FIXED: sizes in the collection, not per object

bool WantBody(const std::string& name) {
  return name == lcio::kRunRecord || name == lcio::kEventHeaderRecord || name == lcio::kEventRecord;
}

}  // namespace

ReadoutReader::ReadoutReader(const std::string& path, std::string collection)
    : sio_(path), collection_(std::move(collection)) {}

bool ReadoutReader::Next(Readout* readout) {
  for (;;) {
    if (!sio_.Next(&record_, WantBody)) {
      if (sio_.records_read() == 0) throw InputError(path() + ": empty file: no SIO record");
      if (have_header_) sio_.Fail(header_record_, "the file ends before its LCEvent record");
      return false;
    }
    std::vector<lcio::SioBlock> blocks;
    try {
      blocks = lcio::SplitBlocks(record_.body);
      if (record_.name == lcio::kRunRecord && !has_run_) {
        for (lcio::SioBlock& b : blocks) {
          if (b.name == lcio::kRunBlock) {
            run_ = lcio::ReadRunHeader(&b.data, b.version).run;
            has_run_ = true;
          }
        }
      } else if (record_.name == lcio::kEventHeaderRecord) {
        for (lcio::SioBlock& b : blocks) {
          if (b.name == lcio::kEventHeaderBlock) {
            header_ = lcio::ReadEventHeader(&b.data, b.version);
            have_header_ = true;
          }
        }
        if (!have_header_) sio_.Fail(record_, "no 'EventHeader' block in the record");
        header_record_ = record_;
        header_record_.body.clear();
      } else if (record_.name == lcio::kEventRecord) {
        if (!have_header_) {
          sio_.Fail(record_, "LCEvent record without an LCEventHeader record before it");
        }
        have_header_ = false;
        Decode(record_, readout);
        return true;
      }
    } catch (const lcio::SioError& e) {
      sio_.Fail(record_, e.what(), static_cast<long long>(e.offset()));
    }
  }
}

void ReadoutReader::Decode(const lcio::SioRecord& record, Readout* readout) {
  if (header_.event < 0) {
    sio_.Fail(record, "negative event number " + std::to_string(header_.event));
  }
  if (have_previous_ && header_.event <= previous_event_) {
    sio_.Fail(record, "event " + std::to_string(header_.event) + " after event " +
                          std::to_string(previous_event_) + ": event numbers must increase");
  }
  previous_event_ = header_.event;
  have_previous_ = true;
  if (!has_run_) {
    run_ = header_.run;
    has_run_ = true;
  }
  readout->index = readouts_++;
  readout->run = header_.run;
  readout->event = header_.event;
  readout->n_objects = 0;
  std::vector<lcio::SioBlock> blocks = lcio::SplitBlocks(record.body);
  lcio::SioBlock* block = nullptr;
  for (lcio::SioBlock& b : blocks) {
    if (b.name == collection_) block = &b;
  }
  if (!block) {
    std::string names;
    for (const auto& [n, t] : header_.collections) {
      names += (names.empty() ? "" : ", ") + Printable(n) + " (" + Printable(t) + ")";
    }
    sio_.Fail(record, "readout " + std::to_string(readout->index) + " (event " +
                          std::to_string(header_.event) + ") has no collection '" +
                          Printable(collection_) +
                          "' (its collections: " + (names.empty() ? "none" : names) +
                          "); not a raw DAQ file? Without --raw_geometry .slcio files are read "
                          "as CalorimeterHits");
  }
  const std::string* type = header_.TypeOf(collection_);
  if (!type || *type != kGenericObjectType) {
    sio_.Fail(record, "collection '" + Printable(collection_) + "' is of type " +
                          (type ? Printable(*type) : std::string("(not in the event header)")) +
                          ", not LCGenericObject");
  }
  lcio::SioCursor& in = block->data;
  const lcio::CollectionHeader ch = lcio::ReadCollectionHeader(&in, block->version);
  if (lcio::BitSet(ch.flag, kBitFixedSize) || ch.subset()) {
    in.Fail("collection '" + Printable(collection_) +
            "': fixed-size or subset LCGenericObject collections are not DAQ readouts");
  }
  // Each object: nInt, nFloat, nDouble, the ints, floats and doubles, a pointer tag.
  if (ch.n_elements > in.remaining() / 16) {
    in.Fail(std::to_string(ch.n_elements) + " objects cannot fit in the " +
            std::to_string(in.remaining()) + " bytes left");
  }
  if (readout->objects.size() < ch.n_elements) readout->objects.resize(ch.n_elements);
  for (uint32_t n = 0; n < ch.n_elements; ++n) {
    const uint32_t n_int = in.Count("ints", 4);
    const uint32_t n_float = in.Count("floats", 4);
    const uint32_t n_double = in.Count("doubles", 8);
    std::vector<uint8_t>& bytes = readout->objects[n];
    if (static_cast<uint64_t>(n_int) * 4 > in.remaining()) in.Fail("object ints overrun the block");
    bytes.resize(static_cast<size_t>(n_int) * 4);
    const uint8_t* p = in.data() + in.pos();
    for (size_t w = 0; w < bytes.size(); w += 4) {
      bytes[w] = p[w + 3];
      bytes[w + 1] = p[w + 2];
      bytes[w + 2] = p[w + 1];
      bytes[w + 3] = p[w];
    }
    in.SkipWords(n_int);
    in.SkipWords(n_float);
    in.SkipWords(2 * static_cast<size_t>(n_double));
    in.SkipWords(1);  // pointer tag
  }
  if (!in.at_end()) {
    in.Fail(std::to_string(in.remaining()) + " bytes left after the " +
            std::to_string(ch.n_elements) + " objects of '" + Printable(collection_) + "'");
  }
  readout->n_objects = ch.n_elements;
}

}  // namespace sdhcal::raw
