#include "sim/cascade_model.h"

#include <stdexcept>

namespace sdhcal::sim {

std::vector<std::string> ModelNames() { return {"baseline", "high_multiplicity", "high_pt"}; }

CascadeModel ModelByName(const std::string& name) {
  CascadeModel m;
  m.name = name;
  if (name == "baseline") return m;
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
