// Test-only encoder of raw DAQ data: DIF buffers from known hits (Gray-coded BCIDs, the
// channel bit layout) and .slcio files of RU_XDAQ readouts, so that the decoder is checked
// against what was put in.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "io/lcio_format.h"
#include "io/lcio_hits.h"
#include "io/lcio_sio.h"
#include "io/raw_daq_decode.h"
#include "tests/test_files.h"

namespace sdhcal::testing {

/// A channel to fire: ASIC 1 … 48 (any byte, to build corrupt frames), channel 0 … 63,
/// threshold 1 … 3, the frame's BCID.
struct EncodedHit {
  int asic = 1;
  int channel = 0;
  int threshold = 1;
  uint32_t bcid = 0;
};

inline uint32_t BinaryToGray(uint32_t b) { return b ^ (b >> 1); }

/// One DIF buffer: the layout's prefix, the header (DIF id, DTC 7, GTC 9, absolute BCID
/// 2^24 + dif_bcid), one ASIC block per ASIC with one frame per (ASIC, BCID) in order of
/// first appearance, the trailer, its CRC (2 bytes), padded to whole 32-bit words.
inline std::vector<uint8_t> EncodeDif(raw::DaqLayout layout, int dif, uint32_t dif_bcid,
                                      const std::vector<EncodedHit>& hits) {
  std::vector<uint8_t> b(layout == raw::DaqLayout::kXdaq ? 94 : 24, 0);
  const auto put = [&](uint32_t v, int n) {
    for (int s = n - 1; s >= 0; --s) b.push_back(static_cast<uint8_t>(v >> (8 * s)));
  };
  b.push_back(raw::kDifStart);
  b.push_back(static_cast<uint8_t>(dif));
  put(7, 4);          // DTC
  put(0, 4);          // information counter
  put(9, 4);          // GTC
  put(1, 3);          // absolute BCID, high 24 bits
  put(dif_bcid, 3);   // absolute BCID, low 24 bits
  put(dif_bcid, 3);   // DIF BCID
  b.push_back(0x11);  // lines
  std::vector<int> asics;
  std::map<std::pair<int, uint32_t>, std::vector<uint8_t>> frames;  // (asic, bcid) -> data
  std::vector<std::pair<int, uint32_t>> frame_order;
  for (const EncodedHit& h : hits) {
    const auto key = std::make_pair(h.asic, h.bcid);
    if (!frames.count(key)) {
      frames[key].assign(16, 0);
      frame_order.push_back(key);
      bool seen = false;
      for (int a : asics) seen |= a == h.asic;
      if (!seen) asics.push_back(h.asic);
    }
    const int c = h.channel;
    const int level0 = h.threshold >= 2 ? 1 : 0, level1 = h.threshold != 2 ? 1 : 0;
    frames[key][(3 - c / 16) * 4 + (c % 16) / 4] |=
        static_cast<uint8_t>(level0 << (7 - 2 * (c % 4)) | level1 << (6 - 2 * (c % 4)));
  }
  for (int a : asics) {
    b.push_back(raw::kAsicBlockStart);
    for (const auto& key : frame_order) {
      if (key.first != a) continue;
      b.push_back(static_cast<uint8_t>(a));
      put(BinaryToGray(key.second), 3);
      b.insert(b.end(), frames[key].begin(), frames[key].end());
    }
    b.push_back(raw::kAsicBlockEnd);
  }
  b.push_back(raw::kDifEnd);
  // The CRC of the start byte through the trailer, big-endian (raw::DifCrc).
  const size_t start = layout == raw::DaqLayout::kXdaq ? 94 : 24;
  const uint16_t crc = raw::DifCrc(b.data() + start, b.size() - start);
  b.push_back(static_cast<uint8_t>(crc >> 8));
  b.push_back(static_cast<uint8_t>(crc & 0xFF));
  const uint32_t to_crc = static_cast<uint32_t>(b.size());
  if (layout == raw::DaqLayout::kDimDaq) {
    const uint32_t words[6] = {0x6064d498u, 1, 1, 1, static_cast<uint32_t>(dif), to_crc};
    for (int w = 0; w < 6; ++w) {
      for (int s = 0; s < 4; ++s) b[4 * w + s] = static_cast<uint8_t>(words[w] >> (8 * s));
    }
  }
  while (b.size() % 4) b.push_back(0);
  return b;
}

/// A readout: its LCIO event number and its objects' bytes (lengths multiple of 4).
struct EncodedReadout {
  int event = 0;
  std::vector<std::vector<uint8_t>> objects;
};

/// Writes an .slcio file: a run header (run), then per readout an LCEventHeader and an
/// LCEvent holding `collection` as LCGenericObjects of ints (each 4 bytes reversed).
inline void WriteRawSlcio(const std::string& path, int run,
                          const std::vector<EncodedReadout>& readouts,
                          const std::string& collection = "RU_XDAQ") {
  std::vector<uint8_t> file;
  lcio::SioWriter body;
  lcio::RunHeader rh;
  rh.run = run;
  body.BeginBlock(lcio::kRunBlock, kLcioWriteVersion);
  lcio::WriteRunHeader(rh, kLcioWriteVersion, &body);
  body.EndBlock();
  lcio::AppendRecord(lcio::kRunRecord, body.bytes(), true, &file);
  for (const EncodedReadout& r : readouts) {
    body.clear();
    lcio::EventHeader h;
    h.run = run;
    h.event = r.event;
    h.collections = {{collection, "LCGenericObject"}};
    body.BeginBlock(lcio::kEventHeaderBlock, kLcioWriteVersion);
    lcio::WriteEventHeader(h, kLcioWriteVersion, &body);
    body.EndBlock();
    lcio::AppendRecord(lcio::kEventHeaderRecord, body.bytes(), true, &file);
    body.clear();
    body.BeginBlock(collection, kLcioWriteVersion);
    body.U32(0);  // flag: variable size
    lcio::WriteParameters(lcio::Parameters{}, kLcioWriteVersion, &body);
    body.U32(static_cast<uint32_t>(r.objects.size()));
    uint32_t tag = 1;
    for (const std::vector<uint8_t>& o : r.objects) {
      body.U32(static_cast<uint32_t>(o.size() / 4));
      body.U32(0);
      body.U32(0);
      for (size_t w = 0; w + 3 < o.size(); w += 4) {
        body.U32(uint32_t{o[w]} | uint32_t{o[w + 1]} << 8 | uint32_t{o[w + 2]} << 16 |
                 uint32_t{o[w + 3]} << 24);
      }
      body.U32(tag++);  // pointer tag
    }
    body.EndBlock();
    lcio::AppendRecord(lcio::kEventRecord, body.bytes(), true, &file);
  }
  WriteText(path, std::string(file.begin(), file.end()));
}

/// The raw tables of ../shared/data/raw-daq/ with one small DIF geometry in `dir`: DIF 10 on
/// plate 1, 11 on plate 2, 12 on plate 3, 13 on plate 4 at dif_x = 90 (its pads beyond i = 95
/// are outside 96 × 96), DIF 3 a scintillator; runs 100-200.
inline std::string WriteTestGeometry(const std::filesystem::path& dir) {
  const std::filesystem::path shared = std::string(SDHCAL_SHARED_DATA) + "/raw-daq";
  std::filesystem::copy_file(shared / "hr2_pad_map.csv", dir / "hr2_pad_map.csv");
  std::filesystem::copy_file(shared / "asic_shift.csv", dir / "asic_shift.csv");
  const std::filesystem::path g = dir / "dif_geometry_test.csv";
  WriteText(g,
            "# runs=100-200 (test)\n"
            "# k = 1-based plate\n"
            "dif,k,dif_x,dif_y,type\n"
            "3,9,0,0,scintillator\n"
            "10,1,0,0,pad\n"
            "11,2,0,0,pad\n"
            "12,3,0,0,pad\n"
            "13,4,90,0,pad\n");
  return g.string();
}

}  // namespace sdhcal::testing
