// Issue 16, class 5: whatever a hit writer writes, the matching reader reads back
// identically. Every writer (CSV, HDF5, .slcio) against its reader on hostile metadata
// (newline, CR, '=', '#', ',', '%', NUL, non-UTF-8, control bytes, leading spaces, the longest
// key and value, an empty key, duplicate keys, too many entries), and hits no reader accepts.
// Before: a newline in an HDF5 attribute was written raw into the CSV header (a second
// metadata line on reading), a key with '=' came back as another key, and an .slcio segment
// of -5 was accepted, converted, and refused by the CSV reader.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <filesystem>
#include <string>
#include <vector>

#include "io/hit_io.h"
#include "io/input_error.h"
#include "tests/robustness/hostile_files.h"
#include "tests/test_files.h"

namespace sdhcal {
namespace {

namespace fs = std::filesystem;
using testing::ListDir;
using testing::ReadText;
using testing::WriteText;

const Geometry kGeometry;

std::vector<Event> TwoEvents(bool segments) {
  std::vector<Event> events(2);
  for (int e = 0; e < 2; ++e) {
    events[e].run = 7;
    events[e].event = static_cast<uint64_t>(3 * e + 1);
    events[e].hits = {Hit{1, 2, 3, 1, segments ? 0 : -1}, Hit{4, 5, 6, 3, -1}};
  }
  return events;
}

RunMetadata Hostile() {
  RunMetadata m;
  m.Set("run", "7");
  m.Set("newline", "line 1\nline 2\n# injected=1");
  m.Set("cr", "a\rb\r");
  m.Set("crlf at the end", "x\r\n");
  m.Set("key=with=equals", "v=w==");
  m.Set("#hash", "# not a comment #");
  m.Set("comma,key", "a,b,,c,");
  m.Set("non-utf8 \xff\xfe", "\xc3\x28 \x80\xff");
  m.Set("utf8 \xc2\xb5", "\xcf\x80\xe2\x81\xbb \xe2\x86\x92 \xce\xbc\xe2\x81\xba");
  m.Set(" leading space", "  leading and trailing spaces  ");
  m.Set("percent %41", "100%25 %zz % %4");
  m.Set("tab\tkey", "tab\tvalue");
  m.Set("control", "\x01\x1f\x7f\x1b[31m");
  m.Set("empty value", "");
  m.Set(std::string(kMaxMetadataKeyBytes, 'k'), std::string(kMaxMetadataValueBytes, '\n'));
  m.Set("long", std::string(kMaxMetadataValueBytes, 'v'));
  return m;
}

RunMetadata ReadBack(const fs::path& path, std::vector<Event>* events = nullptr) {
  auto reader = OpenHitReader(path.string(), kGeometry);
  Event e;
  while (reader->Next(&e)) {
    if (events) events->push_back(e);
  }
  return reader->metadata();
}

void Write(const fs::path& path, const RunMetadata& m, const std::vector<Event>& events,
           bool segments) {
  auto w = CreateHitWriter(path.string(), m, segments);
  for (const Event& e : events) w->Write(e);
  w->Close();
}

class WriterReaderTest : public ::testing::TestWithParam<std::string> {};

TEST_P(WriterReaderTest, HostileMetadataReadsBackIdentically) {
  const fs::path path = testing::ScratchDir() / ("hits" + GetParam());
  for (const bool segments : {false, true}) {
    Write(path, Hostile(), TwoEvents(segments), segments);
    std::vector<Event> events;
    EXPECT_EQ(ReadBack(path, &events).entries(), Hostile().entries());
    ASSERT_EQ(events.size(), 2u);
    for (size_t e = 0; e < 2; ++e) {
      EXPECT_EQ(events[e].event, TwoEvents(segments)[e].event);
      EXPECT_EQ(events[e].run, 7);
      EXPECT_EQ(events[e].hits, TwoEvents(segments)[e].hits);
    }
  }
}

TEST_P(WriterReaderTest, TheMostEntriesReadBack) {
  const fs::path path = testing::ScratchDir() / ("hits" + GetParam());
  RunMetadata m;
  m.Set("run", "7");
  for (size_t n = 1; n < kMaxMetadataEntries; ++n) m.Set("key" + std::to_string(n), "=\n%");
  Write(path, m, TwoEvents(false), false);
  EXPECT_EQ(ReadBack(path).entries(), m.entries());
}

// Metadata no format can carry, or that a reader would refuse: the writer refuses it and
// leaves no file.
TEST_P(WriterReaderTest, RefusesWhatItsReaderCannotReadBack) {
  const fs::path dir = testing::ScratchDir();
  const fs::path path = dir / ("hits" + GetParam());
  struct Bad {
    const char* what;
    std::string key, value;
  };
  const std::vector<Bad> bad = {
      {"NUL in a value", "note", std::string("a\0b", 3)},
      {"NUL in a key", std::string("no\0te", 5), "x"},
      {"empty key", "", "x"},
      {"key too long", std::string(kMaxMetadataKeyBytes + 1, 'k'), "x"},
      {"value too long", "note", std::string(kMaxMetadataValueBytes + 1, 'v')},
      {"run not an integer", "run", "12abc"},
      {"run beyond 64 bits", "run", "18446744073709551615"},
      // Readers skip the provenance keys (core/provenance.h); found by the fuzzer
      // metadata_round_trip_fuzz (a key "sdhcal_..." written, then lost on reading).
      {"a provenance key", "sdhcal_note", "x"},
      {"a provenance key, empty value", "sdhcal_", ""},
  };
  for (const Bad& b : bad) {
    SCOPED_TRACE(b.what);
    RunMetadata m;
    m.Set(b.key, b.value);
    try {
      CreateHitWriter(path.string(), m, false);
      ADD_FAILURE() << "accepted";
    } catch (const OutputError& e) {
      EXPECT_NE(std::string(e.what()).find(path.string() + ": metadata: "), std::string::npos)
          << e.what();
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << "not one line";
    }
    EXPECT_TRUE(ListDir(dir).empty());
  }
  RunMetadata many;
  for (size_t n = 0; n <= kMaxMetadataEntries; ++n) many.Set("k" + std::to_string(n), "");
  EXPECT_THROW(CreateHitWriter(path.string(), many, false), OutputError);
  EXPECT_TRUE(ListDir(dir).empty());
}

// Hits that the readers refuse are refused by every writer, naming the event.
TEST_P(WriterReaderTest, RefusesEventsItsReaderWouldRefuse) {
  const fs::path dir = testing::ScratchDir();
  const fs::path path = dir / ("hits" + GetParam());
  RunMetadata m;
  m.Set("run", "7");
  struct Bad {
    const char* what;
    Event event;
    const char* message;
  };
  const auto event = [](uint64_t number, std::vector<Hit> hits, int64_t run = 7) {
    Event e;
    e.run = run;
    e.event = number;
    e.hits = std::move(hits);
    return e;
  };
  const std::vector<Bad> bad = {
      {"segment -5", event(5, {Hit{1, 2, 3, 1, -5}}), "segment -5 is not -1"},
      {"threshold 0", event(5, {Hit{1, 2, 3, 0, -1}}), "threshold 0 is outside 1 … 3"},
      {"threshold 4", event(5, {Hit{1, 2, 3, 4, -1}}), "threshold 4 is outside 1 … 3"},
      {"a pad twice", event(5, {Hit{1, 2, 3, 1, -1}, Hit{1, 2, 3, 2, -1}}), "appears twice"},
      {"event 2^64 - 1", event(~0ull, {}), "event 18446744073709551615 is outside 0 … "},
      {"event 2^63", event(1ull << 63, {}), "is outside 0 … 9223372036854775807"},
      {"event number repeated", event(1, {}), "comes after event 1"},
  };
  for (const Bad& b : bad) {
    SCOPED_TRACE(b.what);
    auto w = CreateHitWriter(path.string(), m, true);
    w->Write(event(1, {Hit{1, 2, 3, 1, -1}}));
    try {
      w->Write(b.event);
      ADD_FAILURE() << "accepted";
    } catch (const OutputError& e) {
      EXPECT_NE(std::string(e.what()).find(b.message), std::string::npos) << e.what();
    }
    w.reset();
    EXPECT_TRUE(ListDir(dir).empty());
  }
}

INSTANTIATE_TEST_SUITE_P(Formats, WriterReaderTest, ::testing::Values(".csv", ".h5", ".slcio"),
                         [](const auto& info) { return info.param.substr(1); });

TEST(MetadataRoundTripTest, CsvToHdf5ToSlcioToCsvIsByteIdentical) {
  const fs::path dir = testing::ScratchDir();
  Write(dir / "a.csv", Hostile(), TwoEvents(true), true);
  std::vector<Event> events;
  Write(dir / "b.h5", ReadBack(dir / "a.csv", &events), events, true);
  events.clear();
  Write(dir / "c.slcio", ReadBack(dir / "b.h5", &events), events, true);
  events.clear();
  Write(dir / "d.csv", ReadBack(dir / "c.slcio", &events), events, true);
  EXPECT_EQ(ReadText(dir / "d.csv"), ReadText(dir / "a.csv"));
}

TEST(MetadataRoundTripTest, CsvHeaderEscapesWhatALineCannotCarry) {
  const fs::path path = testing::ScratchDir() / "a.csv";
  RunMetadata m;
  m.Set("run", "7");
  m.Set("a=b", "line 1\nline 2\r%");
  m.Set(" x", " y");
  Write(path, m, TwoEvents(false), false);
  const std::string head = "# run=7\n# a%3Db=line 1%0Aline 2%0D%25\n# %20x= y\nevent,";
  EXPECT_EQ(ReadText(path).substr(0, head.size()), head);
}

TEST(MetadataRoundTripTest, CsvReaderKeepsAPercentWithoutHexDigits) {
  // Files written before the escaping: a bare '%' reads as it did.
  const fs::path path = testing::ScratchDir() / "a.csv";
  WriteText(path, "# efficiency=96%\n# odd=%zz%4\nevent,i,j,k,threshold\n0,1,2,3,1\n");
  EXPECT_EQ(ReadBack(path).Get("efficiency"), "96%");
  EXPECT_EQ(ReadBack(path).Get("odd"), "%zz%4");
}

// A file that holds what a reader refuses: an error naming the file and the place.
void ExpectRefused(const fs::path& path, const std::string& where, const std::string& what) {
  try {
    ReadBack(path);
    ADD_FAILURE() << path << " was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(where), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << "not one line";
  }
}

TEST(MetadataRoundTripTest, CsvReaderRefusesDuplicateEmptyAndOverlongKeys) {
  const fs::path dir = testing::ScratchDir();
  const std::string rows = "event,i,j,k,threshold\n0,1,2,3,1\n";
  WriteText(dir / "dup.csv", "# run=7\n# a=1\n# a=2\n" + rows);
  ExpectRefused(dir / "dup.csv", "dup.csv:3", "key 'a' appears twice");
  WriteText(dir / "empty.csv", "# =1\n" + rows);
  ExpectRefused(dir / "empty.csv", "empty.csv:1", "'# key=value'");
  WriteText(dir / "nul.csv", "# a=x%00y\n" + rows);
  ExpectRefused(dir / "nul.csv", "nul.csv:1", "key 'a': value contains a NUL byte");
  WriteText(dir / "long.csv", "# a=" + std::string(kMaxMetadataValueBytes + 1, 'v') + "\n" + rows);
  ExpectRefused(dir / "long.csv", "long.csv:1", "more than 16384");
  std::string many;
  for (size_t n = 0; n <= kMaxMetadataEntries; ++n) many += "# k" + std::to_string(n) + "=\n";
  WriteText(dir / "many.csv", many + rows);
  ExpectRefused(dir / "many.csv", "many.csv:1025", "more than 1024 metadata entries");
}

TEST(MetadataRoundTripTest, SlcioReaderRefusesDuplicateParametersAndBadSegments) {
  const fs::path dir = testing::ScratchDir();
  const hostile::CraftedEvent one{0, {{1, 2, 3, 1, 0}}};
  hostile::WriteCraftedSlcio(dir / "dup.slcio", {{"run", "7"}, {"a", "1"}, {"a", "2"}}, {one});
  ExpectRefused(dir / "dup.slcio", "dup.slcio: record 0 (LCRunHeader) at byte 0",
                "key 'a' appears twice");
  hostile::WriteCraftedSlcio(dir / "nul.slcio", {{"a", std::string("x\0y", 3)}}, {one});
  ExpectRefused(dir / "nul.slcio", "record 0 (LCRunHeader)", "value contains a NUL byte");
  hostile::WriteCraftedSlcio(dir / "seg.slcio", {{"run", "7"}}, {one, {1, {{1, 2, 3, 1, -5}}}});
  ExpectRefused(dir / "seg.slcio", "seg.slcio: record 4 (LCEvent)", "hit 0: type -5 is not");
  // Without our marker the type word is not a segment, and any value is accepted.
  hostile::WriteCraftedSlcio(dir / "foreign.slcio", {}, {{0, {{1, 2, 3, 1, -5}}}}, false);
  std::vector<Event> events;
  ReadBack(dir / "foreign.slcio", &events);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].hits[0].segment, -1);
}

