// The raw DAQ reader: the three SPS files of ../shared/data/raw-daq/ (counts known from the
// issue for run 728753), synthetic files with known pads, and every corruption kind through
// the file with its one-line message, refused or skipped and counted.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <optional>
#include <set>

#include "io/hit_io.h"
#include "io/input_error.h"
#include "io/raw_hits.h"
#include "tests/io/raw_daq_encoder.h"

namespace sdhcal {
namespace {

using raw::DaqLayout;
using testing::EncodeDif;
using testing::EncodedReadout;

const std::string kRawDir = std::string(SDHCAL_SHARED_DATA) + "/raw-daq/";

struct FileCounts {
  RawCounts counts;
  uint64_t events = 0;
  DaqLayout layout{};
};

FileCounts ReadAll(const std::string& path, HitReaderOptions options,
                   const Geometry& geometry = Geometry{}) {
  const std::unique_ptr<RawHitReader> reader = OpenRawHitReader(path, geometry, options);
  Event event;
  FileCounts f;
  uint64_t previous = 0;
  while (reader->Next(&event)) {
    if (f.events > 0) {
      EXPECT_GT(event.event, previous);
    }
    previous = event.event;
    ++f.events;
  }
  f.counts = reader->counts();
  f.layout = reader->layout();
  return f;
}

HitReaderOptions RawOptionsFor(const std::string& geometry) {
  HitReaderOptions o;
  o.raw.geometry = geometry;
  o.out_of_geometry = OutOfGeometry::kDrop;
  return o;
}

// The message of the InputError that reading all of `path` throws ("" and a failure if none).
std::string ReadError(const std::string& path, const HitReaderOptions& options) {
  try {
    ReadAll(path, options);
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << path << " read without error";
  return "";
}

TEST(RawHitReader, Run728753HasTheIssuesCounts) {
  const FileCounts f = ReadAll(kRawDir + "SPS_2015_CMS_DHCAL_728753_I0_0_4readouts.slcio",
                               RawOptionsFor(kRawDir + "dif_geometry_2015-06-period1.csv"));
  EXPECT_EQ(f.layout, DaqLayout::kDimDaq);
  EXPECT_EQ(f.counts.readouts, 4u);
  EXPECT_EQ(f.counts.dif_buffers, 28u);
  EXPECT_EQ(f.counts.frames, 7534u);
  EXPECT_EQ(f.counts.hits, 11357u);
  EXPECT_EQ(f.counts.corrupt_buffers, 0u);
  // DIF 3, the scintillator, in each readout.
  EXPECT_EQ(f.counts.unmapped_buffers, 4u);
  EXPECT_TRUE(f.counts.unmapped_difs.test(3));
  EXPECT_EQ(f.counts.unmapped_difs.count(), 1u);
  EXPECT_GT(f.events, 0u);
  EXPECT_EQ(f.events, f.counts.events);
}

// Issue 33's figures: Trivent's rules give 184 events of 2744 hits (one per frame, as
// Trivent writes them; 2720 once the 24 pads that fired twice in an event are merged), the
// peak builder its 196 events of 2855 hits (after merging), as before.
TEST(RawHitReader, Run728753BothBuilders) {
  HitReaderOptions o = RawOptionsFor(kRawDir + "dif_geometry_2015-06-period1.csv");
  const std::string path = kRawDir + "SPS_2015_CMS_DHCAL_728753_I0_0_4readouts.slcio";
  ASSERT_EQ(o.raw.builder, RawBuilder::kTrivent);  // the default
  FileCounts f = ReadAll(path, o);
  EXPECT_EQ(f.counts.events, 184u);
  EXPECT_EQ(f.counts.built_hits, 2744u);
  EXPECT_EQ(f.counts.hits_in_events, 2720u);
  EXPECT_EQ(f.counts.duplicate_pads, 24u);
  o.raw.builder = RawBuilder::kPeak;
  f = ReadAll(path, o);
  EXPECT_EQ(f.counts.events, 196u);
  EXPECT_EQ(f.counts.hits_in_events, 2855u);
  EXPECT_EQ(f.counts.built_hits, 2879u);
}

// Every DIF buffer of the three files passes its CRC (the reader checks each one and would
// refuse the file): 28 + 152 + 447 buffers.
TEST(RawHitReader, EveryBufferOfTheThreeFilesPassesItsCrc) {
  HitReaderOptions o = RawOptionsFor(kRawDir + "dif_geometry_2015-06-period1.csv");
  EXPECT_EQ(ReadAll(kRawDir + "SPS_2015_CMS_DHCAL_728753_I0_0_4readouts.slcio", o)
                .counts.dif_buffers,
            28u);
  o = RawOptionsFor(kRawDir + "dif_geometry_2014-12.csv");
  EXPECT_EQ(ReadAll(kRawDir + "SPS_Dec2014_DHCAL_726353_I0_0_1event.slcio", o).counts.dif_buffers,
            152u);
  o = RawOptionsFor(kRawDir + "dif_geometry_2012-08.csv");
  o.raw.builder = RawBuilder::kPeak;  // Trivent builds no event from this run
  const FileCounts f = ReadAll(kRawDir + "SPS_May2012_DHCAL_714402_I0_0_3events.slcio", o);
  EXPECT_EQ(f.counts.dif_buffers, 447u);
  EXPECT_EQ(f.counts.corrupt_buffers, 0u);
}

// Counts of the other two files, as the reader first printed them (a Python prototype
// written from the issue's description gave the same readouts, buffers, frames and hits).
TEST(RawHitReader, Run726353AndRun714402Decode) {
  FileCounts f = ReadAll(kRawDir + "SPS_Dec2014_DHCAL_726353_I0_0_1event.slcio",
                         RawOptionsFor(kRawDir + "dif_geometry_2014-12.csv"));
  EXPECT_EQ(f.layout, DaqLayout::kDimDaq);
  EXPECT_EQ(f.counts.readouts, 1u);
  EXPECT_EQ(f.counts.dif_buffers, 152u);
  EXPECT_EQ(f.counts.frames, 41483u);
  EXPECT_EQ(f.counts.hits, 57843u);
  HitReaderOptions o2012 = RawOptionsFor(kRawDir + "dif_geometry_2012-08.csv");
  o2012.raw.require_events = false;  // Trivent builds none: most frames follow the DIF BCID
  f = ReadAll(kRawDir + "SPS_May2012_DHCAL_714402_I0_0_3events.slcio", o2012);
  EXPECT_EQ(f.layout, DaqLayout::kXdaq);
  EXPECT_EQ(f.counts.readouts, 3u);
  EXPECT_EQ(f.counts.dif_buffers, 447u);  // 150 objects a readout, the first holds no DIF
  EXPECT_EQ(f.counts.frames, 13566u);
  EXPECT_EQ(f.counts.hits, 40462u);
}

TEST(RawHitReader, WithoutRawGeometryARawFileNamesTheFlag) {
  const std::string path = kRawDir + "SPS_2015_CMS_DHCAL_728753_I0_0_4readouts.slcio";
  try {
    auto reader = OpenHitReader(path, Geometry{});
    Event event;
    reader->Next(&event);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--raw_geometry="), std::string::npos) << e.what();
  }
}

// The synthetic readouts hold one time bin, which Trivent leaves out of its own event (the
// earliest bin, TriventBuilder.EarliestBinIsLeftOut): the decoding tests build with peak.
constexpr RawBuilder kSyntheticBuilder = RawBuilder::kPeak;

// A synthetic run 150: readout 4 with DIFs 10, 11, 12 (plates 1-3) firing together at tick
// 1000 (BCID 4000, DIF BCID 5000) and the scintillator DIF 3.
struct Synthetic {
  std::filesystem::path dir;
  std::string geometry, file;
};

Synthetic WriteSynthetic(const std::vector<std::vector<uint8_t>>& objects, int run = 150) {
  Synthetic s;
  s.dir = testing::ScratchDir();
  s.geometry = testing::WriteTestGeometry(s.dir);
  s.file = (s.dir / "run.slcio").string();
  testing::WriteRawSlcio(s.file, run, {EncodedReadout{4, objects}});
  return s;
}

std::vector<std::vector<uint8_t>> GoodObjects() {
  std::vector<std::vector<uint8_t>> o;
  // ASIC 1, channel 0: map (1, 1), shift (0, 0) -> I = 2, J = 31. ASIC 8, channel 17: map
  // (0, 0), shift (8, 0) -> I = 9, J = 32.
  o.push_back(EncodeDif(DaqLayout::kDimDaq, 10, 5000, {{1, 0, 1, 4000}, {8, 17, 3, 4000}}));
  o.push_back(EncodeDif(DaqLayout::kDimDaq, 11, 5000, {{1, 0, 2, 4000}}));
  o.push_back(EncodeDif(DaqLayout::kDimDaq, 12, 5000, {{1, 0, 3, 4000}}));
  o.push_back(EncodeDif(DaqLayout::kDimDaq, 3, 5000, {{1, 5, 1, 4000}}));
  return o;
}

TEST(RawHitReader, SyntheticHitsLandOnTheTablesPads) {
  const Synthetic s = WriteSynthetic(GoodObjects());
  HitReaderOptions o;
  o.raw.geometry = s.geometry;
  o.raw.builder = kSyntheticBuilder;
  auto reader = OpenRawHitReader(s.file, Geometry{}, o);
  EXPECT_EQ(reader->metadata().Get("run"), "150");
  Event event;
  ASSERT_TRUE(reader->Next(&event));
  EXPECT_EQ(event.run, 150);
  EXPECT_EQ(event.event, 4 * kRawEventsPerReadout + 1000);
  const std::vector<Hit> expected = {
      {1, 30, 0, 1, -1}, {8, 31, 0, 3, -1}, {1, 30, 1, 2, -1}, {1, 30, 2, 3, -1}};
  EXPECT_EQ(event.hits, expected);
  // The event time: (absolute BCID 2^24 + 5000 − the peak's 1000 ticks) × 200 ns.
  EXPECT_TRUE(reader->has_time());
  EXPECT_EQ(event.time_ns, std::optional<int64_t>(((int64_t{1} << 24) + 4000) * kRawTickNs));
  EXPECT_FALSE(reader->Next(&event));
  const RawCounts& c = reader->counts();
  EXPECT_EQ(c.dif_buffers, 4u);
  EXPECT_EQ(c.frames, 5u);
  EXPECT_EQ(c.hits, 5u);
  EXPECT_EQ(c.unmapped_buffers, 1u);
  EXPECT_EQ(c.unmapped_hits, 1u);
  EXPECT_EQ(c.events, 1u);
  EXPECT_EQ(c.hits_in_events, 4u);
  EXPECT_EQ(c.hits_by_threshold, (std::array<uint64_t, 3>{2, 1, 2}));
}

TEST(RawHitReader, EventTimesOfRun728753) {
  // Within a readout an event's time is its readout's less its peak's ticks (events come
  // latest first, docs/FORMAT.md "Event time"); the 4 readouts follow each other within 0.2 s.
  HitReaderOptions o = RawOptionsFor(kRawDir + "dif_geometry_2015-06-period1.csv");
  auto reader = OpenRawHitReader(kRawDir + "SPS_2015_CMS_DHCAL_728753_I0_0_4readouts.slcio",
                                 Geometry{}, o);
  Event e;
  ASSERT_TRUE(reader->Next(&e));
  ASSERT_TRUE(e.time_ns.has_value());
  const int64_t first = *e.time_ns;
  int64_t lo = first, hi = first;
  uint64_t previous = e.event;
  int64_t previous_time = first;
  while (reader->Next(&e)) {
    ASSERT_TRUE(e.time_ns.has_value());
    if (e.event / kRawEventsPerReadout == previous / kRawEventsPerReadout) {
      EXPECT_EQ(previous_time - *e.time_ns,
                static_cast<int64_t>(e.event - previous) * kRawTickNs);
    }
    lo = std::min(lo, *e.time_ns);
    hi = std::max(hi, *e.time_ns);
    previous = e.event;
    previous_time = *e.time_ns;
  }
  EXPECT_EQ(reader->counts().events, 184u);  // Trivent's events (the default builder)
  EXPECT_LT(hi - lo, 200000000);  // 0.2 s
  EXPECT_GT(hi - lo, 100000000);  // 0.1 s: four readouts, not one
}

TEST(RawHitReader, LayerOffsetMovesPlates) {
  const Synthetic s = WriteSynthetic(GoodObjects());
  HitReaderOptions o;
  o.raw.geometry = s.geometry;
  o.raw.builder = kSyntheticBuilder;
  o.raw.layer_offset = 10;
  auto reader = OpenRawHitReader(s.file, Geometry{}, o);
  Event event;
  ASSERT_TRUE(reader->Next(&event));
  std::set<int> layers;
  for (const Hit& h : event.hits) layers.insert(h.k);
  EXPECT_EQ(layers, (std::set<int>{10, 11, 12}));
}

TEST(RawHitReader, RunOutsideTheTableIsRefusedUnlessAllowed) {
  const Synthetic s = WriteSynthetic(GoodObjects(), 99);
  HitReaderOptions o;
  o.raw.geometry = s.geometry;
  o.raw.builder = kSyntheticBuilder;
  EXPECT_EQ(ReadError(s.file, o), s.file + ": run 99 is outside the runs 100-200 of " + s.geometry +
                                      " (--raw_check_run=false reads it with this table "
                                      "anyway)");
  o.raw.check_run = false;
  EXPECT_EQ(ReadAll(s.file, o).events, 1u);
}

TEST(RawHitReader, PadsOutsideTheGeometryFollowThePolicy) {
  std::vector<std::vector<uint8_t>> objects = GoodObjects();
  // DIF 13 sits at dif_x = 90: ASIC 48 (shift_i 88) puts its pads at I > 96.
  objects.push_back(EncodeDif(DaqLayout::kDimDaq, 13, 5000, {{48, 0, 1, 4000}}));
  const Synthetic s = WriteSynthetic(objects);
  HitReaderOptions o;
  o.raw.geometry = s.geometry;
  o.raw.builder = kSyntheticBuilder;
  EXPECT_EQ(ReadError(s.file, o),
            s.file +
                ": readout 0, DIF 13, byte 49: pad (i=179, j=30, k=3) is outside the "
                "geometry (0-based; I=180, J=31, plate 4 with --raw_layer_offset=0) "
                "(--out_of_geometry=drop skips and counts such hits)");
  o.out_of_geometry = OutOfGeometry::kDrop;
  auto reader = OpenRawHitReader(s.file, Geometry{}, o);
  Event event;
  ASSERT_TRUE(reader->Next(&event));
  EXPECT_EQ(event.hits.size(), 4u);
  EXPECT_EQ(reader->dropped_out_of_geometry(), 1u);
}

// Each corruption of DIF 11 (object 1): the message, then skipped and counted.
void ExpectCorrupt(std::vector<uint8_t> bad, const std::string& where_and_why) {
  std::vector<std::vector<uint8_t>> objects = GoodObjects();
  objects[1] = std::move(bad);
  const Synthetic s = WriteSynthetic(objects);
  HitReaderOptions o;
  o.raw.geometry = s.geometry;
  o.raw.builder = kSyntheticBuilder;
  EXPECT_EQ(ReadError(s.file, o), s.file + ": " + where_and_why);
  o.raw.skip_corrupt_dif = true;
  // Without DIF 11 the hits of DIFs 10 and 12 span 2 plates: below the layer cut, and a run
  // left with no event is an error naming the skipped buffer.
  EXPECT_EQ(ReadError(s.file, o),
            s.file + ": no event built from its 1 readouts (4 DIF buffers, 1 corrupt and "
                     "skipped, 1 of unmapped DIFs; 3 mapped hits); first corrupt buffer: " +
                s.file + ": " + where_and_why);
  o.raw.require_events = false;
  auto reader = OpenRawHitReader(s.file, Geometry{}, o);
  Event event;
  EXPECT_FALSE(reader->Next(&event));
  EXPECT_EQ(reader->counts().corrupt_buffers, 1u);
  EXPECT_EQ(reader->counts().dif_buffers, 4u);
  EXPECT_EQ(reader->first_corrupt(), s.file + ": " + where_and_why);
}

std::vector<uint8_t> Dif11() { return EncodeDif(DaqLayout::kDimDaq, 11, 5000, {{1, 0, 2, 4000}}); }

TEST(RawHitReader, CorruptStartByte) {
  std::vector<uint8_t> b = Dif11();
  b[24] = 0x00;
  ExpectCorrupt(b,
                "readout 0, DIF 11, byte 24: 0x00 is not a DIF start byte (0xB0, or 0xBB "
                "with temperatures, expected at byte 24 in the dimdaq layout)");
}

TEST(RawHitReader, CorruptTruncatedFrame) {
  std::vector<uint8_t> b = Dif11();
  b.resize(60);
  ExpectCorrupt(b, "readout 0, DIF 11, byte 49: frame of ASIC 1 truncated (11 of 20 bytes)");
}

TEST(RawHitReader, CorruptAsicId) {
  for (const int asic : {0, 49}) {
    std::vector<uint8_t> b = Dif11();
    b[49] = static_cast<uint8_t>(asic);
    ExpectCorrupt(b, "readout 0, DIF 11, byte 49: ASIC id " + std::to_string(asic) +
                         " outside 1-48 (corrupt frame)");
  }
}

TEST(RawHitReader, CorruptMissingTrailer) {
  std::vector<uint8_t> b = Dif11();
  ASSERT_EQ(b[70], raw::kDifEnd);
  b.resize(72);  // the trailer and CRC zeroed, padded to words
  b[70] = b[71] = 0x00;
  ExpectCorrupt(b,
                "readout 0, DIF 11, byte 70: 0x00 where an ASIC block (0xB4) or the trailer "
                "(0xA0) was expected");
}

std::string Hex4(unsigned v) {
  char hex[8];
  std::snprintf(hex, sizeof hex, "%04X", v & 0xFFFF);
  return hex;
}

TEST(RawHitReader, CorruptCrc) {
  std::vector<uint8_t> b = Dif11();
  b[60] ^= 0x01;  // one data bit of the frame: the structure is intact, the CRC is not
  const unsigned stored = b[71] << 8 | b[72];
  ExpectCorrupt(b, "readout 0, DIF 11, byte 71: CRC 0x" + Hex4(stored) + " after the trailer, 0x" +
                       Hex4(raw::DifCrc(b.data() + 24, 47)) +
                       " computed over bytes 24-70: the buffer is corrupt");
}

TEST(RawHitReader, CrcIsCrc16Ccitt) {
  const std::string check = "123456789";
  EXPECT_EQ(raw::DifCrc(reinterpret_cast<const uint8_t*>(check.data()), check.size()), 0x29B1);
  EXPECT_EQ(raw::DifCrc(nullptr, 0), 0xFFFF);
}

// Issue 33: a corrupt first buffer switched the layout to XDAQ and every buffer was then
// skipped. The layout is voted over the readout's buffers; the corrupt one alone is skipped.
TEST(RawHitReader, CorruptFirstBufferKeepsTheLayout) {
  std::vector<std::vector<uint8_t>> objects = GoodObjects();
  objects[0][24] = 0x00;  // DIF 10's start byte
  objects.push_back(EncodeDif(DaqLayout::kDimDaq, 13, 5000, {{1, 0, 1, 4000}}));  // plate 4
  const Synthetic s = WriteSynthetic(objects);
  HitReaderOptions o;
  o.raw.geometry = s.geometry;
  o.raw.builder = kSyntheticBuilder;
  o.raw.skip_corrupt_dif = true;
  const FileCounts f = ReadAll(s.file, o);
  EXPECT_EQ(f.layout, DaqLayout::kDimDaq);
  EXPECT_EQ(f.counts.corrupt_buffers, 1u);
  EXPECT_EQ(f.events, 1u);  // DIFs 11, 12, 13: three plates
}

// Trivent bins and counts the hits of every DIF of its geometry but the scintillators: a
// Cherenkov DIF's plate makes the third plate of an event whose pads lie on two layers. The
// peak builder sees pads only.
TEST(RawHitReader, TriventCountsACherenkovDifAsAPlate) {
  const Synthetic s = WriteSynthetic(
      {EncodeDif(DaqLayout::kDimDaq, 10, 5000, {{1, 0, 1, 4000}, {2, 0, 1, 4900}}),
       EncodeDif(DaqLayout::kDimDaq, 11, 5000, {{1, 0, 1, 4000}}),
       EncodeDif(DaqLayout::kDimDaq, 4, 5000, {{1, 3, 1, 4000}})});
  {
    std::ofstream table(s.geometry, std::ios::app);
    table << "4,8,0,0,tcherenkov\n";
  }
  HitReaderOptions o;
  o.raw.geometry = s.geometry;
  auto reader = OpenRawHitReader(s.file, Geometry{}, o);
  Event event;
  ASSERT_TRUE(reader->Next(&event));
  EXPECT_EQ(event.hits.size(), 2u);  // the pads of plates 1 and 2
  EXPECT_FALSE(reader->Next(&event));
  EXPECT_EQ(reader->counts().built_hits, 3u);  // with the Cherenkov hit, as Trivent writes it
  EXPECT_EQ(reader->counts().unmapped_hits, 1u);
  o.raw.builder = RawBuilder::kPeak;
  o.raw.require_events = false;
  EXPECT_EQ(ReadAll(s.file, o).events, 0u);  // two plates of pads: below the layer cut
}

TEST(RawHitReader, CorruptXdaqStartWithUnknownDif) {
  // An XDAQ file: object 0 is the DAQ's own, object 2 lacks its start byte.
  std::vector<std::vector<uint8_t>> objects(1, std::vector<uint8_t>(224, 0));
  objects.push_back(EncodeDif(DaqLayout::kXdaq, 10, 5000, {{1, 0, 1, 4000}}));
  std::vector<uint8_t> bad = EncodeDif(DaqLayout::kXdaq, 11, 5000, {{1, 0, 1, 4000}});
  bad[94] = 0x01;
  objects.push_back(bad);
  const Synthetic s = WriteSynthetic(objects);
  HitReaderOptions o;
  o.raw.geometry = s.geometry;
  o.raw.builder = kSyntheticBuilder;
  EXPECT_EQ(ReadError(s.file, o),
            s.file +
                ": readout 0, object 2 (DIF unknown), byte 92: 0x00 is not a DIF start "
                "byte (0xB0, or 0xBB with temperatures, expected at bytes 92-94 in the "
                "xdaq layout)");
}

}  // namespace
}  // namespace sdhcal
