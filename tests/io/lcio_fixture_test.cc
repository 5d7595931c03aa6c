// .slcio hits against a fixture built byte by byte from the format description (docs/FORMAT.md
// and the LCIO sources), independently of our writer: exact decoding and located errors.
#include <gtest/gtest.h>
#include <zlib.h>

#include <bit>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "io/hit_io.h"
#include "io/input_error.h"
#include "io/lcio_walk.h"
#include "tests/test_files.h"

namespace sdhcal {
namespace {

namespace fs = std::filesystem;
using sdhcal::testing::WriteText;

std::string TempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          ("sdhcal_lcio_fixture_" + std::to_string(::getpid()) + "_" + name))
      .string();
}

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

TEST(LcioFixtureTest, HandBuiltFixtureDecodesExactly) {
  const std::vector<FixtureHit> hits = {
      {0, 0, 1, 1, 0, 1.0f}, {0, 0, 96, 50, 47, 3.0f}, {5, 2, 48, 96, 10, 2.0f},
      {0, 0, 12, 13, 5, 1.0f}};
  const std::string path = TempPath("fixture.slcio");
  WriteText(path, BuildFixture(hits));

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

TEST(LcioFixtureTest, FixtureErrorsNameTheProblem) {
  const std::string path = TempPath("fixture_err.slcio");
  const Geometry g;
  auto expect_error = [&](const std::vector<FixtureHit>& hits, const std::string& collection,
                          const std::string& needle, int count = -1) {
    WriteText(path, BuildFixture(hits, count));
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

}  // namespace
}  // namespace sdhcal
