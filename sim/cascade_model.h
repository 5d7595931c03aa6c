// Parameters of the fast hadronic cascade and the named parameter sets ("models") that
// `--model=NAME` selects, so that samples can be compared the way the paper compares
// Geant4 physics lists (paper §4). Energies in GeV, lengths in cm.
#pragma once

#include <string>
#include <vector>

namespace sdhcal::sim {

struct CascadeModel {
  std::string name = "baseline";
  // --- Interaction lengths.
  /// Charged-pion inelastic length over λ_I. PDG iron gives 20.42 cm / 16.77 cm ≈ 1.22; 1.05
  /// reproduces the longitudinal profile of the Geant4 + SimDigital reference, whose layers
  /// also hold glass, PCB and cassette material (docs/SIMULATION.md, tuning record).
  double pion_lambda_factor = 1.05;
  /// Nucleon inelastic length over λ_I.
  double nucleon_lambda_factor = 1.0;
  // --- Meson production in an inelastic interaction with available energy E.
  /// Mean number of produced mesons (π±, π0, besides the leading particle):
  /// n = a + b ln(E/GeV) + c ln²(E/GeV).
  double multiplicity_a = 0.3;
  double multiplicity_b = 0.6;
  double multiplicity_c = 0.45;
  /// Probability that a produced meson is a π0 (isospin: about 1/3).
  double pi0_probability = 0.33;
  /// Leading-particle energy fraction ~ Beta(alpha, beta) (mean alpha / (alpha + beta)).
  double leading_alpha = 0.8;
  double leading_beta = 3.2;
  /// Probability that a charged-pion projectile's leading particle is a π0 (charge exchange).
  double charge_exchange_probability = 0.08;
  /// Mean transverse momentum of produced particles, GeV (p_T ~ p_T exp(−2 p_T / <p_T>)).
  double mean_pt_gev = 0.5;
  /// Below this available energy an interaction produces no mesons, only nuclear break-up.
  double meson_threshold_gev = 0.3;
  // --- Nuclear break-up.
  /// Intranuclear-cascade (knock-on) nucleons: mean count k0 + k1 ln(1 + E/GeV), exponential
  /// kinetic-energy spectrum, emitted at large angles (cos θ = 2 u^forward − 1).
  double knockon_k0 = 6.0;
  double knockon_k1 = 3.0;
  double knockon_mean_gev = 0.12;
  double knockon_forward = 0.6;
  /// Fraction of knock-on nucleons that are protons (Z/A of iron).
  double knockon_proton_fraction = 0.46;
  /// Largest fraction of the available energy that goes into knock-on nucleons.
  double knockon_energy_fraction_max = 0.5;
  /// Evaporation neutrons: mean count e0 + e1 ln(1 + E/GeV), mean kinetic energy.
  double evaporation_e0 = 4.0;
  double evaporation_e1 = 2.0;
  double evaporation_mean_gev = 0.0025;
  /// Binding energy lost per emitted nucleon (invisible), GeV.
  double binding_energy_gev = 0.008;
  // --- Neutrons.
  /// Neutrons above this kinetic energy interact again as hadrons; below, they only make
  /// sparse isolated hits (capture and de-excitation photons, Compton electrons).
  double neutron_cascade_cut_gev = 0.1;
  /// Mean number of sparse hits (single gap crossings) per slow neutron (0.2 and 17 cm: the
  /// far radial tail of the Geant4 + SimDigital reference at 5 GeV).
  double neutron_sparse_hits = 0.2;
  /// Mean distance from the neutron's origin to a sparse hit, cm.
  double neutron_sparse_distance_cm = 17.0;
  // --- Tracking.
  /// Charged hadrons below this kinetic energy are not tracked (range ≪ 1 mm).
  double charged_cut_gev = 0.002;
  /// Photons below this energy make no shower.
  double photon_cut_gev = 0.001;
  /// Safety cap on the number of particles followed per event.
  int max_particles = 200000;
};

/// The named models: "baseline", "high_multiplicity" (30 % more secondaries, softer p_T) and
/// "high_pt" (fewer secondaries, 40 % larger p_T). Throws std::invalid_argument for an
/// unknown name, listing the known ones.
CascadeModel ModelByName(const std::string& name);
/// Names accepted by ModelByName.
std::vector<std::string> ModelNames();

}  // namespace sdhcal::sim
