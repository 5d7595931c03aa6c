// SIO, the record/block container of LCIO .slcio files (docs/FORMAT.md). All integers are
// big-endian; every item is padded to 4 bytes.
//   record header: u32 header length, u32 0xabadcafe, u32 options (bit 0: body zlib-
//                  compressed), u32 data length (in the file), u32 uncompressed length,
//                  u32 name length, name (padded); then the data, padded to 4 bytes.
//   block header:  u32 block length (header included), u32 0xdeadbeef, u32 version
//                  (major << 16 | minor), u32 name length, name (padded); then the block data.
#pragma once

#include <cstdint>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "io/input_trace.h"

namespace sdhcal::lcio {

inline constexpr uint32_t kRecordMarker = 0xabadcafe;
inline constexpr uint32_t kBlockMarker = 0xdeadbeef;
inline constexpr uint32_t kCompressedOption = 1;  ///< record option bit 0
inline constexpr uint32_t kMaxRecordNameBytes = 64;         ///< as SIO
inline constexpr uint32_t kMaxRecordBytes = 1u << 30;       ///< refuse larger records (1 GiB)
/// Largest record body read into memory, uncompressed (docs/ROBUSTNESS.md): a full detector
/// (442368 CalorimeterHits of at most 11 words) is 19.5 MB. Without it a 1 MB file of
/// compressed zeros inflated to 1 GiB (deflate reaches ~1032:1).
inline constexpr uint32_t kMaxRecordBodyBytes = 64u << 20;

/// SIO block version: major << 16 | minor.
constexpr uint32_t Version(uint32_t major, uint32_t minor) { return major << 16 | minor; }
/// "2.13" for Version(2, 13).
std::string VersionString(uint32_t version);

/// Malformed bytes inside a record. `offset` is the byte offset in the (uncompressed) record
/// body. The record reader adds the file, record index and file offset.
class SioError : public std::runtime_error {
 public:
  SioError(size_t offset, const std::string& reason)
      : std::runtime_error(reason), offset_(offset) {}
  size_t offset() const { return offset_; }

 private:
  size_t offset_;
};

/// Bounds-checked big-endian cursor over a byte range. Throws SioError past the end.
class SioCursor {
 public:
  SioCursor() = default;
  /// `base` is the offset of data[0] in the record body (for error messages).
  SioCursor(const uint8_t* data, size_t size, size_t base = 0)
      : data_(data), size_(size), base_(base) {}

  uint32_t U32() {
    Need(4);
    const uint8_t* p = data_ + pos_;
    pos_ += 4;
    return uint32_t{p[0]} << 24 | uint32_t{p[1]} << 16 | uint32_t{p[2]} << 8 | p[3];
  }
  int32_t I32() { return static_cast<int32_t>(U32()); }
  uint64_t U64() {
    const uint64_t hi = U32();
    return hi << 32 | U32();
  }
  int64_t I64() { return static_cast<int64_t>(U64()); }
  float F32();
  double F64();
  /// An SIO string: i32 length, bytes, padding to 4.
  std::string String();
  /// Skips `n` items of 4 bytes.
  void SkipWords(size_t n) {
    Need(4 * n);
    pos_ += 4 * n;
  }
  /// Skips an SIO string.
  void SkipString();
  /// Reads an i32 count of items of at least `item_bytes` bytes each. Fails (naming `what`)
  /// when it is negative or the items cannot fit in what is left, so that a corrupt count
  /// never causes a huge allocation.
  uint32_t Count(const char* what, size_t item_bytes);

  const uint8_t* data() const { return data_; }
  size_t size() const { return size_; }
  size_t pos() const { return pos_; }
  size_t remaining() const { return size_ - pos_; }
  bool at_end() const { return pos_ == size_; }
  /// Offset of the cursor in the record body.
  size_t body_offset() const { return base_ + pos_; }
  [[noreturn]] void Fail(const std::string& reason) const { throw SioError(base_ + pos_, reason); }

