// systematics.csv: every variation of the report's systematics at every beam energy.
#pragma once

#include <string>

#include "analysis/energy_report.h"

namespace sdhcal::report {

/// Columns: energy_gev, source, variation, events, ok, then each of kPointQuantityNames
/// (the varied value) and d_<name> (varied − nominal). Rows: variation-major, ascending energy.
std::string SystematicsCsv(const EnergyReport& report);
void WriteSystematicsCsv(const std::string& path, const EnergyReport& report);

}  // namespace sdhcal::report
