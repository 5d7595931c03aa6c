// The mask (--mask): a CSV of pads and ASICs, loaded for a geometry, and the reader that drops
// the hits it masks and counts them; its errors name the file and line.
#include "io/hit_mask.h"

#include <gtest/gtest.h>

#include "io/input_error.h"
#include "tests/test_files.h"

namespace sdhcal {
namespace {

std::string WriteMask(const std::filesystem::path& dir, const std::string& rows) {
  const std::string path = (dir / "mask.csv").string();
  testing::WriteText(path, "# a comment\n" + std::string(kMaskHeader) + "\n" + rows);
  return path;
}

std::string LoadError(const std::string& path) {
  try {
    HitMask::Load(path, Geometry{});
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(HitMask, MasksItsPadsAndTheHitsOfItsAsics) {
  const auto dir = testing::ScratchDir();
  // Pad (3, 4) of layer 2, and ASIC 13 of layer 5: i 8-15, j 8-15.
  const HitMask m = HitMask::Load(WriteMask(dir, "pad,2,3,4,0,17,2000\nasic,5,,,13,900,40000\n"),
                                  Geometry{});
  EXPECT_EQ(m.n_pads(), 1u);
  EXPECT_EQ(m.asics(), (std::vector<std::pair<int, int>>{{5, 13}}));
  EXPECT_TRUE(m.Masks(Hit{3, 4, 2, 1, -1}));
  EXPECT_FALSE(m.Masks(Hit{4, 3, 2, 1, -1}));
  EXPECT_FALSE(m.Masks(Hit{3, 4, 3, 1, -1}));
  EXPECT_TRUE(m.Masks(Hit{8, 8, 5, 2, -1}));
  EXPECT_TRUE(m.Masks(Hit{15, 15, 5, 3, -1}));
  EXPECT_FALSE(m.Masks(Hit{16, 15, 5, 3, -1}));
}

TEST(HitMask, ReaderDropsAndCountsTheMaskedHits) {
  const auto dir = testing::ScratchDir();
  const std::string hits = (dir / "hits.csv").string();
  {
    RunMetadata run;
    run.Set("run", "1");
    auto w = CreateHitWriter(hits, run, false);
    Event e;
    e.run = 1;
    e.event = 1;
    e.hits = {{3, 4, 2, 1, -1}, {5, 5, 2, 1, -1}, {9, 9, 5, 2, -1}};
    w->Write(e);
    e.event = 2;
    e.hits = {{3, 4, 2, 3, -1}};
    w->Write(e);
    w->Close();
  }
  HitReaderOptions o;
  o.mask = WriteMask(dir, "pad,2,3,4,0,17,2000\nasic,5,,,13,900,40000\n");
  auto reader = OpenHitReader(hits, Geometry{}, o);
  Event e;
  ASSERT_TRUE(reader->Next(&e));
  EXPECT_EQ(e.hits, (std::vector<Hit>{{5, 5, 2, 1, -1}}));
  ASSERT_TRUE(reader->Next(&e));
  EXPECT_TRUE(e.hits.empty());  // the event stays, without its masked hit
  EXPECT_FALSE(reader->Next(&e));
  EXPECT_EQ(reader->masked_hits(), 3u);
  EXPECT_EQ(&reader->source() == reader.get(), false);  // a wrapper around the CSV reader
}

TEST(HitMask, BadRowsNameFileAndLine) {
  const auto dir = testing::ScratchDir();
  std::string path = WriteMask(dir, "pad,2,96,4,0,1,1\n");
  EXPECT_EQ(LoadError(path), path + ":3: pad (i=96, j=4) is outside the geometry's 96 x 96 pads");
  path = WriteMask(dir, "asic,48,,,1,1,1\n");
  EXPECT_EQ(LoadError(path), path + ":3: layer k '48' is not in 0-47");
  path = WriteMask(dir, "asic,1,,,144,1,1\n");
  EXPECT_EQ(LoadError(path), path + ":3: ASIC '144' is not in 0-143");
  path = WriteMask(dir, "chip,1,,,1,1,1\n");
  EXPECT_EQ(LoadError(path), path + ":3: kind 'chip' is neither pad nor asic");
  path = (dir / "no_header.csv").string();
  testing::WriteText(path, "pad,1,1,1,0\n");
  EXPECT_NE(LoadError(path).find(":1: expected the header"), std::string::npos);
}

}  // namespace
}  // namespace sdhcal
