// Parameters of the fast hadronic cascade and the named parameter sets ("models") that
// `--model=NAME` selects, so that samples can be compared the way the paper compares
// Geant4 physics lists (paper §4). Energies in GeV, lengths in cm.
#pragma once

#include <string>
#include <vector>

namespace sdhcal::sim {

/// Photonuclear interactions of the photons of an electromagnetic shower (the hadrons they
/// make are what gives an electron shower a track segment; docs/SIMULATION.md, "Hadrons in
/// electromagnetic showers"). The shower itself stays the parameterised GFlash profile; the
/// expected number of γA interactions with photon energy k in [k_min, E0] is
///   N = c_γ · (7/9) / σ_pair · A · E0 ∫ σ_γN(k) / k² dk,
/// from Rossi's approximation-B photon track length c_γ X0 E0 / k² dk (Rossi, "High-Energy
/// Particles", 1952; PDG RPP "Passage of particles through matter", EM cascades) times the
/// interaction probability per X0 of photon path, n σ_γA X0 = (7/9) σ_γA / σ_pair with the
/// high-energy pair cross-section σ_pair = (7/9) A / (N_A X0) (PDG RPP, §"Energy loss by
/// photons"). σ_γN(k) is the photoabsorption cross-section per nucleon, piecewise constant.
struct PhotonuclearModel {
  bool enabled = true;
  /// c_γ: photon track length per (X0 E0 / k²), approximation B (Rossi 1952; PDG RPP).
  double track_length_coefficient = 0.572;
  /// Mass number of the absorber (iron, PDG atomic and nuclear properties).
  double mass_number = 55.845;
  /// Pair-production cross-section per atom at high energy, barn: (7/9) A / (N_A X0) with
  /// X0 = 13.84 g/cm² for iron (PDG) gives 5.21 b.
  double sigma_pair_barn = 5.21;
  /// Lower edge of each bin of photon energy k (GeV), and σ_γA / A in that bin (mb per
  /// nucleon), up to the next edge (the last bin to E0). The nuclear photoabsorption
  /// cross-section per nucleon is nearly independent of A from the pion threshold to 1 GeV
  /// (the "universal curve": Ahrens, Nucl. Phys. A446 (1985) 229c; Bianchi et al., Phys. Rev.
  /// C 54 (1996) 1688; Effenberger et al., nucl-th/9607005): the Δ(1232) peak, broadened in
  /// nuclei, about 0.45 mb near k = 0.32 GeV, rising from about 0.1 mb at 0.2 GeV; the higher
  /// resonances washed out, about 0.2 mb at 0.6–1 GeV and below the free nucleon's
  /// (Bianchi et al. 1996); about 0.14 mb over 1–2 GeV where shadowing sets in (Bianchi et
  /// al., Phys. Rev. C 60 (1999) 064616, SAPHIR); above 2 GeV σ_γp ≈ 0.12 mb (PDG "Plots of
  /// cross sections", total γp) shadowed as σ_γA = A^0.91 σ_γp (Caldwell et al., Phys. Rev.
  /// Lett. 42 (1979) 553; Bauer et al., Rev. Mod. Phys. 50 (1978) 261), i.e.
  /// 0.12 · A^−0.09 = 0.0836 mb per nucleon for iron. Each bin holds the curve's average
  /// weighted with the 1/k² photon spectrum (0.30 mb over 0.2–0.4 GeV, 0.25 mb over
  /// 0.4–1 GeV), read off these curves to about ±20 %. Below 0.2 GeV (giant dipole
  /// resonance, quasi-deuteron) the products are slow nucleons that cross a gap or two at
  /// most: not modelled.
  std::vector<double> bin_low_gev = {0.2, 0.4, 1.0, 2.0};
  std::vector<double> sigma_per_nucleon_mb = {0.30, 0.25, 0.14, 0.0836};
};

/// The expected number of photonuclear interactions in one shower of energy `energy_gev`
/// (the Poisson mean above); 0 when disabled or below the first bin.
double PhotonuclearMean(const PhotonuclearModel& m, double energy_gev);
/// Draws a photon energy k from σ_γN(k) / k² on [k_min, energy_gev] given two uniform
/// numbers in [0, 1); needs PhotonuclearMean(m, energy_gev) > 0.
double SamplePhotonuclearEnergy(const PhotonuclearModel& m, double energy_gev, double u_bin,
                                double u_k);

struct CascadeModel {
  std::string name = "baseline";
  // --- Interaction lengths.
  /// Charged-pion inelastic length over λ_I. PDG iron gives 20.42 cm / 16.77 cm ≈ 1.22; 1.05
  /// reproduces the longitudinal profile of the Geant4 + SimDigital reference, whose layers
  /// also hold glass, PCB and cassette material (docs/SIMULATION.md, tuning record).
  double pion_lambda_factor = 1.05;
  /// Nucleon inelastic length over λ_I.
  double nucleon_lambda_factor = 1.0;
  // --- Hadron–nucleus elastic scattering (charged pions and protons; neutrons' directions do
  // not matter here). Rate as σ_el / σ_inel, so the inelastic length above is unchanged.
  /// Nucleons: λ_I / λ_T − 1 for iron, 131.9 / 83.3 − 1 (PDG, nuclear interaction and
  /// collision lengths). 0 disables elastic scattering.
  double nucleon_elastic_ratio = 0.58;
  /// Charged pions: the nucleon ratio times the pion-to-nucleon ratio of the same quantity
  /// where PDG lists both (0.80; an estimate, iron's pion collision length is not used here).
  double pion_elastic_ratio = 0.47;
  /// Target mass number for the momentum-transfer distribution (iron).
  double elastic_target_a = 55.85;
  // --- Quasi-elastic (single quasi-free hadron–nucleon elastic) collisions: a share of the
  // elastic ratios above (PDG's collision length counts elastic and quasi-elastic, its
  // interaction length neither), in units of σ_inel. The projectile scatters off one nucleon
  // and goes on with nearly all its energy at a t-channel angle; the struck nucleon recoils.
  // Estimate (Glauber picture, π or p on iron at ~1 GeV): a third of the collisions hold a
  // single hadron–nucleon collision, about half of those elastic.
  double quasi_elastic_probability = 0.16;
  /// Slope b of dσ/dt ∝ exp(−b|t|) of the hadron–nucleon elastic scattering, GeV⁻² (πN and
  /// NN elastic at a few GeV/c: 6–8).
  double quasi_elastic_slope = 7.0;
  // --- Meson production in an inelastic interaction with available energy E.
  /// Mean number of produced mesons (π±, π0, besides the leading particle):
  /// n = a + b ln(E/GeV) + c ln²(E/GeV).
  double multiplicity_a = 0.3;
  double multiplicity_b = 0.6;
  double multiplicity_c = 0.45;
  /// Probability that a produced meson is a π0 (isospin: about 1/3).
  double pi0_probability = 0.38;
  /// Leading-particle energy fraction ~ Beta(alpha, beta) (mean alpha / (alpha + beta)).
  double leading_alpha = 0.8;
  double leading_beta = 3.2;
  /// Probability that a charged-pion projectile's leading particle is a π0 (charge exchange).
  double charge_exchange_probability = 0.08;
  /// Mean transverse momentum of produced particles, GeV (p_T ~ p_T exp(−2 p_T / <p_T>)).
  /// 0.35 GeV, the typical ⟨p_T⟩ of pions produced at these energies (PDG RPP, "Plots of
  /// cross sections and related quantities"), gives the real 80 GeV run's track content
  /// (docs/SIMULATION.md, "Two models"); the "simdigital" model keeps 0.5 GeV.
  double mean_pt_gev = 0.35;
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
  // --- Hadron production by the photons of EM showers.
  PhotonuclearModel photonuclear;
};

/// The named models: "baseline" (the default, following the SDHCAL's 2012 beam data),
/// "simdigital" (the parameters tuned to the Geant4 + SimDigital reference: no elastic
/// scattering, ⟨p_T⟩ = 0.5 GeV), and two variations of the baseline, "high_multiplicity" (30 %
/// more secondaries, softer p_T) and "high_pt" (fewer secondaries, 40 % larger p_T). Throws
/// std::invalid_argument for an unknown name, listing the known ones. The digitiser and
/// EM-shower settings of each model are in SimConfigForModel (sim/simulator.h).
CascadeModel ModelByName(const std::string& name);
/// Names accepted by ModelByName.
std::vector<std::string> ModelNames();

}  // namespace sdhcal::sim
