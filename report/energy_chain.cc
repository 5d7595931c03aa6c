#include "report/energy_chain.h"

#include <filesystem>

#include "calib/constants.h"
#include "report/energy_report.h"

namespace sdhcal::report {

EnergyChainResult RunEnergyChain(const calib::FeatureTable& table, const calib::CalibConfig& base,
                                 const ReportConfig& config, const std::string& output_dir) {
  EnergyChainResult out = ComputeEnergyChain(table, base, config);
  std::filesystem::create_directories(output_dir);
  const std::filesystem::path dir(output_dir);
  calib::WriteConstantsJson((dir / "constants_standard.json").string(), out.standard.constants);
  calib::WriteConstantsJson((dir / "constants_ht.json").string(), out.ht.constants);
  WriteReportFiles(out.report, table, out.standard.constants, out.ht.constants, config,
                   output_dir);
  return out;
}

}  // namespace sdhcal::report
