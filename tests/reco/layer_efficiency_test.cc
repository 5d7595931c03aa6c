// The layer efficiency estimator on hand-made tracks with known answers.
#include "reco/layer_efficiency.h"

#include <gtest/gtest.h>

#include "tests/reco/synthetic_events.h"

namespace sdhcal {
namespace {

using sdhcal::testing::AddHit;
using sdhcal::testing::AddTrack;

// Reconstructs `event` and adds it to `map`. The paper's finder: these tests are of the map, on
// whole hand-made tracks (the default finder trims the ends of a track that stops inside the
// detector when its end clusters are large, as AddTrack's 2-pad layers are).
void Add(const Event& event, EfficiencyMap* map) {
  static const RecoConfig config = RecoConfig::Paper();
  RecoScratch scratch;
  EventReco reco;
  ReconstructEvent(event, map->geometry(), config, &scratch, &reco);
  std::vector<int> ids;
  map->AddEvent(reco, &ids);
}

// A beam muon at (x0, y0) cm along z, without its hits in `skip_layer`.
Event Muon(double x0, double y0, int skip_layer = -1, int k0 = 0, int k1 = 47) {
  const Geometry g;
  Event e;
  AddTrack(g, &e, x0, y0, 0.0, 0.0, k0, k1);
  std::erase_if(e.hits, [&](const Hit& h) { return h.k == skip_layer; });
  return e;
}

TEST(LayerEfficiencyTest, MissingLayerIsInefficientOnlyThere) {
  const Geometry g;
  EfficiencyMap map(g, {});
  for (int n = 0; n < 20; ++n) Add(Muon(20.3 + 2.1 * n, 40.7 + 1.3 * n, 20), &map);
  EXPECT_EQ(map.tracks_used(), 20);
  EXPECT_EQ(map.layer(20).tracks, 20);
  EXPECT_EQ(map.layer(20).efficient, 0);
  for (int k = 1; k < 47; ++k) {
    if (k == 20) continue;
    EXPECT_EQ(map.layer(k).tracks, 20) << "layer " << k;
    EXPECT_DOUBLE_EQ(map.layer(k).Efficiency(), 1.0) << "layer " << k;
  }
  // The end layers cannot be interpolated.
  EXPECT_EQ(map.layer(0).tracks, 0);
  EXPECT_EQ(map.layer(47).tracks, 0);
}

TEST(LayerEfficiencyTest, FractionOfMissingHitsIsMeasured) {
  const Geometry g;
  EfficiencyMap map(g, {});
  for (int n = 0; n < 40; ++n) Add(Muon(15.3 + 1.7 * n, 30.2 + 0.9 * n, n % 4 == 0 ? 12 : -1), &map);
  EXPECT_EQ(map.layer(12).tracks, 40);
  EXPECT_DOUBLE_EQ(map.layer(12).Efficiency(), 0.75);
  EXPECT_NEAR(map.layer(12).EfficiencyError(), std::sqrt(0.75 * 0.25 / 40), 1e-12);
}

TEST(LayerEfficiencyTest, MultiplicityIsTheClosestClusterHitCount) {
  const Geometry g;
  EfficiencyMap map(g, {});
  Add(Muon(50.2, 50.2), &map);
  // AddTrack fires 2 pads in layers k % 3 != 0 and 1 pad otherwise.
  EXPECT_DOUBLE_EQ(map.layer(3).Multiplicity(), 1.0);
  EXPECT_DOUBLE_EQ(map.layer(4).Multiplicity(), 2.0);
  EXPECT_DOUBLE_EQ(map.layer(5).Multiplicity(), 2.0);
}

TEST(LayerEfficiencyTest, SearchRadiusIsHonoured) {
  const Geometry g;
  for (int shift : {1, 3}) {  // 1.04 cm is inside 2 cm, 3.12 cm is outside
    EfficiencyMap map(g, {});
    Event e = Muon(40.1, 40.1, 25);
    AddHit(g, &e, 38 + shift, 38, 25);  // the muon crosses pad (38, 38)
    Add(e, &map);
    ASSERT_EQ(map.layer(25).tracks, 1);
    EXPECT_EQ(map.layer(25).efficient, shift == 1 ? 1 : 0) << "shift " << shift;
  }
  EfficiencyConfig wide;
  wide.search_radius_cm = 4.0;
  EfficiencyMap map(g, wide);
  Event e = Muon(40.1, 40.1, 25);
  AddHit(g, &e, 41, 38, 25);
  Add(e, &map);
  EXPECT_EQ(map.layer(25).efficient, 1);
}

TEST(LayerEfficiencyTest, TrackEndingBeforeALayerDoesNotCountThere) {
  const Geometry g;
  EfficiencyConfig plain;
  plain.min_layers_each_side = 1;  // plain interpolation
  EfficiencyMap map(g, plain);
  Add(Muon(30.5, 60.5, -1, 0, 25), &map);
  ASSERT_EQ(map.tracks_used(), 1);
  EXPECT_EQ(map.layer(24).tracks, 1);
  EXPECT_EQ(map.layer(25).tracks, 0);  // its last layer: not strictly inside
  EXPECT_EQ(map.layer(30).tracks, 0);
}

TEST(LayerEfficiencyTest, TrackMustStandOnBothSidesOfTheLayer) {
  const Geometry g;
  EfficiencyMap map(g, {});  // default: 5 layers with clusters on each side
  Add(Muon(30.5, 60.5, -1, 0, 25), &map);
  EXPECT_EQ(map.layer(20).tracks, 1);  // layers 21 … 25 after it
  EXPECT_EQ(map.layer(21).tracks, 0);  // only 4 after it
  EXPECT_EQ(map.layer(1).tracks, 1);   // near the front face, layer 0 is all there is
  EXPECT_EQ(map.layer(5).tracks, 1);
}

TEST(LayerEfficiencyTest, DeadAsicAndDeadLayerAreExcluded) {
  const Geometry g;
  EfficiencyConfig config;
  const int asic = g.Asic(36, 36);  // the ASIC whose centre the muon crosses
  config.dead_asics = {{10, asic}};
  config.dead_layers = {30};
  EfficiencyMap map(g, config);
  Add(Muon(37.5, 37.5, 10), &map);
  EXPECT_EQ(map.layer(10).tracks, 0);
  EXPECT_EQ(map.asic(10, asic).tracks, 0);
  EXPECT_EQ(map.layer(30).tracks, 0);
  EXPECT_EQ(map.layer(11).tracks, 1);
  EXPECT_EQ(map.asic(11, asic).tracks, 1);
  EXPECT_EQ(map.vetoed_dead(), 2);
}

// Issue 34: a beam on the corner where four ASICs meet. Every counted crossing is in the ASIC
// that holds its intercept, so a layer's ASIC counts add up to its own; the crossings on a
// dead ASIC are counted apart, in the layer and in that ASIC.
TEST(LayerEfficiencyTest, EveryCrossingCountsInTheAsicHoldingItsIntercept) {
  const Geometry g;
  const double corner = 4 * g.asic_pads * g.pad_pitch_cm;  // between ASIC columns/rows 3 and 4
  EfficiencyConfig config;
  const int dead = g.Asic(4 * g.asic_pads, 4 * g.asic_pads);  // the ASIC up and right of it
  config.dead_asics = {{10, dead}};
  EfficiencyMap map(g, config);
  const double offsets[4][2] = {{-0.9, -0.8}, {0.7, -0.9}, {-0.8, 0.9}, {0.9, 0.8}};
  for (int n = 0; n < 8; ++n) {
    Add(Muon(corner + offsets[n % 4][0], corner + offsets[n % 4][1], n % 2 ? 20 : -1), &map);
  }
  EXPECT_EQ(map.tracks_used(), 8);
  EXPECT_EQ(map.totals().tracks_found, 8);
  for (int k = 1; k < 47; ++k) {
    int64_t sum = 0, dead_sum = 0;
    int asics_hit = 0;
    for (int a = 0; a < g.AsicsPerLayer(); ++a) {
      sum += map.asic(k, a).tracks;
      dead_sum += map.asic(k, a).dead_crossings;
      asics_hit += map.asic(k, a).tracks > 0;
    }
    EXPECT_EQ(sum, map.layer(k).tracks) << "layer " << k;
    EXPECT_EQ(dead_sum, map.layer(k).dead_crossings) << "layer " << k;
    EXPECT_EQ(sum + dead_sum, 8) << "layer " << k;
    EXPECT_EQ(asics_hit, k == 10 ? 3 : 4) << "layer " << k;
  }
  EXPECT_EQ(map.layer(10).dead_crossings, 2);  // the muons at (+0.9, +0.8) cm
  EXPECT_EQ(map.asic(10, dead).dead_crossings, 2);
  EXPECT_EQ(map.asic(10, dead).tracks, 0);
  EXPECT_EQ(map.vetoed_dead(), 2);
  // Layer 20 lacks the hits of every other muon: 4 of 8 efficient, 2 crossings per ASIC.
  EXPECT_EQ(map.layer(20).efficient, 4);
  for (const auto& o : offsets) {
    const int a = g.Asic(static_cast<int>((corner + o[0]) / g.pad_pitch_cm),
                         static_cast<int>((corner + o[1]) / g.pad_pitch_cm));
    EXPECT_EQ(map.asic(20, a).tracks, 2) << "ASIC " << a;
  }
}

TEST(LayerEfficiencyTest, CellsBelowTheMinimumCountAreMaskedAndLeftOutOfTheMean) {
  const Geometry g;
  EfficiencyConfig config;
  config.min_tracks = 3;
  EfficiencyMap map(g, config);
  // Two muons cross every layer 1 … 46: all masked, so no layer is measured.
  for (int n = 0; n < 2; ++n) Add(Muon(30.3 + 5.1 * n, 40.7), &map);
  EXPECT_TRUE(map.IsMasked(map.layer(20)));
  EXPECT_EQ(Summarize(map).layers, 0);
  EXPECT_TRUE(std::isnan(Summarize(map).mean_efficiency));
  Add(Muon(50.3, 40.7), &map);
  EXPECT_FALSE(map.IsMasked(map.layer(20)));
  EXPECT_EQ(Summarize(map).layers, 46);
  config.min_tracks = 0;
  EXPECT_THROW(config.Validate(g), std::invalid_argument);
}

TEST(LayerEfficiencyTest, BusyLayerIsNotCountedRatherThanInefficient) {
  const Geometry g;
  EfficiencyMap map(g, {});
  Event e = Muon(40.1, 40.1, 18);
  // A dense blob of another particle 3 cm away from the intercept, in the tested layer.
  for (int di = 0; di < 3; ++di)
    for (int dj = 0; dj < 3; ++dj) AddHit(g, &e, 41 + di, 38 + dj, 18, 2);
  Add(e, &map);
  EXPECT_EQ(map.layer(18).tracks, 0);
  EXPECT_EQ(map.vetoed_busy(), 1);
  EXPECT_EQ(map.layer(17).tracks, 1);
}

TEST(LayerEfficiencyTest, SummaryAveragesOverMeasuredLayers) {
  const Geometry g;
  EfficiencyMap map(g, {});
  for (int n = 0; n < 10; ++n) Add(Muon(20.3 + 3.1 * n, 40.7, n < 5 ? 7 : -1), &map);
  const EfficiencySummary s = Summarize(map);
  EXPECT_EQ(s.layers, 46);
  EXPECT_NEAR(s.mean_efficiency, (45 + 0.5) / 46.0, 1e-12);
  EXPECT_GT(s.rms_efficiency, 0.0);
}

}  // namespace
}  // namespace sdhcal
