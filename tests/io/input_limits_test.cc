// Issue 16, class 7: memory is set by the tool, not by the input. Each limit
// (docs/ROBUSTNESS.md, "Limits set by the tool") is accepted at its value and refused one
// step beyond, with an error naming the file and the dataset, record or line.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "core/geometry.h"
#include "io/features_csv.h"
#include "io/hdf5_common.h"
#include "io/hit_io.h"
#include "io/input_error.h"
#include "io/input_trace.h"
#include "io/line_reader.h"
#include "io/tracks_csv.h"
#include "io/truth_csv.h"
#include "tests/robustness/hostile_files.h"
#include "tests/test_files.h"

namespace sdhcal {
namespace {

namespace fs = std::filesystem;
using testing::WriteText;

const Geometry kGeometry;

size_t CountEvents(const fs::path& path) {
  auto reader = OpenHitReader(path.string(), kGeometry);
  Event e;
  size_t n = 0;
  while (reader->Next(&e)) ++n;
  return n;
}

std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

void WriteH5(const fs::path& path, const std::function<void(hid_t)>& edit) {
  RunMetadata m;
  m.Set("run", "7");
  {
    auto w = CreateHitWriter(path.string(), m, true);
    for (uint64_t e = 0; e < 3; ++e) {
      Event ev;
      ev.run = 7;
      ev.event = e;
      ev.hits = {Hit{1, 2, 3, 1, 0}, Hit{2, 2, 3, 2, -1}};
      w->Write(ev);
    }
    w->Close();
  }
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  edit(f);
  H5Fclose(f);
}

TEST(InputLimitsTest, Hdf5ChunksUpToTheLimit) {
  const fs::path path = testing::ScratchDir() / "in.h5";
  struct Column {
    const char* name;
    hsize_t bytes;  // per entry
  };
  for (const Column c : {Column{"/hits/i", 1}, Column{"/hits/segment", 4},
                         Column{"/events/first_hit", 8}, Column{"/events/event", 8}}) {
    SCOPED_TRACE(c.name);
    const hsize_t at_limit = hdf5::kMaxChunkBytes / c.bytes;
    WriteH5(path, [&](hid_t f) { hostile::Rechunk(f, c.name, at_limit); });
    EXPECT_EQ(CountEvents(path), 3u);
    WriteH5(path, [&](hid_t f) { hostile::Rechunk(f, c.name, at_limit + 1); });
    const std::string error = ErrorOf([&] { CountEvents(path); });
    EXPECT_NE(error.find(std::string("in.h5: dataset ") + c.name + ": chunks of " +
                         std::to_string(at_limit + 1) + " entries"),
              std::string::npos)
        << error;
    EXPECT_NE(error.find("exceed the 4 MiB the reader accepts"), std::string::npos) << error;
  }
}

TEST(InputLimitsTest, SlcioRecordBodiesUpToTheLimit) {
  const fs::path dir = testing::ScratchDir();
  // At the limit the body is inflated (and then is not LCIO: zeros); one byte more is
  // refused before any allocation.
  hostile::WriteZeroRecord(dir / "at.slcio", "LCRunHeader", lcio::kMaxRecordBodyBytes);
  std::string error = ErrorOf([&] { CountEvents(dir / "at.slcio"); });
  EXPECT_NE(error.find("at.slcio: record 0 (LCRunHeader) at byte 0, body byte 4: bad block "
                       "marker"),
            std::string::npos)
      << error;
  hostile::WriteZeroRecord(dir / "over.slcio", "LCEvent", lcio::kMaxRecordBodyBytes + 4);
  error = ErrorOf([&] { CountEvents(dir / "over.slcio"); });
  EXPECT_NE(error.find("over.slcio: record 0 (LCEvent) at byte 0: record body of 67108868 "
                       "bytes (uncompressed) exceeds the 64 MiB the reader accepts"),
            std::string::npos)
      << error;
  // A record the reader skips (not a run header or an event) costs nothing and is allowed.
  hostile::WriteZeroRecord(dir / "skipped.slcio", "LCIOIndex", lcio::kMaxRecordBodyBytes + 4);
  EXPECT_EQ(ErrorOf([&] { CountEvents(dir / "skipped.slcio"); }), "(no error)");
}

const std::string kFeatures =
    "run,event,particle,energy_gev,nhit,n1,n2,n3,nht,nht1,nht2,nht3,ntracks,shower_start\n";

std::string FeaturesError(const fs::path& dir, const std::string& row) {
  WriteText(dir / "f.csv", kFeatures + row + "\n");
  return ErrorOf([&] { ReadFeatures((dir / "f.csv").string(), [](const EventFeatures&) {}); });
}

TEST(InputLimitsTest, FeaturesCountsArePlausible) {
  const fs::path dir = testing::ScratchDir();
  const std::string pads = std::to_string(kMaxGeometryPads);
  EXPECT_EQ(FeaturesError(dir, "7,0,e-,10," + pads + "," + pads + ",0,0,0,0,0,0," + pads +
                                   ",254"),
            "(no error)");
  const std::string more = std::to_string(kMaxGeometryPads + 1);
  EXPECT_NE(FeaturesError(dir, "7,0,e-,10," + more + "," + more + ",0,0,0,0,0,0,1,5")
                .find("f.csv:2: column 'nhit': more than 16581375"),
            std::string::npos);
  // The example of the issue: ntracks = 1e8 made `separation` run for minutes at 5 GB.
  EXPECT_NE(FeaturesError(dir, "7,0,e-,10,100,60,30,10,0,0,0,0,100000000,5")
                .find("f.csv:2: column 'ntracks': more than 16581375"),
            std::string::npos);
  EXPECT_NE(FeaturesError(dir, "7,0,e-,10,100,60,30,10,0,0,0,0,101,5")
                .find("f.csv:2: inconsistent counts: ntracks = 101 exceeds nhit = 100"),
            std::string::npos);
  EXPECT_NE(FeaturesError(dir, "7,0,e-,10,100,60,30,10,0,0,0,0,1,255")
                .find("f.csv:2: column 'shower_start': must be -1 or a layer below 255"),
            std::string::npos);
}

TEST(InputLimitsTest, TracksAndTruthCountsArePlausible) {
  const fs::path dir = testing::ScratchDir();
  const std::string header =
      "run,event,track,nclusters,nhits,first_layer,last_layer,theta,rho,theta_p,rho_p,"
      "length_cm,length_lambda,angle_deg,chi2ndf_x,chi2ndf_y,quality\n";
  const auto tracks = [&](const std::string& counts) {
    WriteText(dir / "t.csv", header + "7,0," + counts + ",1.5,10,1.5,10,50,2.6,0.1,1,1,0\n");
    return ErrorOf([&] { ReadTracks((dir / "t.csv").string(), [](const TrackRecord&) {}); });
  };
  EXPECT_EQ(tracks("0,3,20,0,254"), "(no error)");
  EXPECT_NE(tracks("0,3,20,0,255").find("t.csv:2: column 'last_layer': 255 is outside 0 … 254"),
            std::string::npos);
  EXPECT_NE(tracks("0,3,16581376,0,9").find("column 'nhits': 16581376 is outside"),
            std::string::npos);
  EXPECT_NE(tracks("0,30,20,0,9").find("t.csv:2: nclusters 30 exceeds nhits 20"),
            std::string::npos);
  WriteText(dir / "truth.csv",
            std::string(kTruthCsvHeader) + "\n7,0,0,211,1,0,0,0,0,0,10,0,255\n");
  EXPECT_NE(ErrorOf([&] { ReadTruth((dir / "truth.csv").string(), [](const TruthSegment&) {}); })
                .find("truth.csv:2: last_layer: bad value '255'"),
            std::string::npos);
}

TEST(InputLimitsTest, OutOfMemoryContextNamesTheInput) {
  const fs::path dir = testing::ScratchDir();
  WriteText(dir / "a.csv", "x\n");
  { LineReader a((dir / "a.csv").string(), "test file"); }
  EXPECT_EQ(std::string(OutOfMemoryContext()),
            " after reading " + (dir / "a.csv").string() + " (the last input opened)");
  {
    LineReader a((dir / "a.csv").string(), "test file");
    EXPECT_EQ(std::string(OutOfMemoryContext()), " while reading " + (dir / "a.csv").string());
  }
  try {  // a reader destroyed by an exception: the read did not end
    LineReader a((dir / "a.csv").string(), "test file");
    throw std::bad_alloc();
  } catch (const std::bad_alloc&) {
    EXPECT_EQ(std::string(OutOfMemoryContext()), " while reading " + (dir / "a.csv").string());
  }
}

}  // namespace
}  // namespace sdhcal
