// Photonuclear interactions in EM showers (sim/cascade_model.h PhotonuclearModel,
// sim/cascade.cc Cascade::Photonuclear): the Poisson mean against a hand computation, the
// photon-energy sampling, events without the model equal to those made before it existed,
// the rate of showers with an interaction against the mean, and the hadrons' truth segments.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include "sim/cascade_model.h"
#include "sim/simulator.h"

namespace sdhcal {
namespace {

bool SameEvent(const SimEvent& a, const SimEvent& b) {
  return a.event.hits == b.event.hits && a.segments == b.segments;
}

bool IsHadron(int pdg) { return pdg == 211 || pdg == -211 || pdg == 2212; }

TEST(PhotonuclearTest, PoissonMeanMatchesTheHandComputation) {
  const sim::PhotonuclearModel m;
  // σ_pair = (7/9) A / (N_A X0) for iron, X0 = 13.84 g/cm²: 5.2114 b.
  EXPECT_NEAR(7.0 / 9.0 * 55.845 / (6.02214e23 * 13.84) * 1e24, m.sigma_pair_barn, 0.005);
  // High-energy bin: 0.12 mb · A^0.91 / A.
  EXPECT_NEAR(0.12 * std::pow(55.845, -0.09), m.sigma_per_nucleon_mb.back(), 1e-4);
  // By hand, E0 = 10 GeV: E0 ∫ σ/k² dk = 10 · [0.30 (5 − 2.5) + 0.25 (2.5 − 1) + 0.14 (1 − 0.5)
  // + 0.0836 (0.5 − 0.1)] = 12.2844 mb, N = 0.572 · 7/9 · 55.845 · 12.2844e−3 / 5.21.
  EXPECT_NEAR(sim::PhotonuclearMean(m, 10.0), 0.0585804, 1e-6);
  // 50 GeV: 61.7564 mb.
  EXPECT_NEAR(sim::PhotonuclearMean(m, 50.0), 0.2944965, 1e-6);
  // 0.3 GeV: only the Δ bin, 0.3 · 0.3 (5 − 1/0.3) = 0.15 mb.
  EXPECT_NEAR(sim::PhotonuclearMean(m, 0.3), 0.15e-3 * 0.572 * 7.0 / 9.0 * 55.845 / 5.21, 1e-9);
  EXPECT_EQ(sim::PhotonuclearMean(m, 0.15), 0.0);  // below the first bin
  sim::PhotonuclearModel off;
  off.enabled = false;
  EXPECT_EQ(sim::PhotonuclearMean(off, 50.0), 0.0);
}

TEST(PhotonuclearTest, PhotonEnergiesFollowTheCrossSectionTimesOneOverKSquared) {
  const sim::PhotonuclearModel m;
  Rng rng(5);
  const int n = 200000;
  int in_second_bin = 0, below_03 = 0;
  for (int i = 0; i < n; ++i) {
    const double k = sim::SamplePhotonuclearEnergy(m, 10.0, rng.Uniform(), rng.Uniform());
    ASSERT_GE(k, 0.2);
    ASSERT_LE(k, 10.0);
    if (k >= 0.4 && k < 1.0) ++in_second_bin;
    if (k < 0.3) ++below_03;
  }
  // Bin weights by hand (E0 = 10 GeV): 7.5, 3.75, 0.7, 0.3344 of 12.2844.
  const double p2 = 3.75 / 12.2844;
  EXPECT_NEAR(in_second_bin / double(n), p2, 4 * std::sqrt(p2 * (1 - p2) / n));
  // Within the first bin 1/k is uniform: P(k < 0.3 | bin 1) = (5 − 3.333) / 2.5 = 2/3.
  const double p3 = 7.5 / 12.2844 * (2.0 / 3.0);
  EXPECT_NEAR(below_03 / double(n), p3, 4 * std::sqrt(p3 * (1 - p3) / n));
}

// Digest of the first `events` events' hits, as written in the hits CSV (event, i, j, k, threshold).
uint64_t HitDigest(const Simulator& sim, int events) {
  uint64_t h = 0;
  SimEvent ev;
  for (int e = 0; e < events; ++e) {
    sim.Generate(e, &ev);
    for (const Hit& x : ev.event.hits) {
      const uint64_t index = ((uint64_t(e) * 97 + x.i) * 97 + x.j) * 49 + x.k;
      // An odd multiplier: every hit's contribution survives the mask.
      h = (h * 1000003 + index * 4 + x.threshold) & ((uint64_t(1) << 61) - 1);
    }
  }
  return h;
}

TEST(PhotonuclearTest, OffGivesTheEventsOfTheSimulationBeforeTheModel) {
  // The digests of `sdhcal simulate --particle=P --energy=30 --seed=3` (events 0-49) as built
  // at 1f06683, before the photonuclear model: the same loop over its hits CSV.
  const Geometry g;
  for (const auto& [particle, digest] :
       {std::pair<const char*, uint64_t>{"e-", 356444195848272693ULL},
        std::pair<const char*, uint64_t>{"pi-", 1142287822311032069ULL}}) {
    // The model of those days is "simdigital" (sim/simulator.h, SimConfigForModel).
    SimConfig c = SimConfigForModel("simdigital");
    c.beam.particle = particle;
    c.beam.energy_gev = 30;
    c.seed = 3;
    c.cascade.photonuclear = false;
    EXPECT_EQ(HitDigest(Simulator(c, g), 50), digest) << particle;
  }
}

TEST(PhotonuclearTest, SimdigitalModelGivesTheEventsOfTheSimulationBeforeTheTwoModels) {
  // The digests of `sdhcal simulate --particle=P --energy=30 --seed=3` (events 0-49) as built
  // at 2e6e95d, before the default model followed the beam data (the hits CSVs of that
  // build and of `--model=simdigital` are identical; the loop of HitDigest over them).
  const Geometry g;
  for (const auto& [particle, digest] :
       {std::pair<const char*, uint64_t>{"e-", 1979313506036709732ULL},
        std::pair<const char*, uint64_t>{"pi-", 1120124506648362666ULL}}) {
    SimConfig c = SimConfigForModel("simdigital");
    c.beam.particle = particle;
    c.beam.energy_gev = 30;
    c.seed = 3;
    EXPECT_EQ(HitDigest(Simulator(c, g), 50), digest) << particle;
  }
}

TEST(PhotonuclearTest, OnlyEventsWithAnInteractionChange) {
  const Geometry g;
  for (const char* particle : {"e-", "pi-"}) {
    SimConfig on;
    on.beam.particle = particle;
    on.beam.energy_gev = 50;
    on.seed = 21;
    SimConfig off = on;
    off.cascade.photonuclear = false;
    const Simulator a(on, g), b(off, g);
    int changed = 0;
    SimEvent x, y;
    for (uint64_t e = 0; e < 300; ++e) {
      a.Generate(e, &x);
      b.Generate(e, &y);
      EXPECT_EQ(y.photonuclear_interactions, 0);
      if (x.photonuclear_interactions == 0) {
        EXPECT_TRUE(SameEvent(x, y)) << particle << " event " << e;
      } else if (!SameEvent(x, y)) {
        // The products add segments (an interaction whose products cross no gap changes
        // nothing); the event's own particles keep theirs: y's segments are a subsequence of
        // x's (the products' come right after the shower that made them).
        ++changed;
        ASSERT_GT(x.segments.size(), y.segments.size()) << particle << " event " << e;
        size_t matched = 0;
        for (const TruthSegment& t : x.segments) {
          if (matched == y.segments.size()) break;
          TruthSegment u = y.segments[matched];
          u.segment = t.segment;
          if (u == t) ++matched;
        }
        EXPECT_EQ(matched, y.segments.size()) << particle << " event " << e;
      }
    }
    EXPECT_GT(changed, 10) << particle;
  }
}

TEST(PhotonuclearTest, RateOfElectronShowersWithAnInteractionMatchesThePoissonMean) {
  const Geometry g;
  for (const double energy : {10.0, 50.0}) {
    SimConfig c;
    c.beam.particle = "e-";
    c.beam.energy_gev = energy;
    c.seed = 77;
    const Simulator sim(c, g);
    const int n = 4000;
    int with = 0, with_hadron_segment = 0, hadron_without = 0;
    SimEvent ev;
    for (int e = 0; e < n; ++e) {
      sim.Generate(e, &ev);
      bool hadron = false;
      for (const TruthSegment& s : ev.segments) hadron = hadron || IsHadron(s.pdg);
      if (ev.photonuclear_interactions > 0) {
        ++with;
        with_hadron_segment += hadron;
      } else {
        hadron_without += hadron;
      }
    }
    // Interactions of the secondaries' own photons only add to events that already have one,
    // and the whole shower is inside the stack: P(≥ 1) = 1 − exp(−N).
    const double p = 1.0 - std::exp(-sim::PhotonuclearMean(sim::PhotonuclearModel(), energy));
    const double sigma = std::sqrt(p * (1 - p) / n);
    EXPECT_NEAR(with / double(n), p, 3.5 * sigma) << energy << " GeV";
    // A plain electron shower has no hadron; an interaction gives a charged hadron crossing
    // a gap in most events (the rest: neutrons and π0 only, or too slow to cross one).
    EXPECT_EQ(hadron_without, 0) << energy << " GeV";
    EXPECT_GT(with_hadron_segment, with / 3) << energy << " GeV";
  }
}

TEST(PhotonuclearTest, HadronSegmentsOwnHitsAndSpanLayers) {
  SimConfig c;
  c.beam.particle = "e-";
  c.beam.energy_gev = 50;
  c.seed = 8;
  const Geometry g;
  const Simulator sim(c, g);
  int hadron_hits = 0, long_segments = 0;
  SimEvent ev;
  for (int e = 0; e < 1000; ++e) {
    sim.Generate(e, &ev);
    for (const Hit& h : ev.event.hits) {
      if (h.segment >= 0 && IsHadron(ev.segments[h.segment].pdg)) ++hadron_hits;
    }
    for (const TruthSegment& s : ev.segments) {
      if (IsHadron(s.pdg) && s.last_layer - s.first_layer >= 6) ++long_segments;
    }
  }
  EXPECT_GT(hadron_hits, 0);
  // Some hadrons cross ≥ 7 gaps: what the Hough transform needs (7 votes).
  EXPECT_GT(long_segments, 0);
}

}  // namespace
}  // namespace sdhcal
