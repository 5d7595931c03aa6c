// GRPC digitiser: single-MIP multiplicity and efficiency, per-layer efficiency, dead ASICs,
// thresholds for several particles in one pad, noise.
#include "sim/digitizer.h"

#include <gtest/gtest.h>

#include <set>
#include <stdexcept>
#include <utility>
#include <vector>

namespace sdhcal::sim {
namespace {

struct MipStats {
  double efficiency = 0, multiplicity = 0, high_fraction = 0;
};

// Fires `n` single perpendicular MIPs in layer k, one event each, at the positions `where`
// draws (x, y in cm).
template <typename Where>
MipStats FireMipsWith(const Digitizer& d, int k, int n, uint64_t seed, Where where) {
  Rng rng(seed);
  DigitizerScratch scratch;
  std::vector<GapCrossing> c(1);
  std::vector<Hit> hits;
  long detected = 0, pads = 0, high = 0;
  for (int e = 0; e < n; ++e) {
    const auto [x, y] = where(rng);
    c[0] = {0, k, static_cast<float>(x), static_cast<float>(y), 1.f};
    d.Digitize(c, rng, &scratch, &hits);
    if (!hits.empty()) ++detected;
    pads += hits.size();
    for (const Hit& h : hits) high += h.threshold > 1;
  }
  return {double(detected) / n, double(pads) / detected, double(high) / pads};
}

// ... at uniform positions of layer k, 10 cm inside its edges.
MipStats FireMips(const Digitizer& d, const Geometry& g, int k, int n, uint64_t seed) {
  return FireMipsWith(d, k, n, seed, [&](Rng& rng) {
    return std::pair{rng.Uniform(10, g.WidthX() - 10), rng.Uniform(10, g.WidthY() - 10)};
  });
}

DigitizerConfig Quiet() {
  DigitizerConfig c;
  c.noise_hits_per_event = 0;
  c.beam_gain_loss = 0;
  return c;
}

TEST(DigitizerTest, SingleMipGivesTheSetMultiplicityAndEfficiency) {
  const Geometry g;
  for (const double multiplicity : {1.7, 1.78}) {  // "simdigital" and the default
    DigitizerConfig c = Quiet();
    c.mip_multiplicity = multiplicity;
    const Digitizer d(c, g);
    EXPECT_GT(d.induction_width_cm(), 0.01);
    EXPECT_LT(d.induction_width_cm(), 0.4);
    EXPECT_NEAR(d.calibrated_multiplicity(), multiplicity, 1e-3);
    const MipStats s = FireMips(d, g, 10, 40000, 1);
    EXPECT_NEAR(s.multiplicity, multiplicity, 0.03);
    EXPECT_NEAR(s.efficiency, 0.96, 0.005);
    // About one hit in six of a single MIP crosses 5 pC (run 715480's muons: 0.18 above the
    // first threshold; the Geant4 + SimDigital reference's first layers: about one in five).
    EXPECT_GT(s.high_fraction, 0.10);
    EXPECT_LT(s.high_fraction, 0.30);
  }
}

// ... uniformly over the pad whose centre is (x, y) cm, in layer 10.
MipStats FireMipsAt(const Digitizer& d, double x, double y, int n, uint64_t seed) {
  return FireMipsWith(d, 10, n, seed, [&](Rng& rng) {
    return std::pair{x + rng.Uniform(-0.5, 0.5), y + rng.Uniform(-0.5, 0.5)};
  });
}

TEST(DigitizerTest, GainLossUnderTheBeamLowersTheChargeButNotTheEfficiency) {
  const Geometry g;
  DigitizerConfig c = Quiet();
  c.beam_gain_loss = 0.4;
  c.beam_gain_radius_cm = 10;
  const Digitizer d(c, g);
  const double cx = 0.5 * g.WidthX(), cy = 0.5 * g.WidthY();
  const MipStats axis = FireMipsAt(d, cx + 0.5, cy + 0.5, 40000, 5);
  const MipStats far = FireMipsAt(d, cx + 40.5, cy + 0.5, 40000, 6);
  // The efficiency is the setting everywhere (binomial σ ≈ 0.001).
  EXPECT_NEAR(axis.efficiency, 0.96, 0.005);
  EXPECT_NEAR(far.efficiency, 0.96, 0.005);
  // 40 % less charge on the axis: fewer pads over the first threshold and far fewer over
  // 5 pC; 40 cm away (exp(−4) ≈ 2 % of the loss) the nominal response.
  EXPECT_LT(axis.multiplicity, far.multiplicity - 0.1);
  EXPECT_LT(axis.high_fraction, 0.75 * far.high_fraction);
  const Digitizer nominal(Quiet(), g);
  const MipStats n = FireMipsAt(nominal, cx + 40.5, cy + 0.5, 40000, 6);
  EXPECT_NEAR(far.multiplicity, n.multiplicity, 0.03);
  EXPECT_NEAR(far.high_fraction, n.high_fraction, 0.01);
}

TEST(DigitizerTest, MultiplicityFollowsTheSetting) {
  const Geometry g;
  DigitizerConfig c = Quiet();
  c.mip_multiplicity = 2.2;
  const Digitizer d(c, g);
  EXPECT_NEAR(FireMips(d, g, 3, 20000, 2).multiplicity, 2.2, 0.04);
  c.mip_multiplicity = 50;
  EXPECT_THROW(Digitizer(c, g), std::invalid_argument);
}

TEST(DigitizerTest, LayerEfficiencyOverrideIsReproduced) {
  const Geometry g;
  DigitizerConfig c = Quiet();
  c.layer_efficiency = {{7, 0.80}};
  const Digitizer d(c, g);
  EXPECT_NEAR(FireMips(d, g, 7, 40000, 3).efficiency, 0.80, 0.006);
  EXPECT_NEAR(FireMips(d, g, 8, 20000, 4).efficiency, 0.96, 0.005);
  c.layer_efficiency = {{48, 0.5}};
  EXPECT_THROW(Digitizer(c, g), std::invalid_argument);
}

TEST(DigitizerTest, DeadAsicFiresNothing) {
  const Geometry g;
  DigitizerConfig c;
  c.noise_hits_per_event = 200;  // noise must not fire there either
  const int k = 4, asic = 6 * 12 + 5;  // ASIC column 5, row 6
  c.dead_asics = {{k, asic}};
  const Digitizer d(c, g);
  Rng rng(9);
  DigitizerScratch scratch;
  std::vector<GapCrossing> crossings;
  std::vector<Hit> hits;
  long in_dead = 0, same_asic_other_layer = 0;
  for (int e = 0; e < 200; ++e) {
    crossings.clear();
    // Cover the dead ASIC (pads i 40…47, j 48…55) and its twin in layer k + 1.
    for (int n = 0; n < 50; ++n) {
      const float x = static_cast<float>(rng.Uniform(39, 49) * g.pad_pitch_cm);
      const float y = static_cast<float>(rng.Uniform(47, 57) * g.pad_pitch_cm);
      crossings.push_back({n, k, x, y, 1.f});
      crossings.push_back({n, k + 1, x, y, 1.f});
    }
    d.Digitize(crossings, rng, &scratch, &hits);
    for (const Hit& h : hits) {
      if (g.Asic(h.i, h.j) != asic) continue;
      if (h.k == k) ++in_dead;
      if (h.k == k + 1) ++same_asic_other_layer;
    }
  }
  EXPECT_EQ(in_dead, 0);
  EXPECT_GT(same_asic_other_layer, 1000);
  c.dead_asics = {{0, 144}};
  EXPECT_THROW(Digitizer(c, g), std::invalid_argument);
}

TEST(DigitizerTest, ManyParticlesInOnePadCrossHigherThresholds) {
  const Geometry g;
  const Digitizer d(Quiet(), g);
  Rng rng(12);
  DigitizerScratch scratch;
  std::vector<Hit> hits;
  int thr3 = 0, events = 2000;
  for (int e = 0; e < events; ++e) {
    std::vector<GapCrossing> crossings;
    const float x = static_cast<float>(50.5 * g.pad_pitch_cm), y = x;
    for (int n = 0; n < 15; ++n) crossings.push_back({0, 2, x, y, 1.f});  // 15 MIPs: ~27 pC
    d.Digitize(crossings, rng, &scratch, &hits);
    for (const Hit& h : hits) {
      if (h.i == 50 && h.j == 50) thr3 += h.threshold == 3;
    }
  }
  EXPECT_GT(thr3, 0.8 * events);
}

TEST(DigitizerTest, HitsAreSortedUniqueAndCarryTheDominantSegment) {
  const Geometry g;
  DigitizerConfig c;
  c.noise_hits_per_event = 5;
  const Digitizer d(c, g);
  Rng rng(13);
  DigitizerScratch scratch;
  std::vector<Hit> hits;
  std::vector<GapCrossing> crossings;
  // Segment 0: one MIP; segment 1: eight MIPs in the same pad → pad belongs to segment 1.
  const float x = static_cast<float>(20.5 * g.pad_pitch_cm);
  crossings.push_back({0, 9, x, x, 1.f});
  for (int n = 0; n < 8; ++n) crossings.push_back({1, 9, x, x, 1.f});
  for (int n = 0; n < 300; ++n) {
    crossings.push_back({2, static_cast<int>(rng.Uniform(0, 48)),
                         static_cast<float>(rng.Uniform(0, g.WidthX())),
                         static_cast<float>(rng.Uniform(0, g.WidthY())), 1.f});
  }
  d.Digitize(crossings, rng, &scratch, &hits);
  std::set<int> seen;
  int last = -1;
  bool found = false;
  for (const Hit& h : hits) {
    const int idx = g.PadIndex(h.i, h.j, h.k);
    EXPECT_GT(idx, last);
    last = idx;
    EXPECT_TRUE(seen.insert(idx).second);
    EXPECT_GE(h.segment, -1);
    EXPECT_LE(h.segment, 2);
    if (h.i == 20 && h.j == 20 && h.k == 9) {
      EXPECT_EQ(h.segment, 1);
      found = true;
    }
  }
  EXPECT_TRUE(found);
}

TEST(DigitizerTest, NoiseAveragesOneHitPerEvent) {
  const Geometry g;
  const Digitizer d(DigitizerConfig{}, g);
  Rng rng(14);
  DigitizerScratch scratch;
  std::vector<Hit> hits;
  long n = 0;
  for (int e = 0; e < 20000; ++e) {
    d.Digitize({}, rng, &scratch, &hits);
    n += hits.size();
    for (const Hit& h : hits) EXPECT_EQ(h.segment, -1);
  }
  EXPECT_NEAR(n / 20000.0, 1.0, 0.03);
}

}  // namespace
}  // namespace sdhcal::sim
