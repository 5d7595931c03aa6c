// Issue 16, class 6: run and event numbers never change on the way through. A run number is
// any int64_t, an event number 0 … 2^63 − 1 (core/event.h); every reader refuses what does
// not fit, every writer writes exactly what it was given. Before: run = 2^64 − 1 in an HDF5
// attribute came back as 2^63 − 1, the CSV writer wrote event 2^64 − 1 as -1, and the
// .slcio writer's error called event 2^64 − 1 "9223372036854775807".
#include <gtest/gtest.h>
#include <hdf5.h>

#include <climits>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "io/features_csv.h"
#include "io/hit_io.h"
#include "io/input_error.h"
#include "io/tracks_csv.h"
#include "io/truth_csv.h"
#include "tests/robustness/hostile_files.h"
#include "tests/test_files.h"

namespace sdhcal {
namespace {

namespace fs = std::filesystem;
using testing::ReadText;
using testing::WriteText;

const Geometry kGeometry;

std::vector<Event> ReadAll(const fs::path& path, RunMetadata* metadata = nullptr) {
  auto reader = OpenHitReader(path.string(), kGeometry);
  std::vector<Event> events;
  Event e;
  while (reader->Next(&e)) events.push_back(e);
  if (metadata) *metadata = reader->metadata();
  return events;
}

void ExpectInputError(const std::function<void()>& read, const std::string& where,
                      const std::string& what) {
  try {
    read();
    ADD_FAILURE() << "no error; expected " << where << " … " << what;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(where), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
  }
}

TEST(NumberRangesTest, RequireEventRange) {
  EXPECT_NO_THROW(RequireEventRange(0, 0, "--f"));
  EXPECT_NO_THROW(RequireEventRange(kMaxEventNumber, 1, "--f"));
  EXPECT_NO_THROW(RequireEventRange(0, kMaxEventNumber + 1, "--f"));  // 0 … 2^63 − 1
  EXPECT_THROW(RequireEventRange(kMaxEventNumber, 2, "--f"), std::invalid_argument);
  EXPECT_THROW(RequireEventRange(kMaxEventNumber + 1, 0, "--f"), std::invalid_argument);
  EXPECT_THROW(RequireEventRange(~0ull, 3, "--f"), std::invalid_argument);  // wrapped to 0, 1
  EXPECT_THROW(RequireEventRange(1, kMaxEventNumber + 1, "--f"), std::invalid_argument);
  EXPECT_THROW(RequireEventRange(5, ~0ull, "--f"), std::invalid_argument);
}

TEST(NumberRangesTest, CsvEventNumbersUpTo2To63Minus1) {
  const fs::path dir = testing::ScratchDir();
  const std::string head = "# run=-9223372036854775808\nevent,i,j,k,threshold\n";
  WriteText(dir / "max.csv", head + "9223372036854775807,1,2,3,1\n");
  RunMetadata m;
  const auto events = ReadAll(dir / "max.csv", &m);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].event, kMaxEventNumber);
  EXPECT_EQ(events[0].run, INT64_MIN);
  // The writer writes it back digit for digit (it wrote 2^64 − 1 as "-1" before).
  {
    auto w = CreateHitWriter((dir / "copy.csv").string(), m, false);
    w->Write(events[0]);
    w->Close();
  }
  EXPECT_EQ(ReadText(dir / "copy.csv"), ReadText(dir / "max.csv"));
  WriteText(dir / "big.csv", head + "9223372036854775808,1,2,3,1\n");
  ExpectInputError([&] { ReadAll(dir / "big.csv"); }, "big.csv:3",
                   "column 'event': event 9223372036854775808 is outside 0 … "
                   "9223372036854775807");
  WriteText(dir / "max64.csv", head + "18446744073709551615,1,2,3,1\n");
  ExpectInputError([&] { ReadAll(dir / "max64.csv"); }, "max64.csv:3", "is outside 0 … ");
  WriteText(dir / "run.csv", "# run=18446744073709551615\nevent,i,j,k,threshold\n0,1,2,3,1\n");
  ExpectInputError([&] { ReadAll(dir / "run.csv"); }, "run.csv",
                   "'18446744073709551615' is outside the 64-bit range");
}