 private:
  void Need(size_t n) const {
    if (n > size_ - pos_) {
      Fail("block data ends early (need " + std::to_string(n) + " bytes, " +
           std::to_string(size_ - pos_) + " left)");
    }
  }
  const uint8_t* data_ = nullptr;
  size_t size_ = 0;
  size_t pos_ = 0;
  size_t base_ = 0;
};

/// One block of a record body.
struct SioBlock {
  std::string name;
  uint32_t version = 0;
  size_t offset = 0;  ///< offset of the block header in the record body
  SioCursor data;     ///< the block data (after the header), positioned at its start
};

/// Splits a record body into blocks. Throws SioError on a bad marker or length.
std::vector<SioBlock> SplitBlocks(const std::vector<uint8_t>& body);

/// One record read from a file.
struct SioRecord {
  std::string name;
  uint32_t options = 0;
  uint64_t file_offset = 0;  ///< byte offset of the record header in the file
  size_t index = 0;          ///< 0-based position of the record in the file
  std::vector<uint8_t> body; ///< uncompressed record data (empty when skipped)
  bool compressed() const { return options & kCompressedOption; }
};

/// Reads the records of a file one by one, inflating compressed bodies. Every error is an
/// InputError "FILE: record N (NAME) at byte B: reason" (B = offset of the record header; for
/// errors inside a body, "…, body byte C: reason").
class SioReader {
 public:
  /// Opens `path`; throws InputError if it cannot be opened.
  explicit SioReader(std::string path);
  ~SioReader();
  SioReader(const SioReader&) = delete;
  SioReader& operator=(const SioReader&) = delete;

  /// Reads the next record header. Returns false at a clean end of file (no byte left).
  /// `want_body(name)` decides whether the body is read and inflated or skipped.
  template <typename WantBody>
  bool Next(SioRecord* record, WantBody want_body) {
    if (!ReadHeader(record)) return false;
    if (want_body(record->name)) {
      ReadBody(record);
    } else {
      SkipBody(record);
    }
    return true;
  }
  /// Reads the next record with its body.
  bool Next(SioRecord* record) {
    return Next(record, [](const std::string&) { return true; });
  }

  /// Builds the InputError for a problem in `record` (with the body offset if >= 0).
  [[noreturn]] void Fail(const SioRecord& record, const std::string& reason,
                         long long body_offset = -1) const;
  const std::string& path() const { return path_; }
  /// Records read so far (headers).
  size_t records_read() const { return next_index_; }

 private:
  bool ReadHeader(SioRecord* record);
  void ReadBody(SioRecord* record);
  void SkipBody(SioRecord* record);
  void SkipPadding();  // reads the 0-3 padding bytes so that no seek is needed

  std::string path_;
  InputTrace trace_{path_};
  std::FILE* file_ = nullptr;
  uint64_t file_size_ = 0;
  uint64_t offset_ = 0;     // file offset of the next record
  uint64_t file_pos_ = 0;   // position of the stdio stream
  size_t next_index_ = 0;
  uint32_t data_length_ = 0, uncompressed_length_ = 0;
  std::vector<uint8_t> packed_;  // compressed bytes of the current record
};

/// Big-endian, 4-byte-padded output buffer for building a record body.
class SioWriter {
 public:
  void U32(uint32_t v) {
    const uint8_t b[4] = {uint8_t(v >> 24), uint8_t(v >> 16), uint8_t(v >> 8), uint8_t(v)};
    bytes_.insert(bytes_.end(), b, b + 4);
  }
  void I32(int32_t v) { U32(static_cast<uint32_t>(v)); }
  void U64(uint64_t v) {
    U32(static_cast<uint32_t>(v >> 32));
    U32(static_cast<uint32_t>(v));
  }
  void I64(int64_t v) { U64(static_cast<uint64_t>(v)); }
  void F32(float v);
  /// i32 length, bytes, zero padding to 4.
  void String(std::string_view s);
  /// Starts a block: writes its header with a placeholder length.
  void BeginBlock(std::string_view name, uint32_t version);
  /// Patches the length of the block begun last.
  void EndBlock();

  std::vector<uint8_t>& bytes() { return bytes_; }
  void clear() { bytes_.clear(); }

 private:
  std::vector<uint8_t> bytes_;
  size_t block_start_ = 0;
};

/// Appends one record (header, data compressed with zlib when `compress`, padding to 4) to
/// `out`. Throws std::runtime_error if zlib fails.
void AppendRecord(std::string_view name, const std::vector<uint8_t>& body, bool compress,
                  std::vector<uint8_t>* out);

}  // namespace sdhcal::lcio
