// Constants files for report tests whose energies are known by construction: E_std = 0.1 · N1
// and E_ht = 0.1 · N′1 + c · N_HT (all other parameters 0, no linearity correction).
#pragma once

#include "calib/constants.h"
#include "calib/energy_model.h"

namespace sdhcal::testing {

inline calib::CalibrationConstants ToyConstants(calib::EnergyModel model, double c_weight = 0.11) {
  calib::CalibrationConstants c;
  c.model = model;
  c.names = calib::ParameterNames(model);
  const size_t n = c.names.size();
  c.values.assign(n, 0.0);
  c.errors.assign(n, 0.0);
  c.covariance.assign(n * n, 0.0);
  c.values[0] = 0.1;
  if (model == calib::EnergyModel::kHtWeighted) c.values[9] = c_weight;
  return c;
}

}  // namespace sdhcal::testing