void H5File(const fs::path& path, const std::function<void(hid_t)>& edit) {
  RunMetadata m;
  m.Set("run", "7");
  {
    auto w = CreateHitWriter(path.string(), m, false);
    for (uint64_t e = 0; e < 3; ++e) {
      Event ev;
      ev.run = 7;
      ev.event = e;
      ev.hits = {Hit{1, 2, 3, 1, -1}};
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

void EventColumn(hid_t f, const std::vector<uint64_t>& values) {
  H5Ldelete(f, "/events/event", H5P_DEFAULT);
  hsize_t n = values.size();
  const hid_t space = H5Screate_simple(1, &n, nullptr);
  const hid_t d = H5Dcreate2(f, "/events/event", H5T_STD_U64LE, space, H5P_DEFAULT,
                             H5P_DEFAULT, H5P_DEFAULT);
  H5Dwrite(d, H5T_NATIVE_UINT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data());
  H5Dclose(d);
  H5Sclose(space);
}

TEST(NumberRangesTest, Hdf5RunAndEventNumbersAreExactOrRefused) {
  const fs::path dir = testing::ScratchDir();
  const fs::path path = dir / "in.h5";
  H5File(path, [](hid_t f) {
    const long long v = INT64_MAX;
    hostile::ScalarAttribute(f, "run", H5T_STD_I64LE, H5T_NATIVE_LLONG, &v);
    EventColumn(f, {0, 1, kMaxEventNumber});
  });
  auto events = ReadAll(path);
  ASSERT_EQ(events.size(), 3u);
  EXPECT_EQ(events[0].run, INT64_MAX);
  EXPECT_EQ(events[2].event, kMaxEventNumber);

  H5File(path, [](hid_t f) {
    const unsigned long long v = ~0ull;  // read as 2^63 − 1 before
    hostile::ScalarAttribute(f, "run", H5T_STD_U64LE, H5T_NATIVE_ULLONG, &v);
  });
  ExpectInputError([&] { ReadAll(path); }, "in.h5: attribute /run",
                   "'18446744073709551615' is outside the 64-bit range");
  H5File(path, [](hid_t f) {
    const unsigned char v[16] = {5};
    const hid_t type = H5Tcopy(H5T_STD_U64LE);
    H5Tset_size(type, 16);
    hostile::ScalarAttribute(f, "run", type, type, v);
    H5Tclose(type);
  });
  ExpectInputError([&] { ReadAll(path); }, "in.h5: attribute /run", "wider than 64 bits");
  H5File(path, [](hid_t f) { EventColumn(f, {0, 1, kMaxEventNumber + 1}); });
  ExpectInputError([&] { ReadAll(path); }, "in.h5: dataset /events/event entry 2",
                   "event 9223372036854775808 is outside 0 … 9223372036854775807");
}

TEST(NumberRangesTest, SlcioWriterNamesTheNumberThatDoesNotFit) {
  const fs::path dir = testing::ScratchDir();
  RunMetadata m;
  m.Set("run", "7");
  Event e;
  e.run = 7;
  e.event = 1ull << 31;
  auto w = CreateHitWriter((dir / "out.slcio").string(), m, false);
  try {
    w->Write(e);
    ADD_FAILURE() << "accepted";
  } catch (const OutputError& x) {
    EXPECT_NE(std::string(x.what()).find("event number 2147483648 does not fit"),
              std::string::npos)
        << x.what();
  }
  e.event = ~0ull;
  EXPECT_THROW(w->Write(e), OutputError);
  m.Set("run", "2147483648");
  EXPECT_THROW(CreateHitWriter((dir / "run.slcio").string(), m, false), OutputError);
}

const std::string kFeatures =
    "run,event,particle,energy_gev,nhit,n1,n2,n3,nht,nht1,nht2,nht3,ntracks,shower_start\n";

TEST(NumberRangesTest, FeaturesTracksAndTruthRefuseNumbersThatDoNotFit) {
  const fs::path dir = testing::ScratchDir();
  const auto features = [&](const std::string& run, const std::string& event) {
    WriteText(dir / "f.csv", kFeatures + run + "," + event + ",pi-,10,5,5,0,0,0,0,0,0,1,3\n");
    std::vector<EventFeatures> rows;
    ReadFeatures((dir / "f.csv").string(), [&](const EventFeatures& f) { rows.push_back(f); });
    return rows;
  };
  const auto rows = features("-9223372036854775808", "9223372036854775807");
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].run, INT64_MIN);
  EXPECT_EQ(rows[0].event, kMaxEventNumber);
  ExpectInputError([&] { features("7", "9223372036854775808"); }, "f.csv:2",
                   "column 'event': event 9223372036854775808 is outside 0 … ");
  ExpectInputError([&] { features("18446744073709551615", "0"); }, "f.csv:2",
                   "column 'run': out of the 64-bit range");

  const std::string track = ",0,3,20,0,19,1.5,10,1.5,10,50,2.6,0.1,1,1,0\n";
  WriteText(dir / "t.csv", "run,event,track,nclusters,nhits,first_layer,last_layer,theta,rho,"
                           "theta_p,rho_p,length_cm,length_lambda,angle_deg,chi2ndf_x,"
                           "chi2ndf_y,quality\n7,9223372036854775808" + track);
  ExpectInputError([&] { ReadTracks((dir / "t.csv").string(), [](const TrackRecord&) {}); },
                   "t.csv:2", "column 'event': event 9223372036854775808 is outside");
  WriteText(dir / "truth.csv", std::string(kTruthCsvHeader) +
                                   "\n7,9223372036854775808,0,211,1,0,0,0,0,0,10,0,3\n");
  ExpectInputError([&] { ReadTruth((dir / "truth.csv").string(), [](const TruthSegment&) {}); },
                   "truth.csv:2", "event: event 9223372036854775808 is outside");
}

}  // namespace
}  // namespace sdhcal
