#include "sim/materials.h"

#include <algorithm>
#include <cmath>

namespace sdhcal::sim {
namespace {

constexpr double kBetheK = 0.307075;            // 4π N_A r_e² m_e c², MeV mol⁻¹ cm²
constexpr double kElectronMassMev = 0.51099895;  // m_e c²
constexpr double kLn10 = 2.302585092994046;

// Density-effect correction δ(βγ) (Sternheimer parametrisation, PDG RPP §34.2.5).
double DensityEffect(const Material& m, double beta_gamma) {
  const double x = std::log10(beta_gamma);
  if (x >= m.sternheimer_x1) return 2.0 * kLn10 * x - m.sternheimer_cbar;
  if (x >= m.sternheimer_x0) {
    return 2.0 * kLn10 * x - m.sternheimer_cbar +
           m.sternheimer_a * std::pow(m.sternheimer_x1 - x, m.sternheimer_k);
  }
  return m.sternheimer_delta0 * std::pow(10.0, 2.0 * (x - m.sternheimer_x0));
}

// Grid of the range tables: βγ from e^-3.5 ≈ 0.03 to e^12.5 ≈ 2.7e5.
constexpr double kUMin = -3.5, kUMax = 12.5;
constexpr int kGridPoints = 3201;

}  // namespace

double BetheMassStoppingPower(const Material& m, double beta_gamma, double mass_gev) {
  const double bg2 = beta_gamma * beta_gamma;
  const double gamma = std::sqrt(1.0 + bg2);
  const double beta2 = bg2 / (gamma * gamma);
  const double mass_mev = mass_gev * 1000.0;
  const double ratio = kElectronMassMev / mass_mev;
  const double t_max = 2.0 * kElectronMassMev * bg2 / (1.0 + 2.0 * gamma * ratio + ratio * ratio);
  const double i_mev = m.mean_excitation_ev * 1e-6;
  const double log_term = 0.5 * std::log(2.0 * kElectronMassMev * bg2 * t_max / (i_mev * i_mev));
  const double value =
      kBetheK * m.z_over_a / beta2 * (log_term - beta2 - 0.5 * DensityEffect(m, beta_gamma));
  return std::max(value, 0.0);
}

double BetheDedx(const Material& m, double beta_gamma, double mass_gev) {
  return BetheMassStoppingPower(m, beta_gamma, mass_gev) * m.density_g_cm3 * 1e-3;
}

double HighlandTheta0(double p_gev, double beta, double x_over_x0) {
  if (!(x_over_x0 > 0.0) || !(p_gev > 0.0) || !(beta > 0.0)) return 0.0;
  const double correction = 1.0 + 0.038 * std::log(x_over_x0 / (beta * beta));
  return 0.0136 / (beta * p_gev) * std::sqrt(x_over_x0) * std::max(correction, 0.0);
}

RangeTable::RangeTable(const Material& m, double mass_gev) : mass_(mass_gev) {
  u_min_ = kUMin;
  u_step_ = (kUMax - kUMin) / (kGridPoints - 1);
  dedx_.resize(kGridPoints);
  log_range_.resize(kGridPoints);
  for (int n = 0; n < kGridPoints; ++n) {
    dedx_[n] = BetheDedx(m, std::exp(u_min_ + n * u_step_), mass_gev);
  }
  const auto min_it = std::min_element(dedx_.begin(), dedx_.end());
  dedx_min_ = *min_it;
  {
    const double bg = std::exp(u_min_ + (min_it - dedx_.begin()) * u_step_);
    t_at_min_ = mass_gev * (std::sqrt(1.0 + bg * bg) - 1.0);
  }
  // dT/du = M (βγ)² / γ. Below the grid, dE/dx ∝ 1/β² ∝ 1/T, so R(T0) ≈ T0 / (2 dE/dx(T0)).
  auto kinetic = [&](double u) {
    const double bg = std::exp(u);
    return mass_gev * (std::sqrt(1.0 + bg * bg) - 1.0);
  };
  auto integrand = [&](int n) {
    const double bg = std::exp(u_min_ + n * u_step_);
    return mass_gev * bg * bg / std::sqrt(1.0 + bg * bg) / dedx_[n];
  };
  t_floor_ = kinetic(u_min_);
  double range = t_floor_ / (2.0 * dedx_[0]);
  log_range_[0] = std::log(range);
  for (int n = 1; n < kGridPoints; ++n) {
    range += 0.5 * u_step_ * (integrand(n - 1) + integrand(n));
    log_range_[n] = std::log(range);
  }
  // Inverse table u(ln R) on a uniform ln R grid (binary search once per node, at build).
  const int n_inv = 4 * kGridPoints;
  lr_min_ = log_range_.front();
  lr_step_ = (log_range_.back() - lr_min_) / (n_inv - 1);
  inverse_u_.resize(n_inv);
  for (int n = 0; n < n_inv; ++n) {
    const double lr = lr_min_ + n * lr_step_;
    int lo = 0, hi = kGridPoints - 1;
    while (hi - lo > 1) {
      const int mid = (lo + hi) / 2;
      (log_range_[mid] <= lr ? lo : hi) = mid;
    }
    const double f = std::clamp((lr - log_range_[lo]) / (log_range_[lo + 1] - log_range_[lo]),
                                0.0, 1.0);
    inverse_u_[n] = u_min_ + (lo + f) * u_step_;
  }
}

double RangeTable::LogBetaGamma(double kinetic_gev) const {
  const double gamma = 1.0 + kinetic_gev / mass_;
  return 0.5 * std::log(gamma * gamma - 1.0);
}

double RangeTable::Range(double kinetic_gev) const {
  if (!(kinetic_gev > t_floor_)) return 0.0;
  const double pos = (LogBetaGamma(kinetic_gev) - u_min_) / u_step_;
  const int n = std::min(static_cast<int>(pos), kGridPoints - 2);
  const double f = pos - n;
  return std::exp(log_range_[n] + f * (log_range_[n + 1] - log_range_[n]));
}

double RangeTable::KineticAtRange(double range_cm) const {
  if (!(range_cm > 0.0)) return 0.0;
  const double lr = std::log(range_cm);
  if (lr <= lr_min_) return 0.0;
  const double pos = (lr - lr_min_) / lr_step_;
  const int n = std::min(static_cast<int>(pos), static_cast<int>(inverse_u_.size()) - 2);
  const double f = pos - n;
  const double bg = std::exp(inverse_u_[n] + f * (inverse_u_[n + 1] - inverse_u_[n]));
  return mass_ * (std::sqrt(1.0 + bg * bg) - 1.0);
}

double RangeTable::Dedx(double kinetic_gev) const {
  if (!(kinetic_gev > t_floor_)) return dedx_[0];
  const double pos = (LogBetaGamma(kinetic_gev) - u_min_) / u_step_;
  const int n = std::min(static_cast<int>(pos), kGridPoints - 2);
  const double f = pos - n;
  return dedx_[n] + f * (dedx_[n + 1] - dedx_[n]);
}

}  // namespace sdhcal::sim
