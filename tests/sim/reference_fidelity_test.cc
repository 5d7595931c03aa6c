// The fast simulation against the Geant4 + SimDigital reference (issue 13, SPEC §6): π− at 5
// and 10 GeV (kinetic), the reference's beam conditions (a point beam on the corner of the
// four central pads, the gun one layer pitch in front of layer 0, no noise), compared with
// the tolerances of the issue on every hit-level observable. The same numbers are in
// docs/SIMULATION.md, re-made by `sdhcal compare-hits`.
//
// The comparison must not hold for a lucky seed only (issue 31): it runs for five seeds, with
// 4000 simulated events each, and the per-bin radial tolerance includes the statistical
// error of the ratio (the reference has 1000 events: ≈ 3 % per tail bin on its own).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "analysis/hit_observables.h"
#include "sim/simulator.h"

namespace sdhcal {
namespace {

// The reference's energies are kinetic; its MCParticles carry this mass (as ./dev fidelity).
constexpr double kPionMassGev = 0.13957;

const std::string kReferenceDir = std::string(SDHCAL_SHARED_DATA) + "/reference-sim";

report::HitObservables ReadReference(const std::string& file, uint64_t* dropped) {
  HitReaderOptions options;
  options.lcio_collection = "HCALEndcap";
  options.out_of_geometry = OutOfGeometry::kDrop;  // the simulated layer is a little wider
  return report::ReadHitObservables(kReferenceDir + "/" + file, Geometry{}, {}, options, 0,
                                    dropped);
}

// The seeds the comparison must hold for (13: the one docs/SIMULATION.md's tables use).
constexpr uint64_t kSeeds[] = {13, 1, 2, 3, 4242};
constexpr int kEvents = 4000;

report::HitObservables Simulate(double kinetic_gev, int events, uint64_t seed) {
  // The reference is Geant4 + SimDigital: the model tuned to it (the default follows the
  // beam data, docs/SIMULATION.md "Two models").
  SimConfig c = SimConfigForModel("simdigital");
  c.beam.particle = "pi-";
  c.beam.energy_gev = kinetic_gev + kPionMassGev;
  c.seed = seed;
  c.beam.sigma_cm = 0;        // detector centre = the corner of pads 47/48 in i and j
  c.digitizer.noise_hits_per_event = 0;  // SimDigital adds no noise
  const Geometry g;
  const Simulator sim(c, g);
  report::HitObservables obs(g);
  SimEvent ev;
  SimScratch scratch;
  for (int e = 0; e < events; ++e) {
    sim.Generate(e, &ev, &scratch);
    obs.Add(ev.event);
  }
  return obs;
}

double Relative(double a, double b) { return (a - b) / b; }

// `radial`: whether the radial profile is held to its tolerance (it is printed either way).
void ExpectWithinTolerances(const report::HitObservables& sim,
                            const report::HitObservables& ref, const char* label,
                            bool radial = true) {
  SCOPED_TRACE(label);
  EXPECT_LT(std::fabs(Relative(sim.MeanNhit().value, ref.MeanNhit().value)), 0.05)
      << "mean Nhit " << sim.MeanNhit().value << " vs " << ref.MeanNhit().value;
  EXPECT_LT(std::fabs(Relative(sim.RelativeRmsNhit(), ref.RelativeRmsNhit())), 0.15)
      << "RMS/mean " << sim.RelativeRmsNhit() << " vs " << ref.RelativeRmsNhit();
  EXPECT_LT(std::fabs(sim.ThresholdFraction(2).value - ref.ThresholdFraction(2).value), 0.02)
      << "N2 fraction " << sim.ThresholdFraction(2).value << " vs "
      << ref.ThresholdFraction(2).value;
  EXPECT_LT(std::fabs(sim.ThresholdFraction(3).value - ref.ThresholdFraction(3).value), 0.01)
      << "N3 fraction " << sim.ThresholdFraction(3).value << " vs "
      << ref.ThresholdFraction(3).value;
  EXPECT_LT(std::fabs(Relative(sim.MeanFiredLayers().value, ref.MeanFiredLayers().value)), 0.10)
      << "fired layers " << sim.MeanFiredLayers().value << " vs " << ref.MeanFiredLayers().value;
  EXPECT_LT(std::fabs(Relative(sim.MeanHitLayer().value, ref.MeanHitLayer().value)), 0.10)
      << "mean hit layer " << sim.MeanHitLayer().value << " vs " << ref.MeanHitLayer().value;
  // Radial profile (hits per event per bin) within ±15 % in the bins that hold 95 % of the
  // reference's hits, counted from the axis outwards; the tolerance widened by twice the
  // statistical error of the ratio (both samples), so that a bin is failed by the model, not
  // by the fluctuation of 1000 reference events.
  const auto s = sim.RadialProfile(), r = ref.RadialProfile();
  ASSERT_EQ(s.size(), r.size());
  double total = 0, cumulative = 0;
  for (const auto& m : r) total += m.value;
  std::printf("%s: Nhit %.1f / %.1f, RMS/mean %.3f / %.3f, N2 %.3f / %.3f, N3 %.3f / %.3f, "
              "fired layers %.2f / %.2f, mean layer %.2f / %.2f (sim / reference)\n  radial "
              "sim/reference per bin:",
              label, sim.MeanNhit().value, ref.MeanNhit().value, sim.RelativeRmsNhit(),
              ref.RelativeRmsNhit(), sim.ThresholdFraction(2).value,
              ref.ThresholdFraction(2).value, sim.ThresholdFraction(3).value,
              ref.ThresholdFraction(3).value, sim.MeanFiredLayers().value,
              ref.MeanFiredLayers().value, sim.MeanHitLayer().value, ref.MeanHitLayer().value);
  for (size_t b = 0; b < r.size() && cumulative < 0.95 * total; ++b) {
    cumulative += r[b].value;
    const double ratio = s[b].value / r[b].value;
    const double error = std::hypot(s[b].error / r[b].value, ratio * r[b].error / r[b].value);
    std::printf(" %.2f±%.2f", ratio, error);
    if (!radial) continue;
    EXPECT_LT(std::fabs(ratio - 1.0), 0.15 + 2.0 * error)
        << "radial bin " << b << ": " << s[b].value << " vs " << r[b].value << " (ratio "
        << ratio << " ± " << error << ")";
  }
  std::printf("\n");
}

class ReferenceFidelityTest : public ::testing::TestWithParam<uint64_t> {};

TEST_P(ReferenceFidelityTest, Pion1GeV) {
  uint64_t dropped = 0;
  const report::HitObservables ref = ReadReference("pim1evt1000.slcio", &dropped);
  EXPECT_EQ(ref.events(), 1000);
  // Counts, thresholds and depth hold at 1 GeV; the radial profile does not (too narrow
  // beyond 3 cm: 0.7-0.8 of the reference's; docs/SIMULATION.md, "Known limitations"), so it
  // is printed, not asserted.
  ExpectWithinTolerances(Simulate(1, kEvents, GetParam()), ref, "pi- 1 GeV", /*radial=*/false);
}

TEST_P(ReferenceFidelityTest, Pion5GeV) {
  uint64_t dropped = 0;
  const report::HitObservables ref = ReadReference("pim5evt1000.slcio", &dropped);
  EXPECT_EQ(ref.events(), 1000);
  EXPECT_EQ(dropped, 2u);  // the README of the reference: 2 hits outside 1 … 96
  ExpectWithinTolerances(Simulate(5, kEvents, GetParam()), ref, "pi- 5 GeV");
}

TEST_P(ReferenceFidelityTest, Pion10GeV) {
  uint64_t dropped = 0;
  const report::HitObservables ref = ReadReference("pim10evt1000.slcio", &dropped);
  EXPECT_EQ(ref.events(), 1000);
  EXPECT_EQ(dropped, 7u);
  ExpectWithinTolerances(Simulate(10, kEvents, GetParam()), ref, "pi- 10 GeV");
}

INSTANTIATE_TEST_SUITE_P(Seeds, ReferenceFidelityTest, ::testing::ValuesIn(kSeeds));

}  // namespace
}  // namespace sdhcal
