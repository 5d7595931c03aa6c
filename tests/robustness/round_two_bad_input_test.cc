// The bad-input matrix, round two (issue 16, classes 5-7), through the commands:
//  5. round trips: what a writer writes its reader reads back, so metadata no format can
//     carry (NUL, over-long, duplicate keys, keys a format reserves) is refused on reading or
//     writing, and a hit no reader accepts (segment -5) is refused where it comes in;
//  6. integers that would silently change: run and event numbers out of their ranges
//     (core/event.h), in every reader and for --first_event;
//  7. memory set by the input: chunk, record and count limits (docs/ROBUSTNESS.md);
//  8. messages: NUL, CR, escape sequences, invalid UTF-8 and 60 KB fields in what an error
//     quotes, comments-only files, named pipes, and a library's log line before the error.
// Each case is checked against the promise of tests/robustness/bad_case.h. The first cases of
// each class are the examples of the issue.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <sys/stat.h>

#include <algorithm>
#include <string>
#include <vector>

#include "tests/robustness/bad_case.h"
#include "tests/robustness/hostile_files.h"

namespace sdhcal::robust {
namespace {

using hostile::CraftedEvent;

const std::string kReco = "reco --input={d}/in.csv --features={d}/f.csv --tracks={d}/t.csv";
const std::string kRecoH5 = "reco --input={d}/in.h5 --features={d}/f.csv";
const std::string kRecoSlcio = "reco --input={d}/in.slcio --features={d}/f.csv";
const std::string kCalibrate =
    "calibrate --features={d}/in.csv --method=standard --output={d}/c.json";
const std::string kSeparation = "separation --features={d}/in.csv --output_dir={d}/sep";
const std::string kEvaluate =
    "evaluate --input={d}/hits.csv --truth={d}/truth.csv --output={d}/eval.json";
const std::string kSimulate =
    "simulate --particle=pi- --energy=10 --seed=1 --output={d}/sim.csv --events=";

std::string Hits(const std::string& rows, const std::string& meta = "# run=1\n") {
  return meta + kHitsHeader + rows;
}

std::function<void(const fs::path&)> H5(std::function<void(hid_t)> edit) {
  return [=](const fs::path& dir) {
    WriteHits(dir / "in.h5", SmallEvents(3), true);
    H5Edit(dir / "in.h5", edit);
  };
}

std::function<void(const fs::path&)> Slcio(
    std::vector<std::pair<std::string, std::string>> params, std::vector<CraftedEvent> events) {
  return [=](const fs::path& dir) { hostile::WriteCraftedSlcio(dir / "in.slcio", params, events); };
}

// A features file of one e- and one pi- event with the given pion counts.
std::function<void(const fs::path&)> Features(const std::string& pion_row) {
  return Text("in.csv", kFeaturesHeader + "7,0,e-,10,100,60,30,10,0,0,0,0,0,5\n" + pion_row +
                            "\n");
}

void EventColumn(hid_t f, std::vector<uint64_t> v) {
  ReplaceDataset<uint64_t>(f, "/events/event", H5T_STD_U64LE, H5T_NATIVE_UINT64, v);
}

const CraftedEvent kEvent{0, {{1, 2, 3, 1, 0}}};

void AddClass5(std::vector<BadCase>& c) {
  c.push_back({"SlcioSegmentMinus5",
               Slcio({{"run", "7"}}, {kEvent, {1, {{1, 2, 3, 1, -5}}}}),
               "convert --input={d}/in.slcio --output={d}/out.csv",
               "in.slcio: record 4 (LCEvent) at byte", "hit 0: type -5 is not a truth segment"});
  c.push_back({"CsvDuplicateMetadataKey",
               Text("in.csv", Hits("0,1,2,3,1\n", "# run=1\n# a=1\n# a=2\n")), kReco,
               "in.csv:3", "key 'a' appears twice"});
  c.push_back({"CsvMetadataNul", Text("in.csv", Hits("0,1,2,3,1\n", "# note=a%00b\n")), kReco,
               "in.csv:1", "key 'note': value contains a NUL byte"});
  c.push_back({"CsvMetadataValueOver16KiB",
               Text("in.csv", Hits("0,1,2,3,1\n", "# note=" + std::string(16385, 'x') + "\n")),
               kReco, "in.csv:1", "value of 16385 bytes, more than 16384"});
  c.push_back({"CsvMetadataEntries1025",
               [](const fs::path& d) {
                 std::string meta;
                 for (int n = 0; n <= 1024; ++n) meta += "# k" + std::to_string(n) + "=\n";
                 testing::WriteText(d / "in.csv", Hits("0,1,2,3,1\n", meta));
               },
               kReco, "in.csv:1025", "more than 1024 metadata entries"});
  c.push_back({"H5AttributeWithNul", H5([](hid_t f) {
                 hostile::FixedStringAttribute(f, "note", std::string("line\0\nmore", 10));
               }),
               kRecoH5, "in.h5: attribute /note", "string contains a NUL byte"});
  c.push_back({"H5AttributeNameNewline256", H5([](hid_t f) {
                 hostile::FixedStringAttribute(f, "a\n" + std::string(300, 'k'), "x");
               }),
               kRecoH5, "in.h5: attribute /a\\nkkk", "is 302 bytes long, more than 256"});
  c.push_back({"H5AttributeOver16KiB", H5([](hid_t f) {
                 hostile::FixedStringAttribute(f, "note", std::string(20000, 'v'));
               }),
               kRecoH5, "in.h5: attribute /note", "string of 20000 bytes, more than 16384"});
  c.push_back({"SlcioDuplicateParameter", Slcio({{"run", "7"}, {"a", "1"}, {"a", "2"}}, {kEvent}),
               kRecoSlcio, "in.slcio: record 0 (LCRunHeader) at byte 0",
               "run header parameter: key 'a' appears twice"});
  c.push_back({"ConvertReservedKeyToH5", Text("in.csv", Hits("0,1,2,3,1\n", "# format=x\n")),
               "convert --input={d}/in.csv --output={d}/out.h5", "out.h5: metadata",
               "key 'format' is reserved by the format"});
  c.push_back({"ConvertReservedKeyToSlcio",
               Text("in.csv", Hits("0,1,2,3,1\n", "# SDHCAL_SEGMENT_IN_TYPE=1\n")),
               "convert --input={d}/in.csv --output={d}/out.slcio", "out.slcio: metadata",
               "key 'SDHCAL_SEGMENT_IN_TYPE' is reserved"});
}

void AddClass6(std::vector<BadCase>& c) {
  c.push_back({"SimulateFirstEventWraps", [](const fs::path&) {},
               kSimulate + "3 --first_event=18446744073709551615", "--first_event, --events",
               "first event 18446744073709551615 and 3 events go beyond the largest event "
               "number 9223372036854775807"});
  c.push_back({"H5RunUint64Max", H5([](hid_t f) {
                 const unsigned long long v = ~0ull;
                 hostile::ScalarAttribute(f, "run", H5T_STD_U64LE, H5T_NATIVE_ULLONG, &v);
               }),
               kRecoH5, "in.h5: attribute /run",
               "'18446744073709551615' is outside the 64-bit range"});
  c.push_back({"HitsCsvEventUint64Max", Text("in.csv", Hits("18446744073709551615,1,2,3,1\n")),
               kReco, "in.csv:3",
               "column 'event': event 18446744073709551615 is outside 0 … 9223372036854775807"});
  c.push_back({"SimulateLastEventPast2To63", [](const fs::path&) {},
               kSimulate + "2 --first_event=9223372036854775807", "--first_event, --events",
               "go beyond the largest event number"});
  c.push_back({"HitsCsvEvent2To63", Text("in.csv", Hits("9223372036854775808,1,2,3,1\n")), kReco,
               "in.csv:3", "event 9223372036854775808 is outside 0 … 9223372036854775807"});
  c.push_back({"HitsCsvRunBeyond64Bits",
               Text("in.csv", Hits("0,1,2,3,1\n", "# run=18446744073709551615\n")), kReco,
               "in.csv", "'18446744073709551615' is outside the 64-bit range"});
  c.push_back({"H5Event2To63", H5([](hid_t f) { EventColumn(f, {0, 1, 1ull << 63}); }), kRecoH5,
               "in.h5: dataset /events/event entry 2", "event 9223372036854775808 is outside"});
  c.push_back({"H5Run128Bits", H5([](hid_t f) {
                 const unsigned char v[16] = {7};
                 const hid_t type = H5Tcopy(H5T_STD_I64LE);
                 H5Tset_size(type, 16);
                 hostile::ScalarAttribute(f, "run", type, type, v);
                 H5Tclose(type);
               }),
               kRecoH5, "in.h5: attribute /run", "a 128-bit number, wider than 64 bits"});
  c.push_back({"FeaturesEvent2To63",
               Text("in.csv", GoodFeaturesCsv(2) +
                                  "7,9223372036854775808,pi-,10,100,60,30,10,0,0,0,0,1,5\n"),
               kCalibrate, "in.csv:4", "column 'event': event 9223372036854775808 is outside"});
  c.push_back({"FeaturesRunBeyond64Bits",
               Text("in.csv", kFeaturesHeader +
                                  "18446744073709551615,0,pi-,10,100,60,30,10,0,0,0,0,1,5\n"),
               kCalibrate, "in.csv:2", "column 'run': out of the 64-bit range"});
  c.push_back({"TruthEvent2To63",
               All({Text("hits.csv", "# run=1\nevent,i,j,k,threshold,segment\n0,1,2,3,1,0\n"),
                    Text("truth.csv", std::string(kTruthCsvHeader) +
                                          "\n1,9223372036854775808,0,211,1,0,0,0,0,0,10,0,3\n")}),
               kEvaluate, "truth.csv:2", "event: event 9223372036854775808 is outside"});
  c.push_back({"ConvertEventBeyondInt32ToSlcio", Text("in.csv", Hits("2147483648,1,2,3,1\n")),
               "convert --input={d}/in.csv --output={d}/out.slcio", "out.slcio",
               "event number 2147483648 does not fit LCIO's 32-bit field"});
}

void AddClass7(std::vector<BadCase>& c) {
  c.push_back({"H5GzipChunks2To29",
               H5([](hid_t f) { hostile::Rechunk(f, "/hits/i", 1u << 29, 1); }), kRecoH5, "in.h5: dataset /hits/i",
               "chunks of 536870912 entries (536870912 bytes) exceed the 4 MiB"});
  c.push_back({"SlcioInflatesTo1GiB",
               [](const fs::path& d) {
                 hostile::WriteZeroRecord(d / "in.slcio", "LCRunHeader", (1u << 30) - 1024);
               },
               kRecoSlcio, "in.slcio: record 0 (LCRunHeader) at byte 0",
               "record body of 1073740800 bytes (uncompressed) exceeds the 64 MiB"});
  c.push_back({"SeparationNtracks1e8",
               Features("7,1,pi-,10,100,60,30,10,0,0,0,0,100000000,5"), kSeparation,
               "in.csv:3", "column 'ntracks': more than 16581375"});
  c.push_back({"H5EventChunks8MiB",
               H5([](hid_t f) { hostile::Rechunk(f, "/events/first_hit", 1u << 20); }), kRecoH5,
               "in.h5: dataset /events/first_hit", "chunks of 1048576 entries (8388608 bytes)"});
  c.push_back({"H5SegmentChunks8MiB",
               H5([](hid_t f) { hostile::Rechunk(f, "/hits/segment", 1u << 21); }), kRecoH5,
               "in.h5: dataset /hits/segment", "chunks of 2097152 entries (8388608 bytes)"});
  c.push_back({"SlcioEventOver64MiB",
               [](const fs::path& d) {
                 hostile::WriteZeroRecord(d / "in.slcio", "LCEvent", (64u << 20) + 4);
               },
               kRecoSlcio, "in.slcio: record 0 (LCEvent) at byte 0", "exceeds the 64 MiB"});
  c.push_back({"FeaturesTracksExceedHits", Features("7,1,pi-,10,100,60,30,10,0,0,0,0,200,5"),
               kSeparation, "in.csv:3", "ntracks = 200 exceeds nhit = 100"});
  c.push_back({"FeaturesHitsBeyondGeometry",
               Features("7,1,pi-,10,16581376,16581376,0,0,0,0,0,0,1,5"), kCalibrate,
               "in.csv:3", "column 'nhit': more than 16581375"});
  c.push_back({"FeaturesShowerStartBeyondLayers",
               Features("7,1,pi-,10,100,60,30,10,0,0,0,0,1,255"), kCalibrate, "in.csv:3",
               "column 'shower_start': must be -1 or a layer below 255"});
  // Plausible for the reader (tracks <= hits), too many for the histogram: the file, the
  // data row, the run and the event are named.
  c.push_back({"SeparationTracksOverHistogram",
               Features("7,1,pi-,10,5000,5000,0,0,0,0,0,0,2000,5"), kSeparation,
               "in.csv: data row 2: event 1 of run 7", "has 2000 HT tracks, outside 0 … 1000"});
}

// Class 8: every message is one printable line of bounded length that names the file and the
// place (checked for every case by ExpectFailsCleanly), whatever bytes the input quotes.
void AddClass8(std::vector<BadCase>& c) {
  const std::string nul("thres\0hold", 10);
  c.push_back({"HitsHeaderNul", Text("in.csv", "# run=1\nevent,i,j,k," + nul + "\n0,1,2,3,1\n"),
               kReco, "in.csv:2", "unknown column 'thres\\x00hold'"});
  c.push_back({"HitsHeaderCr", Text("in.csv", "# run=1\nevent,i,j,k,threshold,x\ry\n"), kReco,
               "in.csv:2", "unknown column 'x\\ry'"});
  c.push_back({"HitsHeader60KB",
               Text("in.csv", "# run=1\nevent,i,j,k,threshold," + std::string(60000, 'x') + "\n"),
               kReco, "in.csv:2", "unknown column 'xxxxxxxx"});
  c.push_back({"HitsFieldEscapeSequence", Text("in.csv", Hits("0,1,2,\x1b[2J,1\n")), kReco,
               "in.csv:3", "column 'k': '\\x1b[2J' is not an integer"});
  c.push_back({"FeaturesFieldInvalidUtf8",
               Features("7,1,pi-,10,1\xff" "0,60,30,10,0,0,0,0,1,5"), kCalibrate, "in.csv:3",
               "(got '1\\xff0')"});
  c.push_back({"HitsCommentsOnly", Text("in.csv", "# run=1\n# note=x\n"), kReco, "in.csv",
               "no header line: its 2 lines are all comments or blank"});
  c.push_back({"FeaturesCommentsOnly", Text("in.csv", "# a\n# b\n# c\n"), kCalibrate, "in.csv",
               "no header line: its 3 lines are all comments or blank"});
  c.push_back({"SlcioNamedPipe",
               [](const fs::path& d) { ASSERT_EQ(mkfifo((d / "in.slcio").c_str(), 0600), 0); },
               kRecoSlcio, "in.slcio", "is a named pipe, not a regular file"});
  c.push_back({"H5NamedPipe",
               [](const fs::path& d) { ASSERT_EQ(mkfifo((d / "in.h5").c_str(), 0600), 0); },
               kRecoH5, "in.h5", "is a named pipe, not a regular file"});
  c.push_back({"InputNameWithNewline", [](const fs::path&) {},
               "reco '--input={d}/no\nsuch.csv' --features={d}/f.csv", "no\\nsuch.csv",
               "cannot open"});
  c.push_back({"FlagValueWithNewline", [](const fs::path&) {},
               "reco --input={d}/in.csv --features={d}/f.csv '--threads=1\n2'", "--threads",
               "bad value '1\\n2' for --threads (int32)"});
  c.push_back({"FlagfileLine60KB", Text("f.flags", std::string(60000, 'x') + "\n"),
               "reco --flagfile={d}/f.flags", "f.flags:1", "expected --name=value, got 'xxx"});
  // Ceres logs "Covariance matrix is near rank deficient ..." through glog before the toolkit
  // reports the failure: only the toolkit's line is printed (Ceres's with --v=1).
  c.push_back({"CeresRankDeficientCovariance",
               [](const fs::path& d) {
                 std::string rows = kFeaturesHeader;
                 for (int e = 10; e <= 50; e += 10) {
                   for (int n = 0; n < 80; ++n) {
                     rows += std::to_string(e) + "," + std::to_string(n) + ",pi-," +
                             std::to_string(e) + ",218,171,38,9,99,82,15,2,3,14\n";
                   }
                 }
                 testing::WriteText(d / "in.csv", rows);
               },
               kCalibrate, "sdhcal calibrate: error:", "the parameter covariance is not computable"});
}

std::vector<BadCase> Cases() {
  std::vector<BadCase> c;
  AddClass5(c);
  AddClass6(c);
  AddClass7(c);
  AddClass8(c);
  return c;
}

class RoundTwoBadInputTest : public ::testing::TestWithParam<BadCase> {};

TEST_P(RoundTwoBadInputTest, FailsCleanlyWithALocatedMessage) { ExpectFailsCleanly(GetParam()); }

INSTANTIATE_TEST_SUITE_P(Matrix, RoundTwoBadInputTest, ::testing::ValuesIn(Cases()),
                         [](const auto& info) { return info.param.name; });

// A library's log lines are hidden, not lost: --v=1 shows Ceres's reason before the error.
TEST(RoundTwoTest, LibraryLogLinesShowWithVerbose) {
  const fs::path d = testing::ScratchDir();
  std::vector<BadCase> all = Cases();
  const auto ceres = std::find_if(all.begin(), all.end(), [](const BadCase& c) {
    return c.name == "CeresRankDeficientCovariance";
  });
  ASSERT_NE(ceres, all.end());
  ceres->setup(d);
  const RunResult quiet = RunSdhcal(Expand(kCalibrate, d));
  const RunResult verbose = RunSdhcal(Expand(kCalibrate, d) + " --v=1");
  EXPECT_EQ(quiet.output.find("rank deficient"), std::string::npos) << quiet.output;
  EXPECT_NE(verbose.output.find("Covariance matrix is near rank deficient"), std::string::npos)
      << verbose.output;
  EXPECT_EQ(verbose.status, 1);
}

// The examples that were silently wrong now round-trip: a newline and a key with '=' from an
// HDF5 file survive CSV (escaped) and come back to HDF5 identically.
TEST(RoundTwoTest, ConvertKeepsNewlinesAndEqualsThroughCsv) {
  const fs::path d = testing::ScratchDir();
  WriteHits(d / "in.h5", SmallEvents(3));
  H5Edit(d / "in.h5", [](hid_t f) {
    hostile::VlenStringAttribute(f, "note", "line1\n# injected=1");
    hostile::FixedStringAttribute(f, "a=b", "c");
  });
  for (const char* step : {"in.h5 --output={d}/a.csv", "a.csv --output={d}/b.h5",
                                  "b.h5 --output={d}/c.csv"}) {
    const RunResult r = RunSdhcal(Expand(std::string("convert --input={d}/") + step, d));
    ASSERT_EQ(r.status, 0) << r.output;
  }
  const std::string csv = testing::ReadText(d / "a.csv");
  EXPECT_NE(csv.find("# note=line1%0A# injected=1\n# a%3Db=c\n"), std::string::npos) << csv;
  EXPECT_EQ(testing::ReadText(d / "c.csv"), csv);
  auto reader = OpenHitReader((d / "b.h5").string(), Geometry{});
  EXPECT_EQ(reader->metadata().Get("note"), "line1\n# injected=1");
  EXPECT_EQ(reader->metadata().Get("a=b"), "c");
  EXPECT_EQ(reader->metadata().Find("injected"), nullptr);
}

// std::bad_alloc under a memory limit: the message names the file being read. The limit is
// stepped up from where the program can start to where the features fit.
TEST(RoundTwoTest, OutOfMemoryNamesTheFile) {
  if (!kMemoryIsTheTools) GTEST_SKIP() << "ulimit -v cannot be combined with AddressSanitizer";
  const fs::path d = testing::ScratchDir();
  {
    std::string rows = kFeaturesHeader;
    for (int e = 0; e < 400000; ++e) {
      rows += "7," + std::to_string(e) + ",pi-,10,100,60,30,10,0,0,0,0,1,5\n";
    }
    testing::WriteText(d / "in.csv", rows);
  }
  int named = 0;
  for (int limit_mib = 40; limit_mib <= 200; limit_mib += 20) {
    RunResult r;
    r.status = testing::RunCommand("bash -c 'ulimit -v " + std::to_string(limit_mib * 1024) +
                                       "; exec " + SDHCAL_BINARY + " " + Expand(kCalibrate, d) +
                                       "'",
                                   &r.output);
    if (r.output.find("error while loading shared libraries") != std::string::npos) continue;
    SCOPED_TRACE(std::to_string(limit_mib) + " MiB: " + r.output);
    EXPECT_LT(r.status, 124);
    EXPECT_EQ(r.output.find("std::bad_alloc"), std::string::npos);
    if (r.output.find("error: out of memory while reading " + (d / "in.csv").string()) !=
        std::string::npos) {
      ++named;
      EXPECT_EQ(r.status, 1);
    }
  }
  EXPECT_GT(named, 0) << "no limit ran out of memory while reading";
  EXPECT_TRUE(!fs::exists(d / "c.json"));
}

}  // namespace
}  // namespace sdhcal::robust
