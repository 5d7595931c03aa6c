// Simulator: determinism, event structure, truth consistency, metadata and the EM fraction.
#include "sim/simulator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace sdhcal {
namespace {

bool SameEvent(const SimEvent& a, const SimEvent& b) {
  return a.event.run == b.event.run && a.event.event == b.event.event &&
         a.event.hits == b.event.hits && a.segments == b.segments;
}

TEST(SimulatorTest, EventsDependOnlyOnSeedAndEventNumber) {
  SimConfig c;
  c.beam.energy_gev = 20;
  c.seed = 99;
  const Geometry g;
  const Simulator a(c, g), b(c, g);
  SimEvent x, y, z;
  a.Generate(5, &x);
  b.Generate(3, &y);  // a different history of calls
  b.Generate(5, &y);
  EXPECT_TRUE(SameEvent(x, y));
  a.Generate(6, &z);
  EXPECT_FALSE(SameEvent(x, z));
  c.seed = 100;
  const Simulator other(c, g);
  other.Generate(5, &z);
  EXPECT_FALSE(SameEvent(x, z));
}

TEST(SimulatorTest, HitsAreSortedUniqueAndTruthIsConsistent) {
  const Geometry g;
  for (const char* particle : {"pi-", "e-", "mu-"}) {
    SimConfig c;
    c.beam.particle = particle;
    c.beam.energy_gev = 40;
    const Simulator sim(c, g);
    SimEvent ev;
    for (uint64_t e = 0; e < 30; ++e) {
      sim.Generate(e, &ev);
      EXPECT_EQ(ev.event.event, e);
      EXPECT_EQ(ev.event.run, c.run);
      int last = -1;
      for (const Hit& h : ev.event.hits) {
        ASSERT_TRUE(g.Contains(h.i, h.j, h.k));
        const int idx = g.PadIndex(h.i, h.j, h.k);
        ASSERT_GT(idx, last) << particle << " event " << e;
        last = idx;
        ASSERT_GE(h.segment, -1);
        ASSERT_LT(h.segment, static_cast<int>(ev.segments.size()));
        if (h.segment >= 0) {
          const TruthSegment& s = ev.segments[h.segment];
          EXPECT_GE(h.k, s.first_layer);
          EXPECT_LE(h.k, s.last_layer);
        }
      }
      for (size_t s = 0; s < ev.segments.size(); ++s) {
        EXPECT_EQ(ev.segments[s].segment, static_cast<int32_t>(s));
        EXPECT_GE(ev.segments[s].first_layer, 0);
        EXPECT_LE(ev.segments[s].first_layer, ev.segments[s].last_layer);
      }
      ASSERT_FALSE(ev.segments.empty());
      // Segment 0 is the beam particle, starting at the front face of the absorber (one
      // layer pitch before gap 0) and crossing gap 0, unless it interacted in that front
      // absorber: then it crossed no gap and is not a segment.
      if (ev.segments[0].z0_cm == -Geometry{}.layer_pitch_cm) {
        EXPECT_LE(ev.segments[0].first_layer, 2);  // an e− shower may fire layer 0 nowhere
        EXPECT_NEAR(ev.segments[0].energy_gev, 40.0, 1e-9);
      } else {
        EXPECT_NE(std::string(particle), "mu-");
        EXPECT_GT(ev.segments[0].z0_cm, -Geometry{}.layer_pitch_cm);
      }
    }
    if (std::string(particle) == "mu-") {
      EXPECT_EQ(ev.segments.size(), 1u);
      EXPECT_EQ(ev.segments[0].pdg, 13);
      EXPECT_EQ(ev.segments[0].last_layer, 47);
    }
    if (std::string(particle) == "e-") {
      EXPECT_EQ(ev.segments[0].pdg, 11);
    }
    if (std::string(particle) == "pi-") {
      EXPECT_EQ(ev.segments[0].pdg, -211);
    }
  }
}

TEST(SimulatorTest, PionShowersHoldHadronTracksAndPhotonSubShowers) {
  SimConfig c;
  c.beam.energy_gev = 40;
  const Simulator sim(c, Geometry{});
  SimEvent ev;
  int long_tracks = 0, photons = 0, protons = 0;
  for (uint64_t e = 0; e < 100; ++e) {
    sim.Generate(e, &ev);
    for (const TruthSegment& s : ev.segments) {
      if (std::abs(s.pdg) == 211 && s.last_layer - s.first_layer >= 6) ++long_tracks;
      photons += s.pdg == 22;
      protons += s.pdg == 2212;
    }
  }
  EXPECT_GT(long_tracks, 100);  // several pion tracks over 7+ layers per shower
  EXPECT_GT(photons, 500);
  EXPECT_GT(protons, 300);
}

TEST(SimulatorTest, EmFractionFollowsTheHadronicShowerPowerLaw) {
  // f_em ≈ 1 − (E / 1 GeV)^−0.17 is emergent from the cascade, not imposed.
  for (double e : {10.0, 80.0}) {
    SimConfig c;
    c.beam.energy_gev = e;
    const Simulator sim(c, Geometry{});
    SimEvent ev;
    double sum = 0;
    const int n = 300;
    for (int i = 0; i < n; ++i) {
      sim.Generate(i, &ev);
      sum += ev.em_energy_gev / e;
    }
    EXPECT_NEAR(sum / n, 1.0 - std::pow(e, -0.17), 0.07) << e << " GeV";
  }
}

TEST(SimulatorTest, MetadataStartsWithTheWellKnownKeys) {
  SimConfig c;
  c.beam.particle = "mu-";
  c.beam.energy_gev = 50;
  c.seed = 17;
  c.run = 730;
  c.digitizer.dead_asics = {{3, 10}, {4, 11}};
  c.digitizer.layer_efficiency = {{5, 0.8}};
  const Simulator sim(c, Geometry{});
  const RunMetadata m = sim.Metadata();
  ASSERT_GE(m.entries().size(), 10u);
  EXPECT_EQ(m.entries()[0].first, "run");
  EXPECT_EQ(m.entries()[1].first, "particle");
  EXPECT_EQ(m.entries()[2].first, "energy_gev");
  EXPECT_EQ(m.entries()[3].first, "seed");
  EXPECT_EQ(m.run(), 730);
  EXPECT_EQ(m.particle(), "mu-");
  EXPECT_EQ(m.energy_gev(), 50.0);
  EXPECT_EQ(m.Get("seed"), "17");
  EXPECT_EQ(m.Get("dead_asics"), "3:10,4:11");
  EXPECT_EQ(m.Get("layer_efficiency"), "5:0.8");
  EXPECT_EQ(m.Get("model"), "baseline");
  EXPECT_NE(m.Find("induction_width_cm"), nullptr);
}

TEST(SimulatorTest, RejectsBadSettings) {
  const Geometry g;
  SimConfig c;
  c.beam.particle = "kaon";
  EXPECT_THROW(Simulator(c, g), std::invalid_argument);
  c = SimConfig{};
  c.cascade.model = "nope";
  EXPECT_THROW(Simulator(c, g), std::invalid_argument);
  c = SimConfig{};
  c.beam.energy_gev = 0.05;
  EXPECT_THROW(Simulator(c, g), std::invalid_argument);
  c = SimConfig{};
  c.digitizer.efficiency = 1.5;
  EXPECT_THROW(Simulator(c, g), std::invalid_argument);
}

TEST(SimulatorTest, ModelsDifferInSecondaryMultiplicity) {
  const Geometry g;
  auto count_tracks = [&](const std::string& model) {
    SimConfig c;
    c.beam.energy_gev = 40;
    c.cascade.model = model;
    const Simulator sim(c, g);
    SimEvent ev;
    long n = 0;
    for (int e = 0; e < 200; ++e) {
      sim.Generate(e, &ev);
      for (const TruthSegment& s : ev.segments) n += std::abs(s.pdg) == 211;
    }
    return n;
  };
  EXPECT_GT(count_tracks("high_multiplicity"), 1.1 * count_tracks("high_pt"));
}

TEST(SimulatorTest, NamedModelsSetTheirDefaults) {
  // "baseline" is SimConfig{}; "simdigital" the settings tuned to the Geant4 + SimDigital
  // reference; the cascade variations keep the baseline's digitiser.
  const SimConfig base = SimConfigForModel("baseline");
  const SimConfig plain;
  EXPECT_EQ(base.digitizer.charge_mean_pc, plain.digitizer.charge_mean_pc);
  EXPECT_EQ(base.digitizer.beam_gain_loss, plain.digitizer.beam_gain_loss);
  EXPECT_EQ(base.cascade.em_moliere_scale, plain.cascade.em_moliere_scale);
  const SimConfig sd = SimConfigForModel("simdigital");
  EXPECT_EQ(sd.cascade.model, "simdigital");
  EXPECT_EQ(sd.digitizer.polya_shape, 2.3);
  EXPECT_EQ(sd.digitizer.charge_mean_pc, 5.3);
  EXPECT_EQ(sd.digitizer.mip_multiplicity, 1.7);
  EXPECT_EQ(sd.digitizer.beam_gain_loss, 0.0);
  EXPECT_EQ(sd.cascade.em_track_length_scale, 0.56);
  EXPECT_EQ(sd.cascade.em_moliere_scale, 1.3);
  const SimConfig hp = SimConfigForModel("high_pt");
  EXPECT_EQ(hp.digitizer.polya_shape, plain.digitizer.polya_shape);
  EXPECT_THROW(SimConfigForModel("nope"), std::invalid_argument);
}

TEST(SimulatorTest, ElasticScatteringTurnsHadronsWithoutEndingThem) {
  // 1 GeV π−: the beam track (segment 0) until its inelastic interaction. Elastic and
  // quasi-elastic collisions turn it (the segment goes on), so its end lies farther from the
  // beam line; its length is set by the inelastic length, which they leave alone.
  const Geometry g;
  const auto measure = [&](double elastic_scale, double* spread, double* layers) {
    SimConfig c;
    c.beam.energy_gev = 1.13957;
    c.beam.sigma_cm = 0;
    c.cascade.elastic_scale = elastic_scale;
    const Simulator sim(c, g);
    SimEvent ev;
    double sum_r = 0, sum_l = 0;
    int n = 0;
    for (int e = 0; e < 3000; ++e) {
      sim.Generate(e, &ev);
      if (ev.segments.empty() || ev.segments[0].first_layer < 0) continue;
      const TruthSegment& s = ev.segments[0];
      sum_r += std::hypot(s.x1_cm - s.x0_cm, s.y1_cm - s.y0_cm);
      sum_l += s.last_layer - s.first_layer + 1;
      ++n;
    }
    *spread = sum_r / n;
    *layers = sum_l / n;
  };
  double r0 = 0, l0 = 0, r1 = 0, l1 = 0;
  measure(0.0, &r0, &l0);
  measure(1.0, &r1, &l1);
  std::printf("beam track: lateral displacement %.2f -> %.2f cm, layers %.2f -> %.2f\n", r0, r1, l0, l1);
  EXPECT_GT(r1, 1.3 * r0) << "mean lateral displacement of the beam track, cm: " << r0 << " -> "
                          << r1;
  EXPECT_NEAR(l1 / l0, 1.0, 0.15) << "layers crossed by the beam track: " << l0 << " -> " << l1;
}

}  // namespace
}  // namespace sdhcal
