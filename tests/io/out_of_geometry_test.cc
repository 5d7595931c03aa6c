// --out_of_geometry: every hit reader (.csv, .h5, .slcio) refuses a hit on a pad outside the
// geometry by default, with an error that names the flag, and under kDrop skips and counts
// it, keeping every other hit. Also the reference files of ../shared/data/reference-sim,
// whose simulated layers are a little wider than 96 × 96 pads.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "io/hit_io.h"
#include "io/input_error.h"
#include "tests/test_files.h"

namespace sdhcal {
namespace {

// Two events; event 1 has hits at i = 96, j = 100 and k = 48, outside the default geometry.
std::vector<Event> EventsWithOutsideHits() {
  std::vector<Event> events(2);
  events[0].run = events[1].run = 5;
  events[0].event = 0;
  events[1].event = 1;
  events[0].hits = {{10, 10, 0, 1, -1}, {11, 10, 0, 2, -1}};
  events[1].hits = {{95, 3, 2, 3, -1}, {96, 3, 2, 1, -1}, {4, 100, 3, 2, -1},
                    {4, 4, 5, 1, -1},  {7, 7, 48, 1, -1}};
  return events;
}

class OutOfGeometryTest : public ::testing::TestWithParam<std::string> {
 protected:
  std::string Write() {
    const std::string path = (sdhcal::testing::ScratchDir() / ("hits" + GetParam())).string();
    RunMetadata m;
    m.Set("run", "5");
    auto w = CreateHitWriter(path, m, false);
    for (const Event& e : EventsWithOutsideHits()) w->Write(e);
    w->Close();
    return path;
  }
};

TEST_P(OutOfGeometryTest, ErrorByDefaultNamesTheFlag) {
  const std::string path = Write();
  auto reader = OpenHitReader(path, Geometry{});
  Event e;
  ASSERT_TRUE(reader->Next(&e));
  try {
    reader->Next(&e);
    FAIL() << "no error for a hit outside the geometry";
  } catch (const InputError& error) {
    const std::string what = error.what();
    EXPECT_NE(what.find(path), std::string::npos) << what;
    EXPECT_NE(what.find("96"), std::string::npos) << what;
    EXPECT_NE(what.find("--out_of_geometry=drop"), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  }
}

TEST_P(OutOfGeometryTest, DropSkipsAndCountsOnlyTheOutsideHits) {
  const std::string path = Write();
  HitReaderOptions options;
  options.out_of_geometry = OutOfGeometry::kDrop;
  auto reader = OpenHitReader(path, Geometry{}, options);
  Event e;
  ASSERT_TRUE(reader->Next(&e));
  EXPECT_EQ(e.hits, EventsWithOutsideHits()[0].hits);
  EXPECT_EQ(reader->dropped_out_of_geometry(), 0u);
  ASSERT_TRUE(reader->Next(&e));
  const std::vector<Hit> kept = {{95, 3, 2, 3, -1}, {4, 4, 5, 1, -1}};
  EXPECT_EQ(e.hits, kept);
  EXPECT_FALSE(reader->Next(&e));
  EXPECT_EQ(reader->dropped_out_of_geometry(), 3u);
  EXPECT_EQ(CountOutOfGeometry(path, Geometry{}, options), 3u);
}

INSTANTIATE_TEST_SUITE_P(Formats, OutOfGeometryTest, ::testing::Values(".csv", ".h5", ".slcio"),
                         [](const auto& info) { return info.param.substr(1); });

TEST(OutOfGeometryPolicyTest, ParsesTheTwoNamesOnly) {
  EXPECT_EQ(ParseOutOfGeometry("error"), OutOfGeometry::kError);
  EXPECT_EQ(ParseOutOfGeometry("drop"), OutOfGeometry::kDrop);
  EXPECT_STREQ(OutOfGeometryName(OutOfGeometry::kDrop), "drop");
  try {
    ParseOutOfGeometry("skip");
    FAIL();
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("--out_of_geometry"), std::string::npos);
  }
}

// The Geant4 + SimDigital reference: 2 and 7 hits outside 1 … 96 (its README).
TEST(OutOfGeometryPolicyTest, ReferenceFilesReadWithDrop) {
  const std::string dir = std::string(SDHCAL_SHARED_DATA) + "/reference-sim/";
  HitReaderOptions options;
  options.lcio_collection = "HCALEndcap";
  EXPECT_THROW(CountOutOfGeometry(dir + "pim5evt1000.slcio", Geometry{}, options), InputError);
  options.out_of_geometry = OutOfGeometry::kDrop;
  EXPECT_EQ(CountOutOfGeometry(dir + "pim5evt1000.slcio", Geometry{}, options), 2u);
  EXPECT_EQ(CountOutOfGeometry(dir + "pim10evt1000.slcio", Geometry{}, options), 7u);
}

}  // namespace
}  // namespace sdhcal