void EditH5(const fs::path& path, const std::function<void(hid_t)>& edit) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  edit(f);
  H5Fclose(f);
}

TEST(MetadataRoundTripTest, Hdf5AttributesOfOtherToolsAreReadExactlyOrRefused) {
  const fs::path dir = testing::ScratchDir();
  const fs::path path = dir / "in.h5";
  RunMetadata m;
  m.Set("run", "7");
  Write(path, m, TwoEvents(false), false);
  EditH5(path, [](hid_t f) {
    const unsigned long long u = ~0ull;
    const long long s = INT64_MIN;
    const signed char small = -5;
    hostile::ScalarAttribute(f, "u64", H5T_STD_U64LE, H5T_NATIVE_ULLONG, &u);
    hostile::ScalarAttribute(f, "i64", H5T_STD_I64BE, H5T_NATIVE_LLONG, &s);
    hostile::ScalarAttribute(f, "i8", H5T_STD_I8LE, H5T_NATIVE_SCHAR, &small);
    hostile::VlenStringAttribute(f, "vlen", "two\nlines");
    hostile::FixedStringAttribute(f, "fortran", "padded   ", H5T_STR_SPACEPAD);
    hostile::FixedStringAttribute(f, "nullterm", std::string("abc\0\0", 5), H5T_STR_NULLTERM);
  });
  const RunMetadata got = ReadBack(path);
  EXPECT_EQ(got.Get("u64"), "18446744073709551615");  // was 9223372036854775807
  EXPECT_EQ(got.Get("i64"), "-9223372036854775808");
  EXPECT_EQ(got.Get("i8"), "-5");
  EXPECT_EQ(got.Get("vlen"), "two\nlines");
  EXPECT_EQ(got.Get("fortran"), "padded");
  EXPECT_EQ(got.Get("nullterm"), "abc");

  Write(path, m, TwoEvents(false), false);
  EditH5(path, [](hid_t f) {
    hostile::FixedStringAttribute(f, "note", std::string("ab\0cd", 5));
  });
  ExpectRefused(path, "in.h5: attribute /note", "string contains a NUL byte");
  Write(path, m, TwoEvents(false), false);
  EditH5(path, [](hid_t f) {
    const long double v = 1.0L / 3;
    hostile::ScalarAttribute(f, "third", H5T_NATIVE_LDOUBLE, H5T_NATIVE_LDOUBLE, &v);
  });
  ExpectRefused(path, "in.h5: attribute /third", "wider than 64 bits");
  Write(path, m, TwoEvents(false), false);
  EditH5(path, [](hid_t f) {
    hostile::FixedStringAttribute(f, std::string(kMaxMetadataKeyBytes + 1, 'k'), "x");
  });
  ExpectRefused(path, "in.h5: attribute /kkkk", "bytes long, more than 256");
}

}  // namespace
}  // namespace sdhcal
