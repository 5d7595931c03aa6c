// The DIF-buffer decoder against buffers built from known hits (tests/io/raw_daq_encoder.h),
// and each kind of corruption with the byte it names.
#include "io/raw_daq_decode.h"

#include <gtest/gtest.h>

#include "tests/io/raw_daq_encoder.h"

namespace sdhcal {
namespace {

using raw::DaqLayout;
using raw::DecodedDif;
using raw::DifError;
using testing::EncodedHit;
using testing::EncodeDif;

TEST(RawDaqDecode, GrayCodeRoundTrips) {
  for (uint32_t b : {0u, 1u, 2u, 3u, 1000u, 0x7fffffu, 0xffffffu}) {
    EXPECT_EQ(raw::GrayToBinary(testing::BinaryToGray(b)), b);
  }
  EXPECT_EQ(raw::GrayToBinary(0b110), 0b100u);
}

void ExpectDecodes(DaqLayout layout) {
  const uint32_t dif_bcid = 5000;
  // Every channel position of a byte, each threshold, two ASICs and two frames of one ASIC.
  const std::vector<EncodedHit> hits = {{1, 0, 1, 4990},  {1, 17, 2, 4990}, {1, 63, 3, 4990},
                                        {1, 42, 1, 4998}, {48, 5, 3, 5001}, {48, 30, 2, 5001},
                                        {48, 47, 1, 5001}};
  const std::vector<uint8_t> bytes = EncodeDif(layout, 77, dif_bcid, hits);
  EXPECT_EQ(raw::DetectLayout(bytes.data(), bytes.size()), layout);
  DecodedDif d;
  raw::DecodeDif(bytes.data(), bytes.size(), layout, &d);
  EXPECT_EQ(d.header.dif, 77);
  EXPECT_EQ(d.header.dtc, 7u);
  EXPECT_EQ(d.header.gtc, 9u);
  EXPECT_EQ(d.header.dif_bcid, dif_bcid);
  EXPECT_EQ(d.header.absolute_bcid, (uint64_t{1} << 24) + dif_bcid);
  EXPECT_EQ(d.frames, 3u);
  ASSERT_EQ(d.hits.size(), hits.size());
  // Decoded in frame order, then channel order: the same order as `hits` here.
  for (size_t n = 0; n < hits.size(); ++n) {
    SCOPED_TRACE(n);
    EXPECT_EQ(d.hits[n].asic, hits[n].asic);
    EXPECT_EQ(d.hits[n].channel, hits[n].channel);
    EXPECT_EQ(d.hits[n].threshold, hits[n].threshold);
    // DIF BCID − frame BCID modulo 2^24: a frame after the DIF BCID wraps.
    EXPECT_EQ(d.hits[n].time, (dif_bcid - hits[n].bcid) & 0xffffffu);
  }
  EXPECT_EQ(d.hits[4].time, (1u << 24) - 1);
}

TEST(RawDaqDecode, DimDaqBufferDecodesToTheHitsEncoded) { ExpectDecodes(DaqLayout::kDimDaq); }
TEST(RawDaqDecode, XdaqBufferDecodesToTheHitsEncoded) { ExpectDecodes(DaqLayout::kXdaq); }

TEST(RawDaqDecode, StartByteIsSearchedAt92To94InXdaq) {
  std::vector<uint8_t> b = EncodeDif(DaqLayout::kXdaq, 5, 10, {{3, 1, 1, 9}});
  b.erase(b.begin());  // start byte now at 93
  b.push_back(0);
  DecodedDif d;
  raw::DecodeDif(b.data(), b.size(), DaqLayout::kXdaq, &d);
  EXPECT_EQ(d.header.start, 93u);
  EXPECT_EQ(d.hits.size(), 1u);
}

// The error's byte and message for a corrupt copy of a good buffer.
DifError DecodeError(const std::vector<uint8_t>& b, DaqLayout layout) {
  DecodedDif d;
  try {
    raw::DecodeDif(b.data(), b.size(), layout, &d);
  } catch (const DifError& e) {
    return e;
  }
  ADD_FAILURE() << "decoded without error";
  return DifError(0, 0, "");
}

// Header 24 + 1 (0xB4): the first frame's ASIC id is at byte 24 + 24 + 1 = 49 (DimDaq).
constexpr size_t kFirstFrame = 49;

TEST(RawDaqDecode, BadStartByte) {
  std::vector<uint8_t> b = EncodeDif(DaqLayout::kDimDaq, 12, 100, {{1, 0, 1, 99}});
  b[24] = 0x42;
  const DifError e = DecodeError(b, DaqLayout::kDimDaq);
  EXPECT_EQ(e.offset(), 24u);
  EXPECT_EQ(e.dif(), 12);  // from the prefix
  EXPECT_STREQ(e.what(),
               "0x42 is not a DIF start byte (0xB0, or 0xBB with temperatures, expected at byte "
               "24 in the dimdaq layout)");
}

TEST(RawDaqDecode, TruncatedFrame) {
  std::vector<uint8_t> b = EncodeDif(DaqLayout::kDimDaq, 12, 100, {{1, 0, 1, 99}});
  b.resize(kFirstFrame + 11);
  const DifError e = DecodeError(b, DaqLayout::kDimDaq);
  EXPECT_EQ(e.offset(), kFirstFrame);
  EXPECT_STREQ(e.what(), "frame of ASIC 1 truncated (11 of 20 bytes)");
}

TEST(RawDaqDecode, AsicIdOutOfRange) {
  for (const int asic : {0, 49}) {
    std::vector<uint8_t> b = EncodeDif(DaqLayout::kDimDaq, 12, 100, {{1, 0, 1, 99}});
    b[kFirstFrame] = static_cast<uint8_t>(asic);
    const DifError e = DecodeError(b, DaqLayout::kDimDaq);
    EXPECT_EQ(e.offset(), kFirstFrame);
    EXPECT_EQ(e.dif(), 12);
    EXPECT_EQ(std::string(e.what()),
              "ASIC id " + std::to_string(asic) + " outside 1-48 (corrupt frame)");
  }
}

TEST(RawDaqDecode, MissingTrailer) {
  std::vector<uint8_t> b = EncodeDif(DaqLayout::kXdaq, 12, 100, {{1, 0, 1, 99}});
  const size_t trailer = 94 + 24 + 1 + 20 + 1;  // after 0xB4, one frame, 0xA3
  ASSERT_EQ(b[trailer], raw::kDifEnd);
  b.resize(trailer);
  DifError e = DecodeError(b, DaqLayout::kXdaq);
  EXPECT_EQ(e.offset(), trailer);
  EXPECT_STREQ(e.what(), "the DIF data end without the 0xA0 trailer");
  b.push_back(0x55);  // a wrong byte where the trailer belongs
  e = DecodeError(b, DaqLayout::kXdaq);
  EXPECT_EQ(e.offset(), trailer);
  EXPECT_STREQ(e.what(), "0x55 where an ASIC block (0xB4) or the trailer (0xA0) was expected");
}

TEST(RawDaqDecode, DimDaqPrefixMustAgreeWithTheData) {
  std::vector<uint8_t> b = EncodeDif(DaqLayout::kDimDaq, 12, 100, {{1, 0, 1, 99}});
  b[20] += 1;  // byte count
  EXPECT_EQ(DecodeError(b, DaqLayout::kDimDaq).offset(), 20u);
  b[20] -= 1;
  b[16] = 13;  // DIF id
  EXPECT_STREQ(DecodeError(b, DaqLayout::kDimDaq).what(),
               "the DimDaq prefix names DIF 13, the header at byte 24 DIF 12");
}

// Issue 35: a prefix DIF word >= 256 (no one-byte DIF id) was skipped, so 0xFFFFFFFF over
// DIF 16 decoded with "corrupt 0". Every word is compared.
TEST(RawDaqDecode, DimDaqPrefixWordsOf256AndMoreAreCompared) {
  for (const uint32_t word : {256u, 0x10010u, 0xFFFFFFFFu}) {
    std::vector<uint8_t> b = EncodeDif(DaqLayout::kDimDaq, 16, 100, {{1, 0, 1, 99}});
    for (int k = 0; k < 4; ++k) b[16 + k] = static_cast<uint8_t>(word >> (8 * k));
    const DifError e = DecodeError(b, DaqLayout::kDimDaq);
    EXPECT_EQ(e.offset(), 16u) << word;
    EXPECT_EQ(std::string(e.what()), "the DimDaq prefix names DIF " + std::to_string(word) +
                                         ", the header at byte 24 DIF 16");
  }
}

TEST(RawDaqDecode, ShortBuffersAreErrorsNotReads) {
  const std::vector<uint8_t> good = EncodeDif(DaqLayout::kDimDaq, 12, 100, {{1, 0, 1, 99}});
  for (size_t n = 0; n < good.size(); ++n) {
    const std::vector<uint8_t> cut(good.begin(), good.begin() + n);
    DecodedDif d;
    if (n < good[20]) {  // the prefix counts the bytes to the end of the CRC; then padding
      EXPECT_THROW(raw::DecodeDif(cut.data(), cut.size(), DaqLayout::kDimDaq, &d), DifError) << n;
    }
  }
}

}  // namespace
}  // namespace sdhcal
