#include "report/energy_chain.h"

#include <filesystem>

#include "calib/constants.h"

namespace sdhcal::report {

EnergyChainResult RunEnergyChain(const calib::FeatureTable& table, const calib::CalibConfig& base,
                                 const ReportConfig& config, const std::string& output_dir) {
  EnergyChainResult out;
  calib::CalibConfig c = base;
  c.model = calib::EnergyModel::kStandard;
  out.standard = calib::Calibrate(table, c);
  c.model = calib::EnergyModel::kHtWeighted;
  if (c.start.size() != static_cast<size_t>(calib::NumParameters(c.model))) c.start.clear();
  out.ht = calib::Calibrate(table, c);
  std::filesystem::create_directories(output_dir);
  const std::filesystem::path dir(output_dir);
  calib::WriteConstantsJson((dir / "constants_standard.json").string(), out.standard.constants);
  calib::WriteConstantsJson((dir / "constants_ht.json").string(), out.ht.constants);
  out.report = WriteReport(table, out.standard.constants, out.ht.constants, config, output_dir);
  return out;
}

}  // namespace sdhcal::report
