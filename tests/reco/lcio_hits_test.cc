// .slcio hits: a fixture built byte by byte from the format description (independently of our
// writer), writer -> reader round trips, located errors on corrupt files, and the CLI.
#include <gtest/gtest.h>
#include <zlib.h>

#include <bit>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

#include "reco/io/hit_io.h"
#include "reco/io/input_error.h"
#include "reco/io/lcio_hits.h"
#include "reco/io/lcio_sio.h"
#include "reco/io/lcio_walk.h"
#if __has_include("sim/simulator.h")
#include "sim/simulator.h"
#define SDHCAL_HAVE_SIM 1
#endif

namespace sdhcal {
namespace {

namespace fs = std::filesystem;

std::string TempPath(const std::string& name) {
  return (fs::temp_directory_path() / ("sdhcal_lcio_" + std::to_string(::getpid()) + "_" + name))
      .string();
}

std::string ReadAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}
void WriteAll(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

// ---------------------------------------------------------------- hand-built fixture
// Plain big-endian byte pushing, written from docs/FORMAT.md and the LCIO sources, without
// any of reco/io's SIO code.
struct Bytes {
  std::string b;
  void U32(uint32_t v) {
    for (int s = 24; s >= 0; s -= 8) b.push_back(static_cast<char>((v >> s) & 0xff));
  }
  void I64(int64_t v) {
    U32(static_cast<uint32_t>(static_cast<uint64_t>(v) >> 32));
    U32(static_cast<uint32_t>(v));
  }
  void F32(float f) { U32(std::bit_cast<uint32_t>(f)); }
  void Pad() {
    while (b.size() % 4) b.push_back('\0');
  }
  void Str(const std::string& s) {
    U32(static_cast<uint32_t>(s.size()));
    b += s;
    Pad();
  }
};

constexpr uint32_t kV2_23 = 2u << 16 | 23u;  // what LCIO 2.23 writes in block headers

std::string Block(const std::string& name, const std::string& data, uint32_t version = kV2_23) {
  Bytes h;
  const uint32_t name_padded = static_cast<uint32_t>((name.size() + 3) / 4 * 4);
  h.U32(16 + name_padded + static_cast<uint32_t>(data.size()));
  h.U32(0xdeadbeef);
  h.U32(version);
  h.Str(name);  // name length + name, padded
  return h.b + data;
}

std::string Record(const std::string& name, const std::string& blocks, bool compress) {
  std::string data = blocks;
  if (compress) {
    uLongf n = compressBound(blocks.size());
    std::string packed(n, '\0');
    EXPECT_EQ(compress2(reinterpret_cast<Bytef*>(packed.data()), &n,
                        reinterpret_cast<const Bytef*>(blocks.data()), blocks.size(), 6),
              Z_OK);
    packed.resize(n);
    data = packed;
  }
  Bytes h;
  const uint32_t name_padded = static_cast<uint32_t>((name.size() + 3) / 4 * 4);
  h.U32(24 + name_padded);
  h.U32(0xabadcafe);
  h.U32(compress ? 1 : 0);
  h.U32(static_cast<uint32_t>(data.size()));
  h.U32(static_cast<uint32_t>(blocks.size()));
  h.U32(static_cast<uint32_t>(name.size()));
  h.b += name;
  h.Pad();
  h.b += data;
  h.Pad();
  return h.b;
}

// Empty LCParameters at v2.23: int, float, double, string counts.
std::string NoParameters() {
  Bytes p;
  for (int n = 0; n < 4; ++n) p.U32(0);
  return p.b;
}

struct FixtureHit {
  uint32_t m, s1, i, j, k1;  // the file's fields: I, J 1-based, K-1 = layer K - 1
  float energy;              // threshold 1, 2, 3
};

// One run of the SDHCAL convention with one event (run 730, event 17): a raw collection
// that we skip, then SDHCAL_HIT (alphabetical order, as LCIO writes), in one compressed
// LCEvent record; the run and event headers uncompressed; then LCIOIndex and two
// LCIORandomAccess records, uncompressed, as LCIO 2.23 ends a file.
std::string BuildFixture(const std::vector<FixtureHit>& hits, int count = -1) {
  std::string file;
  {  // LCRunHeader
    Bytes d;
    d.U32(730);          // run number
    d.Str("SDHCAL_2012");  // detector name
    d.Str("beam test");  // description
    d.U32(0);            // active subdetectors
    d.U32(1);            // int parameters
    d.Str("nLayers");
    d.U32(1);
    d.U32(48);
    d.U32(0);  // float parameters
    d.U32(0);  // double parameters (v > 2.16)
    d.U32(2);  // string parameters
    d.Str("particle");
    d.U32(1);
    d.Str("pi-");
    d.Str("energy_gev");
    d.U32(1);
    d.Str("40");
    file += Record("LCRunHeader", Block("RunHeader", d.b), false);
  }
  const uint32_t header_offset = static_cast<uint32_t>(file.size());
  {  // LCEventHeader
    Bytes d;
    d.U32(730);                                // run
    d.U32(17);                                 // event
    d.I64(1344000000LL * 1000000000LL);        // time stamp, ns
    d.Str("SDHCAL_2012");
    d.U32(2);
    d.Str("DHCALRawHits");
    d.Str("RawCalorimeterHit");
    d.Str("SDHCAL_HIT");
    d.Str("CalorimeterHit");
    d.b += NoParameters();
    file += Record("LCEventHeader", Block("EventHeader", d.b), false);
  }
  {  // LCEvent, compressed
    Bytes raw;  // RawCalorimeterHit: flag 0 -> cellID0, amplitude, time stamp, pointer tag
    raw.U32(0);
    raw.b += NoParameters();
    raw.U32(2);
    for (int n = 0; n < 2; ++n) {
      raw.U32(0x1234 + n);
      raw.U32(7);
      raw.U32(99);
      raw.U32(0xffffffff);
    }
    Bytes cal;
    const uint32_t flag = 1u << 31 | 1u << 27;  // RCHBIT_LONG (position), RCHBIT_TIME
    cal.U32(flag);
    cal.U32(0);  // int parameters
    cal.U32(0);  // float parameters
    cal.U32(0);  // double parameters
    cal.U32(1);  // string parameters
    cal.Str("CellIDEncoding");
    cal.U32(1);
    cal.Str("M:3,S-1:3,I:9,J:9,K-1:6");
    cal.U32(count >= 0 ? static_cast<uint32_t>(count) : static_cast<uint32_t>(hits.size()));
    for (const FixtureHit& h : hits) {
      cal.U32(h.m | h.s1 << 3 | h.i << 6 | h.j << 15 | h.k1 << 24);  // cellID0
      cal.F32(h.energy);                                            // energy
      cal.F32(12.5f);                                               // time (bit 27)
      cal.F32(10.4f * h.i);                                         // position x, y, z, mm
      cal.F32(10.4f * h.j);
      cal.F32(26.1f * h.k1);
      cal.U32(0);           // type
      cal.U32(0);           // rawHit pointer (null)
      cal.U32(0xffffffff);  // pointer tag (bit 28 not set)
    }
    file += Record("LCEvent", Block("DHCALRawHits", raw.b) + Block("SDHCAL_HIT", cal.b), true);
  }
  const int64_t index_offset = static_cast<int64_t>(file.size());
  {  // LCIOIndex: one run, short offsets, base = run header position
    Bytes d;
    d.U32(1);   // control: one run
    d.U32(730);
    d.I64(0);   // base offset
    d.U32(2);   // entries: run header (event -1), event 17
    d.U32(0xffffffff);
    d.U32(0);
    d.U32(17);
    d.U32(header_offset);
    file += Record("LCIOIndex", Block("LCIOIndex", d.b), false);
  }
  const int64_t ra_offset = static_cast<int64_t>(file.size());
  for (int r = 0; r < 2; ++r) {  // LCIORandomAccess, then the file record
    Bytes d;
    d.U32(730);
    d.U32(0xffffffff);
    d.U32(730);
    d.U32(17);
    d.U32(1);  // run headers
    d.U32(1);  // events
    d.U32(1);  // in order
    d.I64(r == 0 ? index_offset : 0);
    d.I64(r == 0 ? 0 : ra_offset);
    d.I64(r == 0 ? 0 : ra_offset);
    d.I64(r == 0 ? ra_offset : 0);
    d.U32(0xabcd0000u | 136u);
    const std::string rec = Record("LCIORandomAccess", Block("LCIORandomAccess", d.b), false);
    EXPECT_EQ(rec.size(), 136u);
    file += rec;
  }
  return file;
}

TEST(LcioHitsTest, HandBuiltFixtureDecodesExactly) {
  const std::vector<FixtureHit> hits = {
      {0, 0, 1, 1, 0, 1.0f}, {0, 0, 96, 50, 47, 3.0f}, {5, 2, 48, 96, 10, 2.0f},
      {0, 0, 12, 13, 5, 1.0f}};
  const std::string path = TempPath("fixture.slcio");
  WriteAll(path, BuildFixture(hits));

  const Geometry g;
  auto reader = OpenHitReader(path, g);  // default collection SDHCAL_HIT
  const RunMetadata& meta = reader->metadata();
  ASSERT_EQ(meta.entries().size(), 4u);
  EXPECT_EQ(meta.entries()[0], (std::pair<std::string, std::string>{"run", "730"}));
  EXPECT_EQ(meta.Get("particle"), "pi-");
  EXPECT_EQ(meta.Get("energy_gev"), "40");
  EXPECT_EQ(meta.Get("nLayers"), "48");
  EXPECT_FALSE(reader->has_segment());

  Event ev;
  ASSERT_TRUE(reader->Next(&ev));
  EXPECT_EQ(ev.run, 730);
  EXPECT_EQ(ev.event, 17u);
  const std::vector<Hit> want = {
      {0, 0, 0, 1, -1}, {95, 49, 47, 3, -1}, {47, 95, 10, 2, -1}, {11, 12, 5, 1, -1}};
  EXPECT_EQ(ev.hits, want);
  EXPECT_FALSE(reader->Next(&ev));

  // The walker sees every record, the raw collection's count, and the index records.
  const lcio::FileSummary s = lcio::WalkFile(path);
  EXPECT_EQ(s.records.at("LCIOIndex"), 1);
  EXPECT_EQ(s.records.at("LCIORandomAccess"), 2);
  EXPECT_EQ(s.record_options.at(0), 5);
  EXPECT_EQ(s.record_options.at(1), 1);
  ASSERT_EQ(s.events.size(), 1u);
  ASSERT_EQ(s.events[0].collections.size(), 2u);
  EXPECT_EQ(s.events[0].collections[0].n_elements, 2u);
  EXPECT_EQ(s.events[0].collections[1].n_elements, 4u);
  fs::remove(path);
}

TEST(LcioHitsTest, FixtureErrorsNameTheProblem) {
  const std::string path = TempPath("fixture_err.slcio");
  const Geometry g;
  auto expect_error = [&](const std::vector<FixtureHit>& hits, const std::string& collection,
                          const std::string& needle, int count = -1) {
    WriteAll(path, BuildFixture(hits, count));
    try {
      HitReaderOptions opt;
      opt.lcio_collection = collection;
      auto reader = OpenHitReader(path, g, opt);
      Event ev;
      while (reader->Next(&ev)) {
      }
      ADD_FAILURE() << "no error for " << needle;
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(path), std::string::npos) << what;
      EXPECT_NE(what.find("record 2 (LCEvent) at byte"), std::string::npos) << what;
      EXPECT_NE(what.find(needle), std::string::npos) << what;
    }
  };
  const FixtureHit ok{0, 0, 5, 5, 5, 1.0f};
  expect_error({ok}, "DHCALRawHits", "is of type RawCalorimeterHit, not CalorimeterHit");
  expect_error({ok}, "HCALHits", "has no collection 'HCALHits'");
  expect_error({ok, {0, 0, 0, 5, 5, 1.0f}}, "SDHCAL_HIT", "hit 1: pad (i=-1");  // I = 0
  expect_error({ok, {0, 0, 97, 5, 5, 1.0f}}, "SDHCAL_HIT", "i=96");
  expect_error({ok, {0, 0, 5, 5, 48, 1.0f}}, "SDHCAL_HIT", "k=48");
  expect_error({ok, {0, 0, 6, 5, 5, 2.5f}}, "SDHCAL_HIT", "energy 2.5 is not a threshold");
  expect_error({ok, ok}, "SDHCAL_HIT", "appears twice in event 17");
  expect_error({ok, {0, 0, 6, 5, 5, 1.0f}}, "SDHCAL_HIT", "36 bytes left after hit 1", 1);
  fs::remove(path);
}

// ---------------------------------------------------------------- round trips

std::vector<Event> SampleEvents(RunMetadata* meta) {
  std::vector<Event> events;
#ifdef SDHCAL_HAVE_SIM
  SimConfig config;
  config.particle = "pi-";
  config.energy_gev = 20;
  config.seed = 7;
  config.run = 730;
  const Simulator sim(config, Geometry{});
  *meta = sim.Metadata();
  SimEvent se;
  for (uint64_t e = 0; e < 25; ++e) {
    sim.Generate(e * 3 + 1, &se);
    se.event.event = e * 3 + 1;
    events.push_back(se.event);
  }
#else
  meta->Set("run", "730");
  meta->Set("particle", "pi-");
  std::mt19937_64 rng(7);
  for (uint64_t e = 0; e < 25; ++e) {
    Event ev;
    ev.run = 730;
    ev.event = e * 3 + 1;
    for (int h = 0; h < 96; ++h) {
      ev.hits.push_back(Hit{static_cast<uint8_t>(h), static_cast<uint8_t>(rng() % 96),
                            static_cast<uint8_t>(rng() % 48),
                            static_cast<uint8_t>(1 + rng() % 3),
                            static_cast<int32_t>(rng() % 50) - 1});
    }
    events.push_back(ev);
  }
#endif
  return events;
}

TEST(LcioHitsTest, RoundTripIsExact) {
  RunMetadata meta;
  const std::vector<Event> events = SampleEvents(&meta);
  size_t total = 0;
  for (const Event& e : events) total += e.hits.size();
  ASSERT_GT(total, 100u);
  for (bool with_segment : {true, false}) {
    SCOPED_TRACE(with_segment ? "with segment" : "without segment");
    const std::string path = TempPath("roundtrip.slcio");
    auto writer = CreateHitWriter(path, meta, with_segment);
    for (const Event& e : events) writer->Write(e);
    writer->Close();

    auto reader = OpenHitReader(path, Geometry{});
    EXPECT_EQ(reader->metadata(), meta);
    EXPECT_EQ(reader->has_segment(), with_segment);
    Event got;
    for (const Event& want : events) {
      ASSERT_TRUE(reader->Next(&got));
      EXPECT_EQ(got.run, want.run);
      EXPECT_EQ(got.event, want.event);
      ASSERT_EQ(got.hits.size(), want.hits.size());
      for (size_t h = 0; h < want.hits.size(); ++h) {
        Hit w = want.hits[h];
        if (!with_segment) w.segment = -1;
        ASSERT_EQ(got.hits[h], w) << "event " << want.event << " hit " << h;
      }
    }
    EXPECT_FALSE(reader->Next(&got));

    // The layout LCIO expects: header + event record per event, compressed; the index and
    // random-access records uncompressed at the end, the file record exactly 136 bytes.
    const lcio::FileSummary s = lcio::WalkFile(path);
    EXPECT_EQ(s.records.at("LCRunHeader"), 1);
    EXPECT_EQ(s.records.at("LCEventHeader"), static_cast<int>(events.size()));
    EXPECT_EQ(s.records.at("LCEvent"), static_cast<int>(events.size()));
    EXPECT_EQ(s.records.at("LCIOIndex"), 1);
    EXPECT_EQ(s.records.at("LCIORandomAccess"), 2);
    EXPECT_EQ(s.record_options.at(1), 1 + 2 * static_cast<int>(events.size()));
    EXPECT_EQ(s.record_options.at(0), 3);
    const std::string bytes = ReadAll(path);
    ASSERT_GT(bytes.size(), 136u);
    EXPECT_EQ(bytes.substr(bytes.size() - 136 + 4, 4), std::string("\xab\xad\xca\xfe", 4));
    EXPECT_EQ(bytes.substr(bytes.size() - 136 + 24, 16), "LCIORandomAccess");
    fs::remove(path);
  }
}

TEST(LcioHitsTest, WriterRejectsWhatLcioCannotHold) {
  RunMetadata meta;
  meta.Set("run", "1");
  const std::string path = TempPath("reject.slcio");
  auto writer = CreateHitWriter(path, meta, false);
  Event e;
  e.run = 1;
  e.event = 5;
  writer->Write(e);
  e.event = 5;
  EXPECT_THROW(writer->Write(e), OutputError);  // not increasing
  e.event = uint64_t{1} << 31;
  EXPECT_THROW(writer->Write(e), OutputError);  // beyond int32
  writer.reset();                                // not closed: nothing left behind
  EXPECT_FALSE(fs::exists(path));
}

// ---------------------------------------------------------------- corrupt files

struct RecordPos {
  std::string name;
  uint64_t offset;
  size_t index;
};
std::vector<RecordPos> ListRecords(const std::string& path) {
  std::vector<RecordPos> out;
  lcio::SioReader r(path);
  lcio::SioRecord rec;
  while (r.Next(&rec, [](const std::string&) { return false; })) {
    out.push_back({rec.name, rec.file_offset, rec.index});
  }
  return out;
}

TEST(LcioHitsTest, CorruptFilesGiveLocatedErrorsAfterTheGoodEvents) {
  RunMetadata meta;
  const std::vector<Event> events = SampleEvents(&meta);
  const std::string good = TempPath("good.slcio");
  {
    auto writer = CreateHitWriter(good, meta, false);
    for (const Event& e : events) writer->Write(e);
    writer->Close();
  }
  const std::string bytes = ReadAll(good);
  const std::vector<RecordPos> records = ListRecords(good);
  ASSERT_EQ(records.size(), 1 + 2 * events.size() + 3);
  // Event n has its header in record 1 + 2n and its LCEvent in record 2 + 2n.
  const size_t bad_event = 4;
  const RecordPos header = records[1 + 2 * bad_event];
  const RecordPos body = records[2 + 2 * bad_event];
  ASSERT_EQ(header.name, "LCEventHeader");
  ASSERT_EQ(body.name, "LCEvent");

  struct Case {
    std::string label, bytes, needle;
    RecordPos where;
  };
  std::vector<Case> cases;
  // Truncated inside the LCEvent record's data.
  cases.push_back({"truncated", bytes.substr(0, body.offset + 40), "truncated record", body});
  // Truncated inside a record header.
  cases.push_back({"truncated header", bytes.substr(0, body.offset + 10),
                   "truncated record header", body});
  // Bad record marker on the event header.
  {
    std::string b = bytes;
    b[header.offset + 5] ^= 0x40;
    cases.push_back({"bad marker", b, "bad record marker", header});
  }
  // Failed inflate: garbage in the middle of the compressed data.
  {
    std::string b = bytes;
    for (int n = 0; n < 8; ++n) b[body.offset + 40 + n] ^= 0x5a;
    cases.push_back({"inflate", b, "zlib inflate failed", body});
  }
  for (const Case& c : cases) {
    SCOPED_TRACE(c.label);
    const std::string path = TempPath("corrupt.slcio");
    WriteAll(path, c.bytes);
    size_t delivered = 0;
    try {
      auto reader = OpenHitReader(path, Geometry{});
      Event ev;
      while (reader->Next(&ev)) {
        ASSERT_LT(delivered, events.size());
        EXPECT_EQ(ev.event, events[delivered].event);
        EXPECT_EQ(ev.hits.size(), events[delivered].hits.size());
        ++delivered;
      }
      ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
      const std::string what = e.what();
      // The record name is known once its header has been read.
      const bool named = c.label == "truncated" || c.label == "inflate";
      const std::string where = "record " + std::to_string(c.where.index) +
                                (named ? " (" + c.where.name + ")" : "") + " at byte " +
                                std::to_string(c.where.offset);
      EXPECT_NE(what.find(path + ": "), std::string::npos) << what;
      EXPECT_NE(what.find(where), std::string::npos) << what << "\nexpected: " << where;
      EXPECT_NE(what.find(c.needle), std::string::npos) << what;
    }
    EXPECT_EQ(delivered, bad_event) << "the events before the bad record are all delivered";
    fs::remove(path);
  }
  // An empty file and a file that is not SIO.
  const std::string path = TempPath("notsio.slcio");
  WriteAll(path, "");
  EXPECT_THROW(OpenHitReader(path, Geometry{}), InputError);
  WriteAll(path, "event,i,j,k,threshold\n0,1,2,3,1\n");
  try {
    OpenHitReader(path, Geometry{});
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("record 0 at byte 0: bad record marker"),
              std::string::npos)
        << e.what();
  }
  fs::remove(path);
  fs::remove(good);
}

