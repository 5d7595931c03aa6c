#include "io/lcio_sio.h"

#include <zlib.h>

#include <bit>
#include <cerrno>
#include <cstring>

#include "io/input_error.h"
#include "io/seekable_input.h"
#include "io/output_transaction.h"

namespace sdhcal::lcio {
namespace {

constexpr size_t Padded(size_t n) { return (n + 3) & ~size_t{3}; }
constexpr uint32_t kFixedHeaderBytes = 24;  // six u32 before the record name
constexpr uint64_t kMaxInflateRatio = 1100;  // deflate's limit is 1032:1

uint32_t LoadU32(const uint8_t* p) {
  return uint32_t{p[0]} << 24 | uint32_t{p[1]} << 16 | uint32_t{p[2]} << 8 | p[3];
}

std::string Where(size_t index, const std::string& name, uint64_t offset) {
  std::string s = "record " + std::to_string(index);
  if (!name.empty()) s += " (" + name + ")";
  return s + " at byte " + std::to_string(offset);
}

}  // namespace

std::string VersionString(uint32_t version) {
  return std::to_string(version >> 16) + "." + std::to_string(version & 0xffff);
}

// ---------------------------------------------------------------- cursor

float SioCursor::F32() { return std::bit_cast<float>(U32()); }
double SioCursor::F64() { return std::bit_cast<double>(U64()); }

std::string SioCursor::String() {
  const uint32_t n = Count("string length", 1);
  Need(Padded(n));
  std::string s(reinterpret_cast<const char*>(data_ + pos_), n);
  pos_ += Padded(n);
  return s;
}

void SioCursor::SkipString() {
  const uint32_t n = Count("string length", 1);
  Need(Padded(n));
  pos_ += Padded(n);
}

uint32_t SioCursor::Count(const char* what, size_t item_bytes) {
  const int32_t n = I32();
  if (n < 0) {
    pos_ -= 4;
    Fail(std::string(what) + " is negative (" + std::to_string(n) + ")");
  }
  if (item_bytes > 0 && static_cast<uint64_t>(n) * item_bytes > remaining()) {
    pos_ -= 4;
    Fail(std::string(what) + " " + std::to_string(n) + " does not fit in the " +
         std::to_string(remaining()) + " bytes left in the block");
  }
  return static_cast<uint32_t>(n);
}

std::vector<SioBlock> SplitBlocks(const std::vector<uint8_t>& body) {
  std::vector<SioBlock> blocks;
  size_t pos = 0;
  while (pos < body.size()) {
    if (body.size() - pos < 16) throw SioError(pos, "block header ends early");
    const uint8_t* p = body.data() + pos;
    const uint32_t length = LoadU32(p);
    const uint32_t marker = LoadU32(p + 4);
    if (marker != kBlockMarker) {
      char hex[16];
      std::snprintf(hex, sizeof hex, "0x%08x", marker);
      throw SioError(pos + 4, std::string("bad block marker ") + hex + " (expected 0xdeadbeef)");
    }
    const uint32_t name_length = LoadU32(p + 12);
    const size_t header = 16 + Padded(name_length);
    if (name_length > 1024 || header > length || length > body.size() - pos) {
      throw SioError(pos, "bad block length " + std::to_string(length) + " (name length " +
                              std::to_string(name_length) + ", " +
                              std::to_string(body.size() - pos) + " bytes left in the record)");
    }
    SioBlock block;
    block.name.assign(reinterpret_cast<const char*>(p + 16), name_length);
    block.version = LoadU32(p + 8);
    block.offset = pos;
    block.data = SioCursor(p + header, length - header, pos + header);
    blocks.push_back(std::move(block));
    pos += Padded(length);
  }
  return blocks;
}

// ---------------------------------------------------------------- reader

SioReader::SioReader(std::string path) : path_(std::move(path)) {
  RequireSeekableInput(path_, "an LCIO file");
  file_ = std::fopen(path_.c_str(), "rb");
  if (!file_) throw InputError(path_ + ": cannot open: " + std::strerror(errno));
  RegisterInput(path_);
  if (std::fseek(file_, 0, SEEK_END) == 0) {
    const long size = std::ftell(file_);
    if (size >= 0) file_size_ = static_cast<uint64_t>(size);
  }
  std::rewind(file_);
}

SioReader::~SioReader() {
  if (file_) std::fclose(file_);
}

void SioReader::Fail(const SioRecord& record, const std::string& reason,
                     long long body_offset) const {
  std::string where = Where(record.index, record.name, record.file_offset);
  if (body_offset >= 0) where += ", body byte " + std::to_string(body_offset);
  throw InputError::At(path_, where, reason);
}

bool SioReader::ReadHeader(SioRecord* record) {
  record->name.clear();
  record->body.clear();
  record->options = 0;
  record->file_offset = offset_;
  record->index = next_index_;
  if (offset_ >= file_size_) return false;
  ++next_index_;
  const uint64_t left = file_size_ - offset_;
  if (file_pos_ != offset_) {  // a seek drops stdio's buffer: only when skipping
    if (std::fseek(file_, static_cast<long>(offset_), SEEK_SET) != 0) {
      Fail(*record, std::string("seek failed: ") + std::strerror(errno));
    }
    file_pos_ = offset_;
  }
  uint8_t head[kFixedHeaderBytes + kMaxRecordNameBytes];
  if (left < kFixedHeaderBytes) {
    Fail(*record, "truncated record header (" + std::to_string(left) + " of " +
                      std::to_string(kFixedHeaderBytes) + " bytes before the end of the file)");
  }
  if (std::fread(head, 1, kFixedHeaderBytes, file_) != kFixedHeaderBytes) {
    Fail(*record, "read error in the record header");
  }
  file_pos_ += kFixedHeaderBytes;
  const uint32_t header_length = LoadU32(head);
  const uint32_t marker = LoadU32(head + 4);
  if (marker != kRecordMarker) {
    char hex[16];
    std::snprintf(hex, sizeof hex, "0x%08x", marker);
    Fail(*record, std::string("bad record marker ") + hex + " (expected 0xabadcafe)");
  }
  record->options = LoadU32(head + 8);
  data_length_ = LoadU32(head + 12);
  uncompressed_length_ = LoadU32(head + 16);
  const uint32_t name_length = LoadU32(head + 20);
  if (name_length > kMaxRecordNameBytes || header_length < kFixedHeaderBytes + name_length ||
      header_length > kFixedHeaderBytes + Padded(kMaxRecordNameBytes)) {
    Fail(*record, "bad record header (header length " + std::to_string(header_length) +
                      ", name length " + std::to_string(name_length) + ")");
  }
  if (left < header_length) {
    Fail(*record, "truncated record header (" + std::to_string(left) + " of " +
                      std::to_string(header_length) + " bytes before the end of the file)");
  }
  const size_t rest = header_length - kFixedHeaderBytes;
  if (std::fread(head + kFixedHeaderBytes, 1, rest, file_) != rest) {
    Fail(*record, "read error in the record header");
  }
  file_pos_ += rest;
  record->name.assign(reinterpret_cast<const char*>(head + kFixedHeaderBytes), name_length);
  if (data_length_ > kMaxRecordBytes || uncompressed_length_ > kMaxRecordBytes) {
    Fail(*record, "record data length " + std::to_string(data_length_) + " (uncompressed " +
                      std::to_string(uncompressed_length_) + ") exceeds the 1 GiB limit");
  }
  if (left - header_length < data_length_) {
    Fail(*record, "truncated record: the header announces " + std::to_string(data_length_) +
                      " data bytes, the file has " + std::to_string(left - header_length));
  }
  if (!record->compressed() && uncompressed_length_ != data_length_) {
    Fail(*record, "uncompressed record with data length " + std::to_string(data_length_) +
                      " but uncompressed length " + std::to_string(uncompressed_length_));
  }
  // Deflate expands at most ~1032:1, so a larger claim is corrupt; checking it here keeps a
  // small corrupt file from allocating up to kMaxRecordBytes.
  if (record->compressed() &&
      uncompressed_length_ > uint64_t{data_length_} * kMaxInflateRatio + 1024) {
    Fail(*record, "uncompressed length " + std::to_string(uncompressed_length_) +
                      " cannot come from " + std::to_string(data_length_) + " zlib bytes");
  }
  // The next record starts after the padded data (the last padding may be missing at EOF).
  const uint64_t end = offset_ + header_length + Padded(data_length_);
  offset_ = end < file_size_ ? end : file_size_;
  return true;
}

void SioReader::ReadBody(SioRecord* record) {
  if (uncompressed_length_ > kMaxRecordBodyBytes) {
    Fail(*record, "record body of " + std::to_string(uncompressed_length_) +
                      " bytes (uncompressed) exceeds the " +
                      std::to_string(kMaxRecordBodyBytes >> 20) + " MiB the reader accepts");
  }
  file_pos_ += data_length_;
  if (!record->compressed()) {
    record->body.resize(data_length_);
    if (std::fread(record->body.data(), 1, data_length_, file_) != data_length_) {
      Fail(*record, "read error in the record data");
    }
    SkipPadding();
    return;
  }
  packed_.resize(data_length_);
  if (std::fread(packed_.data(), 1, data_length_, file_) != data_length_) {
    Fail(*record, "read error in the record data");
  }
  SkipPadding();
  record->body.resize(uncompressed_length_);
  uLongf out_size = uncompressed_length_;
  const int status = ::uncompress(record->body.data(), &out_size, packed_.data(), data_length_);
  if (status != Z_OK) {
    const char* what = status == Z_DATA_ERROR  ? "corrupt or incomplete data"
                       : status == Z_BUF_ERROR ? "more data than the uncompressed length"
                       : status == Z_MEM_ERROR ? "out of memory"
                                               : "error";
    Fail(*record, std::string("zlib inflate failed (") + what + ", status " +
                      std::to_string(status) + ")");
  }
  if (out_size != uncompressed_length_) {
    Fail(*record, "zlib inflate gave " + std::to_string(out_size) +
                      " bytes, the header announces " + std::to_string(uncompressed_length_));
  }
}

void SioReader::SkipBody(SioRecord*) {}  // the next ReadHeader seeks to offset_

void SioReader::SkipPadding() {
  const uint64_t pad = offset_ - file_pos_;
  uint8_t junk[4];
  if (pad > 0 && pad < 4 && std::fread(junk, 1, pad, file_) == pad) file_pos_ += pad;
}


// ---------------------------------------------------------------- writer

void SioWriter::F32(float v) { U32(std::bit_cast<uint32_t>(v)); }

void SioWriter::String(std::string_view s) {
  U32(static_cast<uint32_t>(s.size()));
  bytes_.insert(bytes_.end(), s.begin(), s.end());
  bytes_.resize(Padded(bytes_.size()), 0);
}

void SioWriter::BeginBlock(std::string_view name, uint32_t version) {
  block_start_ = bytes_.size();
  U32(0);
  U32(kBlockMarker);
  U32(version);
  U32(static_cast<uint32_t>(name.size()));
  bytes_.insert(bytes_.end(), name.begin(), name.end());
  bytes_.resize(Padded(bytes_.size()), 0);
}

void SioWriter::EndBlock() {
  const uint32_t length = static_cast<uint32_t>(bytes_.size() - block_start_);
  uint8_t* p = bytes_.data() + block_start_;
  p[0] = uint8_t(length >> 24);
  p[1] = uint8_t(length >> 16);
  p[2] = uint8_t(length >> 8);
  p[3] = uint8_t(length);
}

void AppendRecord(std::string_view name, const std::vector<uint8_t>& body, bool compress,
                  std::vector<uint8_t>* out) {
  SioWriter head;
  const uint32_t header_length = kFixedHeaderBytes + static_cast<uint32_t>(Padded(name.size()));
  const size_t start = out->size();
  head.U32(header_length);
  head.U32(kRecordMarker);
  head.U32(compress ? kCompressedOption : 0);
  head.U32(0);  // data length, patched below
  head.U32(static_cast<uint32_t>(body.size()));
  head.U32(static_cast<uint32_t>(name.size()));
  out->insert(out->end(), head.bytes().begin(), head.bytes().end());
  out->insert(out->end(), name.begin(), name.end());
  out->resize(start + header_length, 0);
  uint32_t data_length = static_cast<uint32_t>(body.size());
  if (compress) {
    uLongf bound = ::compressBound(body.size());
    out->resize(start + header_length + bound);
    const int status = ::compress2(out->data() + start + header_length, &bound, body.data(),
                                   body.size(), Z_DEFAULT_COMPRESSION);
    if (status != Z_OK) {
      throw std::runtime_error("zlib compression failed (status " + std::to_string(status) + ")");
    }
    data_length = static_cast<uint32_t>(bound);
    out->resize(start + header_length + data_length);
  } else {
    out->insert(out->end(), body.begin(), body.end());
  }
  out->resize(start + header_length + Padded(data_length), 0);
  uint8_t* p = out->data() + start + 12;
  p[0] = uint8_t(data_length >> 24);
  p[1] = uint8_t(data_length >> 16);
  p[2] = uint8_t(data_length >> 8);
  p[3] = uint8_t(data_length);
}

}  // namespace sdhcal::lcio
