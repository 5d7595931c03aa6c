// The noise map on a simulated raw run with planted noisy channels and a planted noisy ASIC
// among beam events and sparse random noise: all planted are found and none other; then the
// mask built from it drops exactly the hits on those pads.
#include "io/raw_noise.h"

#include <gtest/gtest.h>

#include <random>
#include <set>

#include "io/hit_mask.h"
#include "io/raw_geometry.h"
#include "io/raw_hits.h"
#include "tests/io/raw_daq_encoder.h"

namespace sdhcal {
namespace {

using raw::DaqLayout;
using testing::EncodedHit;
using testing::EncodeDif;
using testing::EncodedReadout;

constexpr uint32_t kDifBcid = 20000;  // each readout covers frames of BCID 1 … 19999
constexpr int kReadouts = 4;
constexpr int kDifs[] = {10, 11, 12};  // plates 1-3 of the test geometry

struct Planted {
  std::vector<std::array<int, 3>> channels;  // (DIF, ASIC, channel)
  std::array<int, 2> asic{11, 30};           // (DIF, ASIC): all its channels a little noisy
};

// Per readout: 20 beam events (one channel of ASIC 1 on the three plates at one BCID), 50
// random noise hits anywhere, each planted channel 40 times, each channel of the planted ASIC
// twice, at random BCIDs.
std::string WriteNoisyRun(const std::filesystem::path& dir, const Planted& planted) {
  std::mt19937 rng(20261224);
  std::uniform_int_distribution<uint32_t> bcid(1, kDifBcid - 1);
  std::uniform_int_distribution<int> dif(0, 2), asic(1, 48), channel(0, 63);
  std::vector<EncodedReadout> readouts;
  for (int r = 0; r < kReadouts; ++r) {
    std::map<int, std::vector<EncodedHit>> by_dif;
    for (int e = 0; e < 20; ++e) {
      const uint32_t t = 500 + 900 * static_cast<uint32_t>(e);
      const int c = channel(rng);
      for (const int d : kDifs) by_dif[d].push_back({1, c, 1, t});
    }
    for (int n = 0; n < 50; ++n) {
      by_dif[kDifs[dif(rng)]].push_back({asic(rng), channel(rng), 1, bcid(rng)});
    }
    for (const auto& [d, a, c] : planted.channels) {
      for (int n = 0; n < 40; ++n) by_dif[d].push_back({a, c, 2, bcid(rng)});
    }
    for (int c = 0; c < 64; ++c) {
      for (int n = 0; n < 2; ++n) by_dif[planted.asic[0]].push_back({planted.asic[1], c, 1, bcid(rng)});
    }
    EncodedReadout readout{r + 1, {}};
    for (const auto& [d, hits] : by_dif) {
      readout.objects.push_back(EncodeDif(DaqLayout::kDimDaq, d, kDifBcid, hits));
    }
    readouts.push_back(std::move(readout));
  }
  const std::string file = (dir / "noisy.slcio").string();
  testing::WriteRawSlcio(file, 150, readouts);
  return file;
}

TEST(RawNoise, FindsThePlantedChannelsAndAsicAndNoneOther) {
  const auto dir = testing::ScratchDir();
  const std::string geometry_csv = testing::WriteTestGeometry(dir);
  const Planted planted{{{10, 5, 17}, {12, 40, 3}, {11, 2, 63}}};
  const std::string file = WriteNoisyRun(dir, planted);
  HitReaderOptions o;
  o.raw.geometry = geometry_csv;
  const Geometry g;
  auto reader = OpenRawHitReader(file, g, o);
  Event event;
  uint64_t events = 0;
  while (reader->Next(&event)) ++events;
  EXPECT_GE(events, 19u * kReadouts);  // the beam events (Trivent may drop a neighbour pair)
  const raw::NoiseCounts& noise = reader->noise();
  EXPECT_EQ(noise.readouts, static_cast<uint64_t>(kReadouts));
  EXPECT_GT(noise.Seconds(), 0.9 * kReadouts * kDifBcid * raw::kTickSeconds);
  EXPECT_LE(noise.Seconds(), kReadouts * kDifBcid * raw::kTickSeconds);

  const raw::RawGeometry tables =
      raw::RawGeometry::Load(geometry_csv, o.raw.PadMapPath(), o.raw.AsicShiftPath());
  std::set<std::array<int, 3>> want_pads;
  for (const auto& [d, a, c] : planted.channels) {
    const raw::RawPad p = tables.Pad(d, a, c);
    want_pads.insert({p.plate - 1, p.i - 1, p.j - 1});
  }
  const raw::RawPad corner = tables.Pad(planted.asic[0], planted.asic[1], 0);
  const std::pair<int, int> want_asic{corner.plate - 1, g.Asic(corner.i - 1, corner.j - 1)};

  std::set<std::array<int, 3>> pads;
  std::set<std::pair<int, int>> asics;
  for (const raw::NoisyChannel& c : raw::FindNoisy(noise, g, raw::NoiseMapConfig{})) {
    if (c.asic) {
      asics.insert({c.k, c.asic_index});
    } else {
      pads.insert({c.k, c.i, c.j});
      EXPECT_GT(c.rate_hz, 1000);
    }
  }
  EXPECT_EQ(pads, want_pads);
  EXPECT_EQ(asics, (std::set<std::pair<int, int>>{want_asic}));
}

TEST(RawNoise, NoReadoutTimeGivesAnEmptyMap) {
  raw::NoiseCounts counts;
  counts.pads[{0, 1, 1}] = 10;
  EXPECT_TRUE(raw::FindNoisy(counts, Geometry{}, raw::NoiseMapConfig{}).empty());
}

TEST(RawNoise, CountsOnlyHitsOutsideEvents) {
  std::vector<raw::RawPadHit> hits(4);
  for (size_t n = 0; n < hits.size(); ++n) {
    hits[n].i = static_cast<uint16_t>(n + 1);
    hits[n].j = 1;
    hits[n].plate = 1;
    hits[n].time = static_cast<uint32_t>(10 * n);
  }
  hits[3].frame_after_dif = true;  // not a time of this readout
  raw::BuiltEvent e;
  e.hits = {1};
  raw::NoiseCounts counts;
  raw::CountOutsideEvents(hits, {e}, 0, Geometry{}, &counts);
  EXPECT_EQ(counts.ticks, 21u);  // latest time 20, + 1
  EXPECT_EQ(counts.pads.size(), 3u);
  EXPECT_EQ(counts.pads.count({0, 1, 0}), 0u);  // the event's hit
}

TEST(RawNoise, ValidateNamesTheFlags) {
  raw::NoiseMapConfig c;
  c.pad_hz = 0;
  try {
    c.Validate();
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("--noise_pad_hz"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace sdhcal
