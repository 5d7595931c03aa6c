// Absorber properties and charged-particle interactions with matter: Bethe–Bloch mean energy
// loss, CSDA range tables, and the Highland multiple-scattering width (PDG RPP §34).
// Units: GeV, cm, radians.
#pragma once

#include <vector>

namespace sdhcal::sim {

/// Particle masses in GeV (PDG).
inline constexpr double kElectronMass = 0.000510998950;
inline constexpr double kMuonMass = 0.1056583755;
inline constexpr double kPionMass = 0.13957039;
inline constexpr double kPi0Mass = 0.1349768;
inline constexpr double kProtonMass = 0.93827208816;
inline constexpr double kNeutronMass = 0.93956542052;

/// Absorber material. Defaults are iron (PDG atomic and nuclear properties, Sternheimer
/// density-effect parameters), the SDHCAL plates (SPEC §2).
struct Material {
  double z_over_a = 0.46557;          ///< <Z/A>, mol/g
  double density_g_cm3 = 7.874;       ///< density
  double mean_excitation_ev = 286.0;  ///< I
  double x0_cm = 1.757;               ///< radiation length
  double lambda_i_cm = 16.77;         ///< nuclear interaction length
  double critical_energy_gev = 0.02168;  ///< electron critical energy E_c (PDG, Rossi form)
  double moliere_radius_cm = 1.719;      ///< Molière radius R_M
  int atomic_number = 26;                ///< Z, used by the EM lateral profile
  // Sternheimer density-effect parameters.
  double sternheimer_a = 0.1468;
  double sternheimer_k = 2.9632;
  double sternheimer_x0 = -0.0012;
  double sternheimer_x1 = 3.1531;
  double sternheimer_cbar = 4.2911;
  double sternheimer_delta0 = 0.12;
};

/// Mean ionisation energy loss −dE/dx of a singly charged particle (Bethe–Bloch with the
/// density effect, no shell correction), in GeV per cm of material.
/// `beta_gamma` = p/M > 0, `mass_gev` = M.
double BetheDedx(const Material& m, double beta_gamma, double mass_gev);

/// Mass stopping power in MeV cm²/g (the PDG table unit) — the same quantity as BetheDedx.
double BetheMassStoppingPower(const Material& m, double beta_gamma, double mass_gev);

/// Highland width θ0 of the projected multiple-scattering angle (radians) for a singly
/// charged particle of momentum p (GeV) and velocity beta after x/X0 radiation lengths:
/// θ0 = 13.6 MeV / (β c p) · √(x/X0) · [1 + 0.038 ln(x / (X0 β²))]. Returns 0 for x <= 0.
double HighlandTheta0(double p_gev, double beta, double x_over_x0);

/// CSDA range and dE/dx tables of one particle species in one material, tabulated in
/// ln(βγ). Thread-safe after construction (read-only).
class RangeTable {
 public:
  RangeTable(const Material& m, double mass_gev);

  double mass() const { return mass_; }
  /// CSDA range in cm for kinetic energy T (GeV); 0 below the table.
  double Range(double kinetic_gev) const;
  /// Kinetic energy (GeV) with residual range `range_cm`; 0 when range_cm <= 0.
  double KineticAtRange(double range_cm) const;
  /// −dE/dx in GeV/cm at kinetic energy T.
  double Dedx(double kinetic_gev) const;
  /// −dE/dx divided by its minimum below the minimum-ionising βγ (rising for slow
  /// particles), and 1 above it: the relativistic rise in steel is not the gas's.
  double RelativeDedx(double kinetic_gev) const {
    return kinetic_gev >= t_at_min_ ? 1.0 : Dedx(kinetic_gev) / dedx_min_;
  }
  /// Minimum −dE/dx over βγ in GeV/cm.
  double dedx_min() const { return dedx_min_; }
  /// Kinetic energy (GeV) below which the particle is considered stopped.
  double kinetic_floor() const { return t_floor_; }

 private:
  double LogBetaGamma(double kinetic_gev) const;
  double mass_;
  double u_min_, u_step_;          // grid in u = ln βγ
  std::vector<double> log_range_;  // ln(range / cm) on the grid
  std::vector<double> dedx_;       // GeV/cm on the grid
  double lr_min_ = 0, lr_step_ = 1;  // inverse grid in ln R
  std::vector<double> inverse_u_;    // u at uniformly spaced ln R
  double dedx_min_ = 0;
  double t_floor_ = 0;
  double t_at_min_ = 0;  // kinetic energy of minimum ionisation
};

}  // namespace sdhcal::sim
