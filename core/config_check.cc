#include "core/config_check.h"

#include <cmath>
#include <stdexcept>

#include "core/event.h"

namespace sdhcal {

void RangeCheck::Fail(const std::string& what) const {
  throw std::invalid_argument(context_ + ": " + what);
}

void RangeCheck::Closed(double value, double lo, double hi, const std::string& setting) const {
  if (std::isfinite(value) && value >= lo && value <= hi) return;
  Fail(setting + " must be in [" + FormatDouble(lo) + ", " + FormatDouble(hi) + "], got " +
       FormatDouble(value));
}

void RangeCheck::AboveUpTo(double value, double lo, double hi, const std::string& setting) const {
  if (std::isfinite(value) && value > lo && value <= hi) return;
  Fail(setting + " must be in (" + FormatDouble(lo) + ", " + FormatDouble(hi) + "], got " +
       FormatDouble(value));
}

void RangeCheck::Int(int64_t value, int64_t lo, int64_t hi, const std::string& setting) const {
  if (value >= lo && value <= hi) return;
  Fail(setting + " must be in " + std::to_string(lo) + " … " + std::to_string(hi) + ", got " +
       std::to_string(value));
}

}  // namespace sdhcal
