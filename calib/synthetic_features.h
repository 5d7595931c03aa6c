// Synthetic features with a known answer, for the calibration tests and bench/calib_bench:
// hit counts that grow with the energy, and a beam energy drawn around a known model's
// prediction, so that a fit must return the model.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "calib/energy_model.h"
#include "calib/feature_table.h"
#include "core/sample_rng.h"

namespace sdhcal::calib::testing {

/// Known coefficients (GeV per hit), x = N / 1000.
inline std::vector<double> TrueStandard() {
  return {0.036, 0.010, -0.002, 0.090, -0.020, 0.010, 0.250, 0.050, -0.010};
}
inline std::vector<double> TrueHt() {
  return {0.034, 0.012, -0.003, 0.085, -0.015, 0.008, 0.240, 0.040, -0.012, 0.045};
}

struct SyntheticConfig {
  EnergyModel model = EnergyModel::kStandard;
  std::vector<double> params = TrueStandard();
  int events = 20000;
  double stochastic = 0.6;  ///< noise σ = stochastic · √E, GeV (so the χ² weights are exact)
  bool discrete_energy = false;  ///< energy_gev = nominal beam energy instead of model + noise
  uint64_t seed = 1;
};

/// Events at nominal energies 10, 20, …, 80 GeV (cycled). Counts: Nhit ≈ 24 E^0.85 with 8 %
/// scatter, threshold fractions that grow with E, ~10 % of hits on tracks.
inline FeatureTable MakeSyntheticTable(const SyntheticConfig& cfg) {
  sdhcal::testing::SampleRng rng(cfg.seed);
  FeatureTable table;
  for (int i = 0; i < cfg.events; ++i) {
    const double e_nom = 10.0 * (1 + i % 8);
    EventFeatures f;
    f.run = 1;
    f.event = static_cast<uint64_t>(i);
    f.particle = "pi-";
    const double n = std::max(20.0, 24 * std::pow(e_nom, 0.85) * (1 + 0.08 * rng.Normal()));
    const double f3 = std::clamp(0.04 + 0.0005 * e_nom + 0.01 * rng.Normal(), 0.005, 0.2);
    const double f2 = std::clamp(0.15 + 0.001 * e_nom + 0.02 * rng.Normal(), 0.02, 0.4);
    f.n3 = static_cast<int>(std::lround(n * f3));
    f.n2 = static_cast<int>(std::lround(n * f2));
    f.n1 = static_cast<int>(std::lround(n)) - f.n2 - f.n3;
    f.nhit = f.n1 + f.n2 + f.n3;
    const double ft = std::clamp(0.1 + 0.03 * rng.Normal(), 0.01, 0.3);
    f.nht1 = static_cast<int>(std::lround(f.n1 * ft));
    f.nht2 = static_cast<int>(std::lround(f.n2 * ft * 0.5));
    f.nht3 = static_cast<int>(std::lround(f.n3 * ft * 0.3));
    f.nht = f.nht1 + f.nht2 + f.nht3;
    f.ntracks = 1 + static_cast<int>(rng.Below(6));
    f.shower_start = static_cast<int>(rng.Below(20));
    const double e_model = EvaluateEnergy(cfg.model, cfg.params, kDefaultNScale, f);
    f.energy_gev = cfg.discrete_energy
                       ? e_nom
                       : e_model + cfg.stochastic * std::sqrt(e_model) * rng.Normal();
    table.rows.push_back(f);
  }
  return table;
}

}  // namespace sdhcal::calib::testing
