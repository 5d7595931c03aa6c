#include "sim/cascade_model.h"

#include <algorithm>
#include <stdexcept>

namespace sdhcal::sim {
namespace {

// 1 mb / 1 b.
constexpr double kMillibarnPerBarn = 1e-3;

// E0 ∫ σ_γN(k) / k² dk over bin b clipped to [.., energy], in mb: σ_b E0 (1/lo − 1/hi).
double BinWeight(const PhotonuclearModel& m, size_t b, double energy_gev) {
  const double lo = m.bin_low_gev[b];
  const double hi = b + 1 < m.bin_low_gev.size() ? std::min(m.bin_low_gev[b + 1], energy_gev)
                                                 : energy_gev;
  if (!(hi > lo)) return 0.0;
  return m.sigma_per_nucleon_mb[b] * energy_gev * (1.0 / lo - 1.0 / hi);
}

}  // namespace

double PhotonuclearMean(const PhotonuclearModel& m, double energy_gev) {
  if (!m.enabled) return 0.0;
  double integral_mb = 0;  // E0 ∫ σ_γN / k² dk, mb per nucleon
  for (size_t b = 0; b < m.bin_low_gev.size(); ++b) integral_mb += BinWeight(m, b, energy_gev);
  return m.track_length_coefficient * (7.0 / 9.0) * m.mass_number * integral_mb *
         kMillibarnPerBarn / m.sigma_pair_barn;
}

double SamplePhotonuclearEnergy(const PhotonuclearModel& m, double energy_gev, double u_bin,
                                double u_k) {
  double total = 0;
  for (size_t b = 0; b < m.bin_low_gev.size(); ++b) total += BinWeight(m, b, energy_gev);
  double target = u_bin * total;
  size_t b = 0;
  for (; b + 1 < m.bin_low_gev.size(); ++b) {
    const double w = BinWeight(m, b, energy_gev);
    if (target < w) break;
    target -= w;
  }
  // Within the bin the spectrum is 1/k²: 1/k is uniform between 1/hi and 1/lo.
  const double lo = m.bin_low_gev[b];
  const double hi = b + 1 < m.bin_low_gev.size() ? std::min(m.bin_low_gev[b + 1], energy_gev)
                                                 : energy_gev;
  const double inv = 1.0 / lo - u_k * (1.0 / lo - 1.0 / hi);
  return std::clamp(1.0 / inv, lo, hi);
}

std::vector<std::string> ModelNames() {
  return {"baseline", "simdigital", "high_multiplicity", "high_pt"};
}

CascadeModel ModelByName(const std::string& name) {
  CascadeModel m;
  m.name = name;
  if (name == "baseline") return m;
  if (name == "simdigital") {
    m.nucleon_elastic_ratio = 0;
    m.pion_elastic_ratio = 0;
    m.quasi_elastic_probability = 0;
    m.mean_pt_gev = 0.5;
    m.pi0_probability = 0.33;
    return m;
  }
  if (name == "high_multiplicity") {
    m.multiplicity_a *= 1.3;
    m.multiplicity_b *= 1.3;
    m.multiplicity_c *= 1.3;
    m.mean_pt_gev *= 0.85;
    return m;
  }
  if (name == "high_pt") {
    m.multiplicity_a *= 0.85;
    m.multiplicity_b *= 0.85;
    m.multiplicity_c *= 0.85;
    m.mean_pt_gev *= 1.4;
    return m;
  }
  std::string known;
  for (const auto& n : ModelNames()) known += (known.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown model '" + name + "' (known: " + known + ")");
}

}  // namespace sdhcal::sim
