// One DIF's raw byte stream (one LCGenericObject of an RU_XDAQ readout) decoded into its
// header and channel hits (docs/FORMAT.md, "Raw DAQ readouts"). Pure functions on bytes:
// no file, no pad map; io/raw_hit_reader.cc adds both.
#pragma once

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace sdhcal::raw {

/// What precedes the DIF data in a buffer.
enum class DaqLayout {
  kXdaq,    ///< 2012 XDAQ DAQ: the start byte lies at bytes 92 … 94; object 0 holds no DIF
  kDimDaq,  ///< 2014-2015 DimDaq: 24-byte prefix of six little-endian words, start at byte 24
};
/// "xdaq" or "dimdaq".
const char* DaqLayoutName(DaqLayout layout);

inline constexpr uint8_t kDifStart = 0xB0;              ///< DIF header start byte
inline constexpr uint8_t kDifStartTemperatures = 0xBB;  ///< start byte, temperatures follow
inline constexpr uint8_t kAsicBlockStart = 0xB4;        ///< opens a block of frames
inline constexpr uint8_t kAsicBlockEnd = 0xA3;          ///< closes it
inline constexpr uint8_t kDifEnd = 0xA0;                ///< ends the DIF data; 2 CRC bytes follow
inline constexpr size_t kHeaderBytes = 24;              ///< start byte to the first frame
inline constexpr size_t kHeaderBytesTemperatures = 33;  ///< the same after 0xBB
inline constexpr size_t kFrameBytes = 20;  ///< ASIC id, 3-byte Gray BCID, 16 data bytes
inline constexpr size_t kDimDaqPrefixBytes = 24;
inline constexpr size_t kXdaqFirstStart = 92;  ///< the XDAQ start byte is searched in 92 … 94
inline constexpr size_t kXdaqLastStart = 94;
inline constexpr int kMaxAsic = 48;                ///< ASIC ids on a DIF: 1 … 48
inline constexpr int kChannels = 64;               ///< HARDROC2 channels: 0 … 63
inline constexpr uint32_t kBcidModulo = 1u << 24;  ///< BCIDs and hit times are 24-bit

/// A corrupt DIF buffer. `offset` is the 0-based byte in the buffer; `dif` the DIF id when
/// known (from the header or the DimDaq prefix), -1 otherwise.
class DifError : public std::runtime_error {
 public:
  DifError(size_t offset, int dif, const std::string& reason)
      : std::runtime_error(reason), offset_(offset), dif_(dif) {}
  size_t offset() const { return offset_; }
  int dif() const { return dif_; }

 private:
  size_t offset_;
  int dif_;
};

/// The DIF header (from the start byte; multi-byte fields big-endian).
struct DifHeader {
  size_t start = 0;            ///< byte of the start byte in the buffer
  bool temperatures = false;   ///< start byte 0xBB: 9 bytes of temperatures before the frames
  int dif = 0;                 ///< DIF id, 0 … 255
  uint32_t dtc = 0;            ///< DIF trigger counter
  uint32_t information = 0;    ///< information counter
  uint32_t gtc = 0;            ///< global trigger counter
  uint64_t absolute_bcid = 0;  ///< high 24 bits × 2^24 + low 24 bits
  uint32_t dif_bcid = 0;       ///< DIF BCID (24-bit): the clock tick of the readout
  uint8_t lines = 0;           ///< the "lines" byte (not interpreted)
};

/// One fired channel of one frame.
struct ChannelHit {
  uint8_t asic = 0;       ///< 1 … 48
  uint8_t channel = 0;    ///< 0 … 63
  uint8_t threshold = 0;  ///< 1 = level-1 bit only, 2 = level-0 only, 3 = both
  uint32_t time = 0;      ///< (DIF BCID − frame BCID) mod 2^24, in clock ticks
  uint32_t byte = 0;      ///< byte of the frame's ASIC id in the buffer
};

/// A decoded DIF buffer.
struct DecodedDif {
  DifHeader header;
  uint32_t frames = 0;
  uint16_t crc = 0;           ///< the 2 bytes after the 0xA0 trailer, big-endian
  uint16_t computed_crc = 0;  ///< DifCrc of the start byte through the 0xA0 trailer
  std::vector<ChannelHit> hits;  ///< frame order, then channel order
};

/// The layout one buffer looks like: DimDaq when prefix word 4 (little-endian) names the DIF
/// id found after a start byte at byte 24, XDAQ otherwise.
DaqLayout DetectLayout(const uint8_t* data, size_t size);

/// The layout of a readout's buffers, by vote (issue 33: one corrupt first buffer switched
/// a DimDaq file to XDAQ, and every buffer was then skipped): DimDaq when more buffers have
/// the DimDaq shape than have a start byte at bytes 92 … 94 (XDAQ), XDAQ otherwise.
DaqLayout DetectLayout(const std::vector<std::vector<uint8_t>>& buffers, size_t n_buffers);

/// The DIF's CRC: CRC-16/CCITT (polynomial 0x1021, initial value 0xFFFF, most significant bit
/// first, no final xor), as the DIF readout software computes it (SDHCAL_Readout,
/// DIFReadout.cc), over the bytes from the start byte through the 0xA0 trailer (verified on
/// all 627 DIF buffers of the three SPS files). The check value of "123456789" is 0x29B1.
uint16_t DifCrc(const uint8_t* data, size_t size);

/// Gray code to binary (24-bit BCIDs).
uint32_t GrayToBinary(uint32_t gray);

/// Decodes one buffer into *out (its storage reused). Throws DifError for a missing or bad
/// start byte, a truncated header or frame, an ASIC id outside 1 … 48, a byte that is neither
/// a block nor the trailer, a missing 0xA0 trailer or CRC, a CRC that disagrees with the data
/// (when `check_crc`), and (DimDaq) a prefix whose DIF id or byte count disagrees with the
/// data. Bytes after the CRC (slow control, padding) are
/// ignored. The hits hold at most 64 per frame, so their memory is bounded by `size`.
void DecodeDif(const uint8_t* data, size_t size, DaqLayout layout, DecodedDif* out,
               bool check_crc = true);

}  // namespace sdhcal::raw
