// CellIDEncoding parsing and decoding: SDHCAL strings, explicit offsets, signed fields.
#include <gtest/gtest.h>

#include <stdexcept>

#include "io/lcio_cellid.h"

namespace sdhcal::lcio {
namespace {

TEST(LcioCellIdTest, SdhcalEncodingLayout) {
  const CellIdEncoding enc = CellIdEncoding::Parse(kSdhcalCellIdEncoding);
  ASSERT_EQ(enc.fields().size(), 5u);
  const int expected_offset[5] = {0, 3, 6, 15, 24};
  const int expected_width[5] = {3, 3, 9, 9, 6};
  const char* names[5] = {"M", "S-1", "I", "J", "K-1"};
  for (int f = 0; f < 5; ++f) {
    EXPECT_EQ(enc.fields()[f].name, names[f]);
    EXPECT_EQ(enc.fields()[f].offset, expected_offset[f]);
    EXPECT_EQ(enc.fields()[f].width, expected_width[f]);
    EXPECT_FALSE(enc.fields()[f].is_signed);
  }
}

TEST(LcioCellIdTest, SdhcalPadsAreOneBasedInTheFile) {
  const PadDecoder pads(CellIdEncoding::Parse(kSdhcalCellIdEncoding));
  // I=1, J=96, K-1=47 (layer K=48), M=5, S-1=2: hand-assembled bits.
  const uint64_t id = 5u | 2u << 3 | 1u << 6 | 96u << 15 | 47u << 24;
  int64_t i, j, k;
  pads.Decode(id, &i, &j, &k);
  EXPECT_EQ(i, 0);
  EXPECT_EQ(j, 95);
  EXPECT_EQ(k, 47);
  // Encode is the inverse (module and stave 0).
  EXPECT_EQ(pads.Encode(0, 95, 47), uint64_t{1u << 6 | 96u << 15 | 47u << 24});
  EXPECT_THROW(pads.Encode(0, 0, 64), std::out_of_range);  // K-1 has 6 bits
}

TEST(LcioCellIdTest, FieldsStoringTheValueItself) {
  // "K" instead of "K-1": the file stores K (1-based), the toolkit uses K - 1.
  const PadDecoder pads(CellIdEncoding::Parse("I:7,J:7,K:6"));
  int64_t i, j, k;
  pads.Decode(uint64_t{10} | uint64_t{20} << 7 | uint64_t{30} << 14, &i, &j, &k);
  EXPECT_EQ(i, 9);
  EXPECT_EQ(j, 19);
  EXPECT_EQ(k, 29);
  EXPECT_THROW(PadDecoder(CellIdEncoding::Parse("I:7,J:7")), std::invalid_argument);
}

TEST(LcioCellIdTest, ExplicitOffsetsAndCellId1) {
  // Fields after an explicit offset continue from it; bits 32-63 come from cellID1.
  const CellIdEncoding enc = CellIdEncoding::Parse("system:5,side:-2,layer:9,module:8,x:32:-16,y:-16");
  ASSERT_EQ(enc.fields().size(), 6u);
  EXPECT_EQ(enc.fields()[4].offset, 32);
  EXPECT_EQ(enc.fields()[5].offset, 48);
  EXPECT_TRUE(enc.fields()[1].is_signed);
  uint64_t id = 0;
  CellIdEncoding::Set(&id, enc.fields()[0], 17);
  CellIdEncoding::Set(&id, enc.fields()[1], -1);
  CellIdEncoding::Set(&id, enc.fields()[4], -300);
  CellIdEncoding::Set(&id, enc.fields()[5], 1234);
  const int32_t id0 = static_cast<int32_t>(id & 0xffffffff);
  const int32_t id1 = static_cast<int32_t>(id >> 32);
  const uint64_t back = CellIdEncoding::Combine(id0, id1);
  EXPECT_EQ(back, id);
  EXPECT_EQ(CellIdEncoding::Get(back, enc.fields()[0]), 17);
  EXPECT_EQ(CellIdEncoding::Get(back, enc.fields()[1]), -1);
  EXPECT_EQ(CellIdEncoding::Get(back, enc.fields()[2]), 0);
  EXPECT_EQ(CellIdEncoding::Get(back, enc.fields()[4]), -300);
  EXPECT_EQ(CellIdEncoding::Get(back, enc.fields()[5]), 1234);
  // Raw bits: side = -1 in 2 bits is 0b11 at bits 5-6; x = -300 is 0xfed4 at bits 32-47.
  EXPECT_EQ((id >> 5) & 3, 3u);
  EXPECT_EQ((id >> 32) & 0xffff, 0xfed4u);
}

TEST(LcioCellIdTest, SignedRanges) {
  const CellIdEncoding enc = CellIdEncoding::Parse("a:-4");
  const CellIdField& a = enc.fields()[0];
  EXPECT_EQ(CellIdEncoding::Get(0x7, a), 7);
  EXPECT_EQ(CellIdEncoding::Get(0x8, a), -8);
  EXPECT_EQ(CellIdEncoding::Get(0xf, a), -1);
  uint64_t id = 0;
  EXPECT_THROW(CellIdEncoding::Set(&id, a, 8), std::out_of_range);
  EXPECT_THROW(CellIdEncoding::Set(&id, a, -9), std::out_of_range);
  EXPECT_NO_THROW(CellIdEncoding::Set(&id, a, -8));
  EXPECT_EQ(id, 8u);
}

TEST(LcioCellIdTest, RejectsMalformedStrings) {
  EXPECT_THROW(CellIdEncoding::Parse(""), std::invalid_argument);
  EXPECT_THROW(CellIdEncoding::Parse("I:9,,J:9"), std::invalid_argument);
  EXPECT_THROW(CellIdEncoding::Parse("I"), std::invalid_argument);
  EXPECT_THROW(CellIdEncoding::Parse("I:x"), std::invalid_argument);
  EXPECT_THROW(CellIdEncoding::Parse("I:0"), std::invalid_argument);
  EXPECT_THROW(CellIdEncoding::Parse("I:60,J:9"), std::invalid_argument);   // past bit 63
  EXPECT_THROW(CellIdEncoding::Parse("I:9,J:4:9"), std::invalid_argument);  // overlap
  EXPECT_THROW(CellIdEncoding::Parse("I:9,I:9"), std::invalid_argument);    // duplicate
  EXPECT_NO_THROW(CellIdEncoding::Parse(" M:3 , S-1:3,I:9,J:9,K-1:6 "));
}

}  // namespace
}  // namespace sdhcal::lcio
