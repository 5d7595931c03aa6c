// Range checks for the configs' Validate(): one message format, naming the setting (struct
// field and flag), its valid range and the value given. NaN and ±inf fail every check.
#pragma once

#include <cstdint>
#include <string>

namespace sdhcal {

class RangeCheck {
 public:
  /// `context` starts every message, e.g. "simulation settings".
  explicit RangeCheck(std::string context) : context_(std::move(context)) {}

  /// lo <= value <= hi. `setting` names the field and its flag: "beam.sigma_cm (--beam_sigma)".
  void Closed(double value, double lo, double hi, const std::string& setting) const;
  /// lo < value <= hi.
  void AboveUpTo(double value, double lo, double hi, const std::string& setting) const;
  /// lo <= value <= hi for integers.
  void Int(int64_t value, int64_t lo, int64_t hi, const std::string& setting) const;
  /// Throws with `what` after the context.
  [[noreturn]] void Fail(const std::string& what) const;

 private:
  std::string context_;
};

}  // namespace sdhcal
