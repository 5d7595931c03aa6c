#include "reco/clustering.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cstdint>
#include <numeric>
#include <random>
#include <stdexcept>
#include <string>

#include "reco/reference/clustering.h"
#include "tests/reco/simulated_samples.h"
#include "tests/reco/synthetic_events.h"
#include "tests/simd_levels.h"

namespace sdhcal {
namespace {

using testing::AddHit;

Clusters Build(const Event& e, const Geometry& g = Geometry()) {
  ClusterScratch s;
  Clusters out;
  BuildClusters(e, g, &s, &out);
  return out;
}

TEST(Clustering, CornerAndEdgeNeighboursJoinGapsSeparate) {
  Geometry g;
  Event e;
  AddHit(g, &e, 10, 10, 3);
  AddHit(g, &e, 11, 11, 3);  // corner neighbour of (10,10)
  AddHit(g, &e, 12, 11, 3);  // edge neighbour of (11,11)
  AddHit(g, &e, 14, 11, 3);  // one empty pad away: a new cluster
  AddHit(g, &e, 10, 10, 4);  // same pad, next layer: separate
  const Clusters c = Build(e, g);
  ASSERT_EQ(c.size(), 3);
  EXPECT_EQ(c[0].layer, 3);
  EXPECT_EQ(c[0].n_hits, 3);
  EXPECT_EQ(c[0].size_i, 3);
  EXPECT_EQ(c[0].size_j, 2);
  EXPECT_NEAR(c[0].x_cm, g.X(11.0), 1e-12);
  EXPECT_NEAR(c[0].y_cm, g.Y(32.0 / 3.0), 1e-12);
  EXPECT_NEAR(c[0].z_cm, g.Z(3), 1e-12);
  EXPECT_EQ(c[1].n_hits, 1);
  EXPECT_NEAR(c[1].x_cm, g.X(14), 1e-12);
  EXPECT_EQ(c[2].layer, 4);
  EXPECT_EQ(c.layer_begin[3], 0);
  EXPECT_EQ(c.layer_begin[4], 2);
  EXPECT_EQ(c.layer_begin[5], 3);
  EXPECT_EQ(c.LayerBegin(48), 3);
}

TEST(Clustering, HitIndicesAndThresholdCountsCoverEveryHitOnce) {
  Geometry g;
  Event e;
  // A U shape whose arms only connect at the bottom: found as one cluster from any seed.
  for (int j = 20; j < 25; ++j) AddHit(g, &e, 30, j, 0, 1);
  for (int j = 20; j < 25; ++j) AddHit(g, &e, 34, j, 0, 3);
  for (int i = 31; i < 34; ++i) AddHit(g, &e, i, 20, 0, 2);
  AddHit(g, &e, 0, 0, 47, 1);    // corner pad of the last layer
  AddHit(g, &e, 95, 95, 47, 2);  // opposite corner
  const Clusters c = Build(e, g);
  ASSERT_EQ(c.size(), 3);
  EXPECT_EQ(c[0].n_hits, 13);
  EXPECT_EQ(c[0].n_threshold[0], 5);
  EXPECT_EQ(c[0].n_threshold[1], 3);
  EXPECT_EQ(c[0].n_threshold[2], 5);
  EXPECT_EQ(c[0].size_i, 5);
  EXPECT_EQ(c[0].size_j, 5);
  std::vector<int> seen(e.hits.size(), 0);
  for (const int h : c.hit_index) ++seen[h];
  for (const int s : seen) EXPECT_EQ(s, 1);
  EXPECT_EQ(c[1].n_hits, 1);
  EXPECT_EQ(c[2].n_hits, 1);
}

TEST(Clustering, ReusedScratchGivesTheSameAnswer) {
  Geometry g;
  ClusterScratch s;
  Clusters a, b;
  Event e1, e2;
  for (int i = 0; i < 96; i += 2) AddHit(g, &e1, i, i, i % 48);
  AddHit(g, &e2, 5, 5, 1);
  AddHit(g, &e2, 6, 6, 1);
  BuildClusters(e1, g, &s, &a);
  BuildClusters(e2, g, &s, &b);
  ASSERT_EQ(b.size(), 1);
  EXPECT_EQ(b[0].n_hits, 2);
  BuildClusters(e1, g, &s, &b);
  ASSERT_EQ(a.size(), b.size());
  for (int c = 0; c < a.size(); ++c) EXPECT_EQ(a[c].x_cm, b[c].x_cm);
}

TEST(Clustering, EmptyEventAndOutOfGeometryHit) {
  Geometry g;
  Event e;
  EXPECT_EQ(Build(e, g).size(), 0);
  Geometry small = g;
  small.n_pads_x = 10;
  AddHit(g, &e, 50, 5, 0);
  ClusterScratch s;
  Clusters out;
  EXPECT_THROW(BuildClusters(e, small, &s, &out), std::invalid_argument);
}

// The fast BuildClusters against the plain reference (reco/reference/clustering.h), exactly:
// every field of every cluster (barycentres bit for bit), hit_index and layer_begin.
void ExpectSameAsReference(const Event& e, const Geometry& g, ClusterScratch* s,
                           reference::ClusterScratch* rs, const std::string& what) {
  Clusters fast, ref;
  BuildClusters(e, g, s, &fast);
  reference::BuildClusters(e, g, rs, &ref);
  ASSERT_EQ(fast.layer_begin, ref.layer_begin) << what;
  ASSERT_EQ(fast.hit_index, ref.hit_index) << what;
  ASSERT_EQ(fast.size(), ref.size()) << what;
  for (int c = 0; c < ref.size(); ++c) {
    const Cluster &a = fast[c], &b = ref[c];
    ASSERT_EQ(a.layer, b.layer) << what << ", cluster " << c;
    ASSERT_EQ(std::bit_cast<uint64_t>(a.x_cm), std::bit_cast<uint64_t>(b.x_cm)) << what << c;
    ASSERT_EQ(std::bit_cast<uint64_t>(a.y_cm), std::bit_cast<uint64_t>(b.y_cm)) << what << c;
    ASSERT_EQ(std::bit_cast<uint64_t>(a.z_cm), std::bit_cast<uint64_t>(b.z_cm)) << what << c;
    ASSERT_EQ(a.n_hits, b.n_hits) << what << ", cluster " << c;
    ASSERT_EQ(a.size_i, b.size_i) << what << ", cluster " << c;
    ASSERT_EQ(a.size_j, b.size_j) << what << ", cluster " << c;
    for (int t = 0; t < 3; ++t) ASSERT_EQ(a.n_threshold[t], b.n_threshold[t]) << what << c;
    ASSERT_EQ(a.hit_begin, b.hit_begin) << what << ", cluster " << c;
    ASSERT_EQ(a.hit_end, b.hit_end) << what << ", cluster " << c;
  }
}

// The layer order at each SIMD level against a stable sort by layer: events of 0 … 70 hits
// (every partial step of 8), in layer order, with one pair of neighbours swapped, shuffled,
// with empty layers, all in one layer; a hit outside throws the same message.
TEST(HitsByLayer, OrderAndStartsAreAStableSortByLayerThenPad) {
  const Geometry g;
  std::mt19937_64 rng(4242);
  for (int n = 0; n <= 70; ++n) {
    for (int variant = 0; variant < 5; ++variant) {
      Event e;
      for (int h = 0; h < n; ++h) {
        Hit hit;
        hit.i = static_cast<uint8_t>(rng() % g.n_pads_x);
        hit.j = static_cast<uint8_t>(rng() % g.n_pads_y);
        hit.k = static_cast<uint8_t>(variant == 4 ? 7 : rng() % (variant == 3 ? 5 : g.n_layers));
        e.hits.push_back(hit);
      }
      const auto by_layer = [](const Hit& a, const Hit& b) { return a.k < b.k; };
      if (variant != 2) std::stable_sort(e.hits.begin(), e.hits.end(), by_layer);
      if (variant == 3) {  // layers 0 … 4 spread to 0, 11, 22 …: empty layers between
        for (Hit& h : e.hits) h.k = static_cast<uint8_t>(h.k * 11);
      }
      if (variant == 1 && n >= 2) {
        const size_t at = rng() % (n - 1);
        std::swap(e.hits[at], e.hits[at + 1]);
      }
      std::vector<int> want(n);
      std::iota(want.begin(), want.end(), 0);
      // (k, j, i), ties (a pad drawn twice) in input order.
      const auto key = [&](int h) { return (e.hits[h].k << 16) | (e.hits[h].j << 8) | e.hits[h].i; };
      std::stable_sort(want.begin(), want.end(), [&](int a, int b) { return key(a) < key(b); });
      std::vector<int> want_start(g.n_layers + 1, 0);
      for (int k = 0; k <= g.n_layers; ++k) {
        want_start[k] = static_cast<int>(
            std::count_if(e.hits.begin(), e.hits.end(), [k](const Hit& h) { return h.k < k; }));
      }
      testing::ForEachSimdLevel([&] {
        HitsByLayer s;
        const int* order = OrderHitsByLayer(e, g, &s);
        ASSERT_EQ(std::vector<int>(order, order + n), want) << "n " << n << " variant " << variant;
        ASSERT_EQ(std::vector<int>(s.start.begin(), s.start.begin() + g.n_layers + 1), want_start)
            << "n " << n << " variant " << variant;
      });
      if (n == 0) continue;
      // One hit outside, in each coordinate in turn.
      Event bad = e;
      const size_t at = rng() % n;
      const int coordinate = static_cast<int>(rng() % 3);
      (coordinate == 0   ? bad.hits[at].i
       : coordinate == 1 ? bad.hits[at].j
                         : bad.hits[at].k) = static_cast<uint8_t>(coordinate == 0   ? g.n_pads_x
                                                                  : coordinate == 1 ? g.n_pads_y
                                                                                    : g.n_layers);
      std::string message;
      try {
        HitsByLayer s;
        OrderHitsByLayer(bad, g, &s);
      } catch (const std::invalid_argument& error) {
        message = error.what();
      }
      ASSERT_NE(message.find("outside the geometry"), std::string::npos) << n;
      testing::ForEachSimdLevel([&] {
        HitsByLayer s;
        try {
          OrderHitsByLayer(bad, g, &s);
          ADD_FAILURE() << "no error, n " << n;
        } catch (const std::invalid_argument& error) {
          EXPECT_EQ(error.what(), message);
        }
      });
    }
  }
}

// Simulated showers as the simulation writes them (sorted by layer), then shuffled (the
// counting sort) and with a few pads repeated; the scratch is reused throughout.
TEST(ClusteringOracle, SimulatedShowersMatchTheReference) {
  const Geometry g;
  ClusterScratch s;
  reference::ClusterScratch rs;
  std::mt19937_64 rng(1818);
  const int events = testing::ForEachSimulatedEvent(
      g, {{"pi-", 10}, {"pi-", 40}, {"pi-", 80}, {"e-", 50}, {"mu-", 40}}, 1818, 24,
      [&](const Event& event, const std::string& what) {
        ExpectSameAsReference(event, g, &s, &rs, what);
        Event shuffled = event;
        std::shuffle(shuffled.hits.begin(), shuffled.hits.end(), rng);
        ExpectSameAsReference(shuffled, g, &s, &rs, what + " shuffled");
        Event repeated = event;
        for (int r = 0; r < 5 && !event.hits.empty(); ++r) {
          Hit copy = event.hits[rng() % event.hits.size()];
          copy.threshold = static_cast<uint8_t>(rng() % 5);
          repeated.hits.insert(repeated.hits.begin() + rng() % (repeated.hits.size() + 1), copy);
        }
        ExpectSameAsReference(repeated, g, &s, &rs, what + " repeated");
      });
  EXPECT_EQ(events, 120);
}

// Random hits: dense blobs, lines along the four borders, scattered pads, repeated pads,
// thresholds 0 … 4 (clamped), empty layers, in random or layer order, on geometries from
// 1 × 1 pads to 255 × 255, one scratch for all (its grid must be left clear).
TEST(ClusteringOracle, RandomHitSetsMatchTheReference) {
  std::mt19937_64 rng(1819);
  ClusterScratch s;
  reference::ClusterScratch rs;
  const int shapes[][3] = {{96, 96, 48},  {1, 1, 1},    {3, 2, 4}, {255, 255, 3},
                           {17, 96, 255}, {96, 96, 48}, {8, 8, 2}};
  for (const auto& shape : shapes) {
    Geometry g;
    g.n_pads_x = shape[0];
    g.n_pads_y = shape[1];
    g.n_layers = shape[2];
    auto pad = [&](int n) { return static_cast<uint8_t>(rng() % n); };
    for (int trial = 0; trial < 40; ++trial) {
      Event e;
      e.event = trial;
      const int n_layers_used = 1 + static_cast<int>(rng() % std::min(g.n_layers, 6));
      auto layer = [&] {
        return static_cast<uint8_t>(pad(g.n_layers) % n_layers_used * 2 % g.n_layers);
      };
      auto add = [&](int i, int j, int k) {
        if (i < 0 || j < 0 || i >= g.n_pads_x || j >= g.n_pads_y) return;
        e.hits.push_back(Hit{static_cast<uint8_t>(i), static_cast<uint8_t>(j),
                             static_cast<uint8_t>(k), pad(5), -1});
      };
      const int blobs = static_cast<int>(rng() % 4);
      for (int b = 0; b < blobs; ++b) {
        const int ci = pad(g.n_pads_x), cj = pad(g.n_pads_y), k = layer();
        const int r = 1 + static_cast<int>(rng() % 6);
        for (int dj = -r; dj <= r; ++dj) {
          for (int di = -r; di <= r; ++di) {
            if (rng() % 10 < 7) add(ci + di, cj + dj, k);
          }
        }
      }
      for (int side = 0; side < 4; ++side) {
        if (rng() % 2) continue;
        const int k = layer();
        for (int t = 0; t < 96; ++t) {
          if (rng() % 3 == 0) continue;
          const int i = side == 0 ? 0 : side == 1 ? g.n_pads_x - 1 : t;
          const int j = side == 2 ? 0 : side == 3 ? g.n_pads_y - 1 : t;
          add(i, j, k);
        }
      }
      const int scattered = static_cast<int>(rng() % 300);
      for (int h = 0; h < scattered; ++h) add(pad(g.n_pads_x), pad(g.n_pads_y), layer());
      const int repeats = e.hits.empty() ? 0 : static_cast<int>(rng() % 4) * (rng() % 2);
      for (int r = 0; r < repeats; ++r) {
        Hit copy = e.hits[rng() % e.hits.size()];
        copy.threshold = pad(5);
        e.hits.push_back(copy);
      }
      std::shuffle(e.hits.begin(), e.hits.end(), rng);
      const std::string what = std::to_string(g.n_pads_x) + "x" + std::to_string(g.n_pads_y) + "x" +
                               std::to_string(g.n_layers) + " trial " + std::to_string(trial);
      ExpectSameAsReference(e, g, &s, &rs, what);
      std::stable_sort(e.hits.begin(), e.hits.end(),
                       [](const Hit& a, const Hit& b) { return a.k < b.k; });
      ExpectSameAsReference(e, g, &s, &rs, what + " layer order");
      if (HasFatalFailure()) return;
    }
  }
}

// The first hit outside the geometry names the event and pad, as the reference does,
// wherever it sits (the check runs two hits at a time) and whichever index is out.
TEST(ClusteringOracle, OutOfGeometryMessageMatchesTheReference) {
  Geometry g;
  g.n_pads_x = 20;
  g.n_pads_y = 30;
  g.n_layers = 5;
  ClusterScratch s;
  reference::ClusterScratch rs;
  for (int n : {1, 2, 7, 8}) {
    for (int bad = 0; bad < n; ++bad) {
      for (int which = 0; which < 3; ++which) {
        Event e;
        e.event = 40 + bad;
        for (int h = 0; h < n; ++h) e.hits.push_back(Hit{19, 29, 4, 1, -1});
        Hit& b = e.hits[bad];
        (which == 0 ? b.i : which == 1 ? b.j : b.k) = which == 0 ? 20 : which == 1 ? 30 : 5;
        if (bad + 1 < n) e.hits[n - 1].i = 255;  // a later one is not reported
        std::string fast_what, ref_what;
        Clusters out;
        try {
          BuildClusters(e, g, &s, &out);
        } catch (const std::invalid_argument& x) {
          fast_what = x.what();
        }
        try {
          reference::BuildClusters(e, g, &rs, &out);
        } catch (const std::invalid_argument& x) {
          ref_what = x.what();
        }
        ASSERT_FALSE(ref_what.empty());
        ASSERT_EQ(fast_what, ref_what);
      }
    }
  }
  // The scratch still clusters correctly after the throws.
  Event e;
  AddHit(g, &e, 3, 3, 1);
  AddHit(g, &e, 4, 4, 1);
  ExpectSameAsReference(e, g, &s, &rs, "after the throws");
}

TEST(ClusteringOracle, EmptyEventsAndLayersMatchTheReference) {
  ClusterScratch s;
  reference::ClusterScratch rs;
  Geometry g;
  Event e;
  ExpectSameAsReference(e, g, &s, &rs, "empty");
  AddHit(g, &e, 95, 95, 47);
  ExpectSameAsReference(e, g, &s, &rs, "last pad");
  e.hits.push_back(e.hits[0]);
  ExpectSameAsReference(e, g, &s, &rs, "last pad twice");
  Geometry none = g;
  none.n_layers = 0;
  ExpectSameAsReference(Event(), none, &s, &rs, "no layers");
}

}  // namespace
}  // namespace sdhcal
