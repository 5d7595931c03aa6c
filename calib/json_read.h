// Reading the toolkit's JSON files (the calibration constants, the time-correction curves):
// every failure is an InputError "FILE: /json/pointer: reason" or "FILE:LINE: invalid JSON".
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

namespace sdhcal::calib::json_read {

using Json = nlohmann::ordered_json;

/// |any number| accepted (covariances up to its square): larger ones overflow what is computed.
inline constexpr double kMaxMagnitude = 1e30;
inline constexpr const char* kTooLarge =
    "must be within ±1e30 (an energy computed with it overflows)";

/// Throws InputError "path: /pointer: reason".
[[noreturn]] void Fail(const std::string& path, const std::string& pointer,
                       const std::string& reason);
/// j[key] of the object j at `pointer`; fails when j is no object or key is missing.
const Json& Field(const Json& j, const std::string& pointer, const char* key,
                  const std::string& path);
/// A finite number within ±kMaxMagnitude.
double Number(const Json& j, const std::string& pointer, const char* key, const std::string& path);
int64_t Integer(const Json& j, const std::string& pointer, const char* key,
                const std::string& path);
std::string Text(const Json& j, const std::string& pointer, const char* key,
                 const std::string& path);

/// Parses `text`, turning nlohmann's errors into InputError with the file and line.
Json ParseJsonText(const std::string& text, const std::string& path);

/// The whole of `path`, registered as an input (io/output_transaction.h); refuses a file
/// above `max_bytes` ("far larger than a <what> file").
std::string ReadJsonFile(const std::string& path, const std::string& what, size_t max_bytes);

}  // namespace sdhcal::calib::json_read
