#include "core/event.h"

#include <charconv>
#include <stdexcept>

namespace sdhcal {

void RunMetadata::Set(std::string_view key, std::string_view value) {
  for (auto& [k, v] : entries_) {
    if (k == key) {
      v = std::string(value);
      return;
    }
  }
  entries_.emplace_back(std::string(key), std::string(value));
}

const std::string* RunMetadata::Find(std::string_view key) const {
  for (const auto& [k, v] : entries_) {
    if (k == key) return &v;
  }
  return nullptr;
}

std::string RunMetadata::Get(std::string_view key, std::string_view fallback) const {
  const std::string* v = Find(key);
  return v ? *v : std::string(fallback);
}

int64_t RunMetadata::GetInt(std::string_view key, int64_t fallback) const {
  const std::string* v = Find(key);
  if (!v) return fallback;
  int64_t out = 0;
  auto [p, ec] = std::from_chars(v->data(), v->data() + v->size(), out);
  if (ec != std::errc() || p != v->data() + v->size()) {
    throw std::runtime_error("metadata key '" + std::string(key) + "': '" + *v +
                             "' is not an integer");
  }
  return out;
}

double RunMetadata::GetDouble(std::string_view key, double fallback) const {
  const std::string* v = Find(key);
  if (!v) return fallback;
  double out = 0;
  auto [p, ec] = std::from_chars(v->data(), v->data() + v->size(), out);
  if (ec != std::errc() || p != v->data() + v->size()) {
    throw std::runtime_error("metadata key '" + std::string(key) + "': '" + *v +
                             "' is not a number");
  }
  return out;
}

std::string FormatDouble(double v) {
  char buf[64];
  auto [p, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, p);
}

}  // namespace sdhcal
