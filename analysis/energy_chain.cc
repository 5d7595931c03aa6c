#include "analysis/energy_chain.h"

#include "calib/constants.h"

namespace sdhcal::report {

EnergyChainResult ComputeEnergyChain(const calib::FeatureTable& table,
                                     const calib::CalibConfig& base, const ReportConfig& config) {
  EnergyChainResult out;
  calib::CalibConfig c = base;
  c.model = calib::EnergyModel::kStandard;
  out.standard = calib::Calibrate(table, c);
  c.model = calib::EnergyModel::kHtWeighted;
  if (c.start.size() != static_cast<size_t>(calib::NumParameters(c.model))) c.start.clear();
  out.ht = calib::Calibrate(table, c);
  out.report = ComputeEnergyReport(table, out.standard.constants, out.ht.constants, config);
  return out;
}

}  // namespace sdhcal::report
