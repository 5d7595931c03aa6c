// Energy loss, range and multiple scattering in iron against PDG reference values.
#include "sim/materials.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/geometry.h"
#include "sim/transport.h"

namespace sdhcal::sim {
namespace {

// Muon CSDA ranges in iron, g/cm² (PDG / Groom et al. muon tables, Fe: T = 10 MeV … 1 GeV).
struct MuonRange {
  double t_mev, range_g_cm2;
};
constexpr MuonRange kMuonIron[] = {{10.0, 1.030},  {20.0, 3.434},  {50.0, 15.54},
                                   {100.0, 43.77}, {200.0, 109.8}, {1000.0, 640.1}};

double BetaGamma(double t, double m) {
  const double g = 1.0 + t / m;
  return std::sqrt(g * g - 1.0);
}

TEST(MaterialsTest, MinimumIonisationOfIronIsPdgValue) {
  const Material fe;
  double min_dedx = 1e9;
  for (double u = -1; u < 4; u += 0.001) {
    min_dedx = std::min(min_dedx, BetheMassStoppingPower(fe, std::exp(u), kMuonMass));
  }
  EXPECT_NEAR(min_dedx, 1.451, 0.015);  // PDG: 1.451 MeV cm²/g
}

TEST(MaterialsTest, MuonRangesMatchPdgTable) {
  const Material fe;
  const RangeTable table(fe, kMuonMass);
  for (const auto& r : kMuonIron) {
    const double range_cm = r.range_g_cm2 / fe.density_g_cm3;
    EXPECT_NEAR(table.Range(r.t_mev * 1e-3), range_cm, 0.03 * range_cm) << r.t_mev << " MeV";
  }
}

TEST(MaterialsTest, StoppingProtonRangeScalesFromTheMuonTable) {
  // At equal βγ the CSDA range scales with the mass: a proton with the βγ of a 100 MeV
  // muon (T_p = 613 MeV) ranges M_p/M_μ times further.
  const Material fe;
  const RangeTable proton(fe, kProtonMass);
  for (const auto& r : kMuonIron) {
    const double bg = BetaGamma(r.t_mev * 1e-3, kMuonMass);
    const double t_p = kProtonMass * (std::sqrt(1.0 + bg * bg) - 1.0);
    const double expected = r.range_g_cm2 * kProtonMass / kMuonMass / fe.density_g_cm3;
    EXPECT_NEAR(proton.Range(t_p), expected, 0.03 * expected) << "T_p=" << t_p;
  }
  // Inverse table consistency.
  for (double t : {0.05, 0.2, 1.0, 5.0}) {
    EXPECT_NEAR(proton.KineticAtRange(proton.Range(t)), t, 1e-4 * t);
  }
}

TEST(MaterialsTest, HighlandWidthKnownValue) {
  // 1 GeV/c muon through 2 cm of iron: x/X0 = 1.1383, β = 0.99446.
  const double beta = 1.0 / std::sqrt(1.0 + kMuonMass * kMuonMass);
  const double x = 2.0 / 1.757;
  const double expected =
      0.0136 / beta * std::sqrt(x) * (1.0 + 0.038 * std::log(x / (beta * beta)));
  EXPECT_NEAR(expected, 0.014669, 2e-6);
  EXPECT_NEAR(HighlandTheta0(1.0, beta, x), 0.014669, 2e-6);
  EXPECT_EQ(HighlandTheta0(1.0, beta, 0.0), 0.0);
  // θ0 ∝ 1/p at fixed β ≈ 1.
  EXPECT_NEAR(HighlandTheta0(10.0, 1.0, x) * 10.0, HighlandTheta0(1.0, 1.0, x), 1e-12);
}

TEST(TransportTest, ScatteringAngleAfterOneLayerHasHighlandWidth) {
  Geometry g;
  g.n_layers = 2;  // gap 0 at z = 0, gap 1 at z = pitch; one absorber between them
  const Material fe;
  const RangeTable muon(fe, kMuonMass);
  TransportContext ctx;
  ctx.geometry = &g;
  ctx.material = &fe;
  ctx.range = &muon;
  const double t = 2.0;  // GeV kinetic
  Rng rng(11);
  std::vector<GapCrossing> crossings;
  double s2 = 0;
  const int n = 20000;
  for (int e = 0; e < n; ++e) {
    crossings.clear();
    const TransportResult r = TransportCharged(ctx, {50, 50, 0}, {0, 0, 1}, t, 0, rng, &crossings);
    ASSERT_EQ(r.fate, Fate::kEscaped);
    ASSERT_EQ(crossings.size(), 1u);
    const double ax = std::atan2(r.dir.x, r.dir.z);
    s2 += ax * ax;
  }
  const double p = std::sqrt(t * (t + 2 * kMuonMass));
  const double theta0 = HighlandTheta0(p, p / (t + kMuonMass), g.absorber_cm / g.x0_cm);
  EXPECT_NEAR(std::sqrt(s2 / n), theta0, 0.03 * theta0);
}

TEST(TransportTest, StoppingProtonRangesOutWithRisingIonisation) {
  Geometry g;  // 48 layers
  const Material fe;
  const RangeTable proton(fe, kProtonMass);
  TransportContext ctx;
  ctx.geometry = &g;
  ctx.material = &fe;
  ctx.range = &proton;
  ctx.multiple_scattering = false;
  Rng rng(5);
  std::vector<GapCrossing> crossings;
  const double t = 0.4;  // 400 MeV: CSDA range ≈ 19 cm of steel, about 9 gaps
  const TransportResult r = TransportCharged(ctx, {50, 50, 0}, {0, 0, 1}, t, 0, rng, &crossings);
  EXPECT_EQ(r.fate, Fate::kStopped);
  const double steel_path = r.end.z * g.absorber_cm / g.layer_pitch_cm;
  EXPECT_NEAR(steel_path, proton.Range(t), 0.002 * proton.Range(t));
  ASSERT_GE(crossings.size(), 5u);
  EXPECT_EQ(static_cast<int>(crossings.size()), static_cast<int>(r.end.z / g.layer_pitch_cm));
  // Ionisation grows towards the end of the range (Bragg rise).
  for (size_t c = 1; c < crossings.size(); ++c) {
    EXPECT_GT(crossings[c].ionisation, crossings[c - 1].ionisation);
  }
  EXPECT_GT(crossings.back().ionisation, 2.0f);
  EXPECT_LT(crossings.front().ionisation, 1.6f);
}

}  // namespace
}  // namespace sdhcal::sim
