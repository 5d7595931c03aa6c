#include "calib/json_read.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "io/input_error.h"
#include "io/output_transaction.h"

namespace sdhcal::calib::json_read {

// Locates a failure inside the document: "file: /pointer: reason".
[[noreturn]] void Fail(const std::string& path, const std::string& pointer,
                       const std::string& reason) {
  throw InputError::At(path, pointer.empty() ? "/" : pointer, reason);
}

const Json& Field(const Json& j, const std::string& pointer, const char* key,
                  const std::string& path) {
  if (!j.is_object()) Fail(path, pointer, "expected an object");
  auto it = j.find(key);
  if (it == j.end()) Fail(path, pointer + "/" + key, "missing");
  return *it;
}

double Number(const Json& j, const std::string& pointer, const char* key,
              const std::string& path) {
  const Json& v = Field(j, pointer, key, path);
  if (!v.is_number()) Fail(path, pointer + "/" + key, "expected a number");
  const double d = v.get<double>();
  if (!std::isfinite(d)) Fail(path, pointer + "/" + key, "must be finite");
  if (std::fabs(d) > kMaxMagnitude) Fail(path, pointer + "/" + key, kTooLarge);
  return d;
}

int64_t Integer(const Json& j, const std::string& pointer, const char* key,
                const std::string& path) {
  const Json& v = Field(j, pointer, key, path);
  if (!v.is_number_integer()) Fail(path, pointer + "/" + key, "expected an integer");
  return v.get<int64_t>();
}

std::string Text(const Json& j, const std::string& pointer, const char* key,
                 const std::string& path) {
  const Json& v = Field(j, pointer, key, path);
  if (!v.is_string()) Fail(path, pointer + "/" + key, "expected a string");
  return v.get<std::string>();
}

// Parses `text`, turning nlohmann's errors into InputError with the file and line.
Json ParseJsonText(const std::string& text, const std::string& path) {
  try {
    return Json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    const size_t byte = std::min<size_t>(e.byte == 0 ? 0 : e.byte - 1, text.size());
    long line = 1;
    for (size_t b = 0; b < byte; ++b) line += text[b] == '\n';
    std::string reason = e.what();
    const auto colon = reason.find(": ");  // drop nlohmann's "[json.exception...] parse error at ...:"
    if (colon != std::string::npos) reason = reason.substr(colon + 2);
    throw InputError::AtLine(path, line, "invalid JSON: " + reason);
  } catch (const nlohmann::json::exception& e) {
    // E.g. out_of_range 406 "number overflow parsing '1e999'": no byte offset is given, so
    // locate the quoted token in the text.
    std::string reason = e.what();
    const auto bracket = reason.find("] ");
    if (bracket != std::string::npos) reason = reason.substr(bracket + 2);
    long line = 0;
    const size_t q0 = reason.find('\''), q1 = reason.rfind('\'');
    if (q0 != std::string::npos && q1 > q0 + 1) {
      const size_t at = text.find(reason.substr(q0 + 1, q1 - q0 - 1));
      if (at != std::string::npos) line = 1 + std::count(text.begin(), text.begin() + at, '\n');
    }
    if (line > 0) throw InputError::AtLine(path, line, "invalid JSON: " + reason);
    throw InputError(path + ": invalid JSON: " + reason);
  }
}

std::string ReadJsonFile(const std::string& path, const std::string& what, size_t max_bytes) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open " + what + " file");
  RegisterInput(path);
  // The whole file is parsed in memory: refuse anything far larger than such a file.
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  if (size > static_cast<std::streamoff>(max_bytes)) {
    throw InputError(path + ": " + std::to_string(size) + " bytes: far larger than a " + what +
                     " file (limit " + std::to_string(max_bytes) + " bytes)");
  }
  in.seekg(0, std::ios::beg);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

}  // namespace sdhcal::calib::json_read
