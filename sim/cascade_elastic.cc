// The elastic channels of the cascade (sim/cascade.h): coherent hadron–nucleus elastic
// scattering and quasi-elastic (single quasi-free hadron–nucleon) collisions, which turn a
// charged hadron without ending its segment, at the rates of sim::CascadeModel
// (docs/SIMULATION.md, "Two models").
#include <algorithm>
#include <cmath>
#include <vector>

#include "sim/cascade.h"
#include "sim/materials.h"
#include "sim/vec3.h"

namespace sdhcal::sim {
namespace {
constexpr double kTwoPi = 6.283185307179586;
}  // namespace

Vec3 Cascade::ElasticDirection(const Vec3& dir, double p_gev, Rng& rng) const {
  // Coherent elastic scattering off the nucleus: |t| (GeV²) ~ exp(−b |t|), b = 14.5 A^0.66,
  // the diffraction term of the GHEISHA parameterisation in Geant4's G4HadronElastic (A ≤ 62;
  // its second, wide term is the quasi-elastic channel, QuasiElastic). Recoil neglected.
  const double b1 = 14.5 * std::pow(model_.elastic_target_a, 0.66);
  const double t_max = 4.0 * p_gev * p_gev;
  const double t = -std::log1p(-rng.Uniform() * -std::expm1(-b1 * t_max)) / b1;
  const double cos_theta = std::clamp(1.0 - t / (2.0 * p_gev * p_gev), -1.0, 1.0);
  return Rotate(dir, cos_theta, kTwoPi * rng.Uniform());
}

bool Cascade::QuasiElastic(Species projectile, double* kinetic_gev, Vec3* dir, const Vec3& pos,
                           Rng& rng, std::vector<Particle>* stack) const {
  // A quasi-free elastic collision with one nucleon at rest: |t| ~ Exp(b) truncated at
  // 4 p*² (by inversion), energy transfer ν = |t| / 2 m_N, the projectile's angle from the
  // two-body kinematics; the struck nucleon recoils with ν less its binding energy.
  const CascadeModel& m = model_;
  const double e = *kinetic_gev;
  const double mass = Mass(projectile);
  const double p_in = std::sqrt(e * (e + 2.0 * mass));
  const double e_in = e + mass;
  const double s_cm = mass * mass + kProtonMass * kProtonMass + 2.0 * e_in * kProtonMass;
  const double p_cm2 = std::max(0.0, (s_cm - (mass + kProtonMass) * (mass + kProtonMass)) *
                                         (s_cm - (mass - kProtonMass) * (mass - kProtonMass)) /
                                         (4.0 * s_cm));
  const double b = m.quasi_elastic_slope;
  const double t = -std::log1p(-rng.Uniform() * -std::expm1(-b * 4.0 * p_cm2)) / b;
  const double nu = t / (2.0 * kProtonMass);
  const double e_out = e - nu;
  if (!(e_out > 0) || !(nu > m.binding_energy_gev)) return false;
  const double p_out = std::sqrt(e_out * (e_out + 2.0 * mass));
  const double cos_theta =
      std::clamp((e_in * (e_out + mass) - mass * mass - 0.5 * t) / (p_in * p_out), -1.0, 1.0);
  const Vec3 dir_out = Rotate(*dir, cos_theta, kTwoPi * rng.Uniform());
  const Vec3 recoil = *dir * p_in - dir_out * p_out;
  const Species struck =
      rng.Uniform() < m.knockon_proton_fraction ? Species::kProton : Species::kNeutron;
  stack->push_back({struck, nu - m.binding_energy_gev, pos, recoil.Unit()});
  *kinetic_gev = e_out;
  *dir = dir_out;
  return true;
}

}  // namespace sdhcal::sim
