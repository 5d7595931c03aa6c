#include "io/raw_options.h"

#include <filesystem>
#include <stdexcept>

#include "core/config_check.h"
#include "core/printable.h"

namespace sdhcal {
namespace {

std::string Beside(const std::string& geometry, const char* name) {
  return (std::filesystem::path(geometry).parent_path() / name).string();
}

}  // namespace

std::string RawOptions::PadMapPath() const {
  return pad_map.empty() ? Beside(geometry, "hr2_pad_map.csv") : pad_map;
}

std::string RawOptions::AsicShiftPath() const {
  return asic_shift.empty() ? Beside(geometry, "asic_shift.csv") : asic_shift;
}

void RawOptions::Validate() const {
  const RangeCheck r("raw DAQ settings");
  // A folder is no table (issue 35: --raw_geometry=. gave "cannot open pad map"): the flag
  // that named it is named, before the tables beside it are looked for.
  const auto table = [&](const std::string& path, const char* setting) {
    std::error_code ec;
    if (!path.empty() && std::filesystem::is_directory(path, ec)) {
      r.Fail(std::string(setting) + " '" + Printable(path) +
             "' is a folder, not a CSV table file");
    }
  };
  table(geometry, "geometry (--raw_geometry)");
  table(pad_map, "pad_map (--raw_pad_map)");
  table(asic_shift, "asic_shift (--raw_asic_shift)");
  r.Int(layer_offset, -255, 255, "layer_offset (--raw_layer_offset)");
  if (collection.empty()) r.Fail("collection (--raw_collection) is empty");
  trivent.Validate();
  events.Validate();
}

RawLayoutChoice ParseRawLayout(const std::string& text) {
  if (text == "auto") return RawLayoutChoice::kAuto;
  if (text == "xdaq") return RawLayoutChoice::kXdaq;
  if (text == "dimdaq") return RawLayoutChoice::kDimDaq;
  throw std::invalid_argument("--raw_daq='" + Printable(text) + "': expected auto, xdaq or dimdaq");
}

const char* RawLayoutChoiceName(RawLayoutChoice choice) {
  switch (choice) {
    case RawLayoutChoice::kXdaq:
      return "xdaq";
    case RawLayoutChoice::kDimDaq:
      return "dimdaq";
    case RawLayoutChoice::kAuto:
      break;
  }
  return "auto";
}

RawBuilder ParseRawBuilder(const std::string& text) {
  if (text == "trivent") return RawBuilder::kTrivent;
  if (text == "peak") return RawBuilder::kPeak;
  throw std::invalid_argument("--raw_builder='" + Printable(text) + "': expected trivent or peak");
}

const char* RawBuilderName(RawBuilder builder) {
  return builder == RawBuilder::kPeak ? "peak" : "trivent";
}

}  // namespace sdhcal
