#include "reco/observables.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

#include "tests/reco/synthetic_events.h"

namespace sdhcal {
namespace {

using testing::AddHit;
using testing::AddTrack;

TEST(Observables, IncomingDirectionFitsTheFirstTenFiredLayers) {
  Geometry g;
  Event e;
  // Layers 2 … 11 follow x = 10 + 0.2 z (pad centres, so the slope is exact only in pads);
  // later layers go elsewhere and must not enter the fit.
  for (int k = 2; k < 12; ++k) AddHit(g, &e, 10 + 2 * (k - 2), 40, k);
  for (int k = 12; k < 30; ++k) AddHit(g, &e, 90, 5, k);
  LayerProfile p;
  BuildLayerProfile(e, nullptr, g, &p);
  const IncomingDirection d = FitIncomingDirection(p, g, 10);
  ASSERT_TRUE(d.ok);
  EXPECT_NEAR(d.dx_dz, 2 * g.pad_pitch_cm / g.layer_pitch_cm, 1e-12);
  EXPECT_NEAR(d.dy_dz, 0.0, 1e-12);
  Event one;
  AddHit(g, &one, 1, 1, 0);
  BuildLayerProfile(one, nullptr, g, &p);
  EXPECT_FALSE(FitIncomingDirection(p, g, 10).ok);
}

// The per-layer sums are the plain per-hit additions in input order, bit for bit, whether the
// hits come layer by layer or go back and forth between layers; hits beyond the last layer
// are left out.
TEST(Observables, LayerProfileIsThePlainSumInInputOrder) {
  Geometry g;
  uint32_t state = 99;
  const auto next = [&state] { return state = state * 1664525u + 1013904223u; };
  for (int trial = 0; trial < 50; ++trial) {
    Event e;
    const int n = static_cast<int>(next() % 300);
    for (int h = 0; h < n; ++h) {
      Hit hit;
      hit.i = static_cast<uint8_t>(next() % g.n_pads_x);
      hit.j = static_cast<uint8_t>(next() % g.n_pads_y);
      // Runs of one layer (as the readers give them) in the first trials, any order later.
      hit.k = static_cast<uint8_t>(trial < 25 ? h * g.n_layers / std::max(1, n)
                                              : next() % (g.n_layers + 2));
      e.hits.push_back(hit);
    }
    std::vector<int> hits(g.n_layers, 0);
    std::vector<double> sx(g.n_layers, 0.0), sy(g.n_layers, 0.0);
    for (const Hit& h : e.hits) {
      if (h.k >= g.n_layers) continue;
      ++hits[h.k];
      sx[h.k] += g.X(h.i);
      sy[h.k] += g.Y(h.j);
    }
    LayerProfile p;
    BuildLayerProfile(e, nullptr, g, &p);
    ASSERT_EQ(p.hits, hits) << "trial " << trial;
    ASSERT_EQ(p.sum_x_cm, sx) << "trial " << trial;
    ASSERT_EQ(p.sum_y_cm, sy) << "trial " << trial;
  }
}

TEST(Observables, ShowerStartIsTheFirstOfThreeBusyLayers) {
  Geometry g;
  Event e;
  AddTrack(g, &e, 30, 30, 0, 0);  // a MIP: 1-2 hits per layer
  LayerProfile p;
  BuildLayerProfile(e, nullptr, g, &p);
  EXPECT_EQ(ShowerStart(p, ObservablesConfig()), -1);
  for (int k : {5, 9, 10, 11, 12}) {
    for (int i = 0; i < 4; ++i) AddHit(g, &e, 60 + i, 60, k);
  }
  BuildLayerProfile(e, nullptr, g, &p);
  EXPECT_EQ(ShowerStart(p, ObservablesConfig()), 9);
}

TEST(Observables, LengthAngleAndIncomingTag) {
  Geometry g;
  Clusters c;
  // Clusters in layers 1 … 21 along x = 20 + z·tan(30°), y = 50.
  const double slope = std::tan(std::numbers::pi / 6);
  for (int k = 1; k <= 21; ++k) {
    Cluster cl;
    cl.layer = k;
    cl.z_cm = g.Z(k);
    cl.x_cm = 20 + slope * cl.z_cm;
    cl.y_cm = 50;
    cl.n_hits = 2;
    cl.size_i = cl.size_j = 1;
    c.clusters.push_back(cl);
  }
  std::vector<int> ids;
  for (int i = 0; i < 21; ++i) ids.push_back(i);
  Track t;
  t.fit = FitTrack(c, ids, g.pad_pitch_cm);
  IncomingDirection beam;  // along z
  beam.ok = true;
  ComputeTrackObservables(c, ids, beam, g, ObservablesConfig(), &t);
  const double dz = 20 * g.layer_pitch_cm;
  EXPECT_EQ(t.first_layer, 1);
  EXPECT_EQ(t.last_layer, 21);
  EXPECT_EQ(t.n_clusters, 21);
  EXPECT_EQ(t.n_hits, 42);
  EXPECT_NEAR(t.length_cm, dz / std::cos(std::numbers::pi / 6), 1e-9);
  EXPECT_NEAR(t.length_lambda, t.length_cm * (2.0 / 2.6131) / 16.77, 1e-12);
  EXPECT_NEAR(t.angle_rad, std::numbers::pi / 6, 1e-9);
  EXPECT_FALSE(t.incoming);  // 30° off the beam
  // The same clusters seen from an incoming hadron at 30°: ψ = 0 and tagged.
  IncomingDirection tilted{slope, 0, true};
  ComputeTrackObservables(c, ids, tilted, g, ObservablesConfig(), &t);
  EXPECT_NEAR(t.angle_rad, 0.0, 1e-7);
  EXPECT_TRUE(t.incoming);
  // Starting in layer 3 is too late for the tag.
  std::vector<int> late(ids.begin() + 2, ids.end());
  ComputeTrackObservables(c, late, tilted, g, ObservablesConfig(), &t);
  EXPECT_EQ(t.first_layer, 3);
  EXPECT_FALSE(t.incoming);
}

TEST(Observables, BeamParallelTrackThroughAllLayersIsAbout5Point6Lambda) {
  Geometry g;
  Clusters c;
  for (int k = 0; k < 48; ++k) {
    Cluster cl;
    cl.layer = k;
    cl.z_cm = g.Z(k);
    cl.x_cm = cl.y_cm = 40;
    cl.size_i = cl.size_j = 1;
    cl.n_hits = 1;
    c.clusters.push_back(cl);
  }
  std::vector<int> ids(48);
  for (int i = 0; i < 48; ++i) ids[i] = i;
  Track t;
  t.fit = FitTrack(c, ids, g.pad_pitch_cm);
  ComputeTrackObservables(c, ids, IncomingDirection(), g, ObservablesConfig(), &t);
  EXPECT_NEAR(t.length_lambda, 47 * g.LayerLambda(), 1e-12);
  EXPECT_NEAR(t.length_lambda, 5.6, 0.01);
}

TEST(Observables, AngleBetweenSlopesIsSymmetricAndFolded) {
  EXPECT_NEAR(AngleBetweenSlopes(0, 0, 1, 0), std::numbers::pi / 4, 1e-12);
  EXPECT_NEAR(AngleBetweenSlopes(1, 0, 0, 0), std::numbers::pi / 4, 1e-12);
  EXPECT_NEAR(AngleBetweenSlopes(1, 0, -1, 0), std::numbers::pi / 2, 1e-12);
}

}  // namespace
}  // namespace sdhcal
