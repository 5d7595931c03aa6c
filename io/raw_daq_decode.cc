#include "io/raw_daq_decode.h"

#include <cstdint>
#include <string>

namespace sdhcal::raw {
namespace {

std::string Hex(unsigned v) {
  static const char* digits = "0123456789ABCDEF";
  return std::string("0x") + digits[(v >> 4) & 15] + digits[v & 15];
}

std::string Hex16(unsigned v) { return Hex(v >> 8) + Hex(v).substr(2); }

uint32_t BigEndian(const uint8_t* p, int n) {
  uint32_t v = 0;
  for (int b = 0; b < n; ++b) v = v << 8 | p[b];
  return v;
}

uint32_t LittleEndianWord(const uint8_t* p) {
  return uint32_t{p[0]} | uint32_t{p[1]} << 8 | uint32_t{p[2]} << 16 | uint32_t{p[3]} << 24;
}

bool IsStart(uint8_t b) { return b == kDifStart || b == kDifStartTemperatures; }

// The start byte: searched in 92 … 94 (XDAQ) or at 24 (DimDaq). A wider search would find a
// 0xB0 inside the prefix or the data of a corrupt buffer and decode nonsense.
size_t FindStart(const uint8_t* data, size_t size, DaqLayout layout, int prefix_dif) {
  const size_t first = layout == DaqLayout::kXdaq ? kXdaqFirstStart : kDimDaqPrefixBytes;
  const size_t last = layout == DaqLayout::kXdaq ? kXdaqLastStart : kDimDaqPrefixBytes;
  for (size_t p = first; p <= last && p < size; ++p) {
    if (IsStart(data[p])) return p;
  }
  const std::string where = first == last
                                ? "byte " + std::to_string(first)
                                : "bytes " + std::to_string(first) + "-" + std::to_string(last);
  if (size <= first) {
    throw DifError(size, prefix_dif,
                   std::string(DaqLayoutName(layout)) + " buffer of " + std::to_string(size) +
                       " bytes ends before the DIF start byte (expected at " + where + ")");
  }
  throw DifError(first, prefix_dif,
                 Hex(data[first]) + " is not a DIF start byte (0xB0, or 0xBB with " +
                     "temperatures, expected at " + where + " in the " + DaqLayoutName(layout) +
                     " layout)");
}

void ReadFrame(const uint8_t* f, uint32_t byte, uint32_t dif_bcid, DecodedDif* out) {
  const uint8_t asic = f[0];
  const uint32_t bcid = GrayToBinary(BigEndian(f + 1, 3));
  const uint32_t time = (dif_bcid - bcid) & (kBcidModulo - 1);
  const uint8_t* d = f + 4;
  for (int c = 0; c < kChannels; ++c) {
    // Channel c sits in data byte (3 − c/16)·4 + (c%16)/4; level 0 at bit 7 − 2(c%4),
    // level 1 the bit below.
    const uint8_t v = d[(3 - c / 16) * 4 + (c % 16) / 4];
    const int shift = 6 - 2 * (c % 4);
    const bool level0 = (v >> (shift + 1)) & 1;
    const bool level1 = (v >> shift) & 1;
    if (!level0 && !level1) continue;
    ChannelHit h;
    h.asic = asic;
    h.channel = static_cast<uint8_t>(c);
    h.threshold = level0 && level1 ? 3 : level0 ? 2 : 1;
    h.time = time;
    h.byte = byte;
    out->hits.push_back(h);
  }
}

}  // namespace

const char* DaqLayoutName(DaqLayout layout) {
  return layout == DaqLayout::kXdaq ? "xdaq" : "dimdaq";
}

uint16_t DifCrc(const uint8_t* data, size_t size) {
  uint16_t crc = 0xFFFF;
  for (size_t n = 0; n < size; ++n) {
    crc ^= static_cast<uint16_t>(data[n] << 8);
    for (int bit = 0; bit < 8; ++bit) {
      crc = static_cast<uint16_t>(crc & 0x8000 ? (crc << 1) ^ 0x1021 : crc << 1);
    }
  }
  return crc;
}

uint32_t GrayToBinary(uint32_t gray) {
  uint32_t b = gray;
  for (uint32_t s = gray >> 1; s != 0; s >>= 1) b ^= s;
  return b;
}

DaqLayout DetectLayout(const uint8_t* data, size_t size) {
  if (size > kDimDaqPrefixBytes + 1 && IsStart(data[kDimDaqPrefixBytes]) &&
      LittleEndianWord(data + 16) == data[kDimDaqPrefixBytes + 1]) {
    return DaqLayout::kDimDaq;
  }
  return DaqLayout::kXdaq;
}

DaqLayout DetectLayout(const std::vector<std::vector<uint8_t>>& buffers, size_t n_buffers) {
  size_t dimdaq = 0, xdaq = 0;
  for (size_t n = 0; n < n_buffers && n < buffers.size(); ++n) {
    const std::vector<uint8_t>& b = buffers[n];
    if (DetectLayout(b.data(), b.size()) == DaqLayout::kDimDaq) {
      ++dimdaq;
      continue;
    }
    for (size_t p = kXdaqFirstStart; p <= kXdaqLastStart && p < b.size(); ++p) {
      if (IsStart(b[p])) {
        ++xdaq;
        break;
      }
    }
  }
  return dimdaq > xdaq ? DaqLayout::kDimDaq : DaqLayout::kXdaq;
}

void DecodeDif(const uint8_t* data, size_t size, DaqLayout layout, DecodedDif* out,
               bool check_crc) {
  out->hits.clear();
  out->frames = 0;
  // The prefix's DIF word as read (all 32 bits): a word >= 256 is no DIF id of the one-byte
  // header, so it disagrees with any header, and is compared like any other (issue 35; it
  // was skipped). `prefix_dif` is what the errors before the header name: the word when it
  // is a DIF id, else -1.
  int prefix_dif = -1;
  int64_t prefix_word = -1;
  uint32_t prefix_bytes = 0;
  if (layout == DaqLayout::kDimDaq && size >= kDimDaqPrefixBytes) {
    const uint32_t id = LittleEndianWord(data + 16);
    prefix_word = id;
    if (id < 256) prefix_dif = static_cast<int>(id);
    prefix_bytes = LittleEndianWord(data + 20);
  }
  DifHeader& h = out->header;
  h = DifHeader{};
  h.start = FindStart(data, size, layout, prefix_dif);
  h.temperatures = data[h.start] == kDifStartTemperatures;
  const size_t header_bytes = h.temperatures ? kHeaderBytesTemperatures : kHeaderBytes;
  if (size - h.start < header_bytes) {
    throw DifError(size, prefix_dif,
                   "DIF header truncated (" + std::to_string(size - h.start) + " of " +
                       std::to_string(header_bytes) + " bytes)");
  }
  const uint8_t* p = data + h.start;
  h.dif = p[1];
  h.dtc = BigEndian(p + 2, 4);
  h.information = BigEndian(p + 6, 4);
  h.gtc = BigEndian(p + 10, 4);
  h.absolute_bcid = uint64_t{BigEndian(p + 14, 3)} * kBcidModulo + BigEndian(p + 17, 3);
  h.dif_bcid = BigEndian(p + 20, 3);
  h.lines = p[23];
  if (prefix_word >= 0 && prefix_word != h.dif) {
    throw DifError(16, h.dif,
                   "the DimDaq prefix names DIF " + std::to_string(prefix_word) +
                       ", the header at byte " + std::to_string(h.start) + " DIF " +
                       std::to_string(h.dif));
  }
  const auto fail = [&](size_t at, const std::string& reason) -> void {
    throw DifError(at, h.dif, reason);
  };
  size_t q = h.start + header_bytes;
  for (;;) {
    if (q >= size) fail(size, "the DIF data end without the 0xA0 trailer");
    const uint8_t code = data[q];
    if (code == kDifEnd) break;
    if (code != kAsicBlockStart) {
      fail(q, Hex(code) + " where an ASIC block (0xB4) or the trailer (0xA0) was expected");
    }
    ++q;
    for (;;) {
      if (q >= size) fail(size, "the DIF data end inside an ASIC block (no 0xA3)");
      if (data[q] == kAsicBlockEnd) break;
      const int asic = data[q];
      if (asic < 1 || asic > kMaxAsic) {
        fail(q, "ASIC id " + std::to_string(asic) + " outside 1-48 (corrupt frame)");
      }
      if (size - q < kFrameBytes) {
        fail(q, "frame of ASIC " + std::to_string(asic) + " truncated (" +
                    std::to_string(size - q) + " of 20 bytes)");
      }
      ReadFrame(data + q, static_cast<uint32_t>(q), h.dif_bcid, out);
      ++out->frames;
      q += kFrameBytes;
    }
    ++q;  // past 0xA3
  }
  if (size - q < 3) fail(q, "the 0xA0 trailer lacks its 2 CRC bytes");
  out->crc = static_cast<uint16_t>(data[q + 1] << 8 | data[q + 2]);
  out->computed_crc = DifCrc(data + h.start, q + 1 - h.start);
  if (layout == DaqLayout::kDimDaq && prefix_bytes != q + 3) {
    fail(20, "the DimDaq prefix counts " + std::to_string(prefix_bytes) +
                 " bytes to the end of the CRC, the data " + std::to_string(q + 3));
  }
  if (check_crc && out->crc != out->computed_crc) {
    fail(q + 1, "CRC " + Hex16(out->crc) + " after the trailer, " + Hex16(out->computed_crc) +
                    " computed over bytes " + std::to_string(h.start) + "-" +
                    std::to_string(q) + ": the buffer is corrupt");
  }
}

}  // namespace sdhcal::raw