// ---------------------------------------------------------------- the command line

int RunSdhcal(const std::string& args) {
  return std::system((std::string(SDHCAL_BINARY) + " " + args + " >/dev/null 2>&1").c_str());
}

TEST(LcioHitsTest, ConvertGoesBothWaysLosslessly) {
  RunMetadata meta;
  const std::vector<Event> events = SampleEvents(&meta);
  const std::string csv = TempPath("a.csv"), slcio = TempPath("b.slcio"),
                    back = TempPath("c.csv"), h5 = TempPath("d.h5"), slcio2 = TempPath("e.slcio"),
                    back2 = TempPath("f.csv");
  {
    auto writer = CreateHitWriter(csv, meta, true);
    for (const Event& e : events) writer->Write(e);
    writer->Close();
  }
  ASSERT_EQ(RunSdhcal("convert --input=" + csv + " --output=" + slcio), 0);
  ASSERT_EQ(RunSdhcal("convert --input=" + slcio + " --output=" + back), 0);
  EXPECT_EQ(ReadAll(back), ReadAll(csv)) << "csv -> slcio -> csv is byte-identical";
  ASSERT_EQ(RunSdhcal("convert --input=" + slcio + " --output=" + h5), 0);
  ASSERT_EQ(RunSdhcal("convert --input=" + h5 + " --output=" + slcio2), 0);
  ASSERT_EQ(RunSdhcal("convert --input=" + slcio2 + " --output=" + back2), 0);
  EXPECT_EQ(ReadAll(back2), ReadAll(csv)) << "slcio -> h5 -> slcio -> csv is byte-identical";
  EXPECT_EQ(RunSdhcal("convert --input=" + slcio + " --output=" + back + " --lcio_collection=NOPE"), 256);

  // `sdhcal reco` reads .slcio through OpenHitReader (when that command exists).
  if (RunSdhcal("help reco") == 0) {
    const std::string features = TempPath("features.csv");
    EXPECT_EQ(RunSdhcal("reco --input=" + slcio + " --features=" + features), 0);
    EXPECT_TRUE(fs::exists(features));
    const std::string text = ReadAll(features);
    size_t lines = 0;
    for (char ch : text) lines += ch == '\n';
    EXPECT_EQ(lines, events.size() + 1) << "one feature row per event";
    fs::remove(features);
  }
  for (const auto& p : {csv, slcio, back, h5, slcio2, back2}) fs::remove(p);
}

}  // namespace
}  // namespace sdhcal
