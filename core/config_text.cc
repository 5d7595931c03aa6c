#include "core/config_text.h"

#include <charconv>
#include <stdexcept>
#include <string_view>

#include "core/event.h"

namespace sdhcal {
namespace {

std::vector<std::string_view> Items(const std::string& text) {
  std::vector<std::string_view> out;
  std::string_view rest(text);
  while (!rest.empty()) {
    const size_t comma = rest.find(',');
    std::string_view item = rest.substr(0, comma);
    while (!item.empty() && (item.front() == ' ' || item.front() == '\t')) item.remove_prefix(1);
    while (!item.empty() && (item.back() == ' ' || item.back() == '\t')) item.remove_suffix(1);
    if (!item.empty()) out.push_back(item);
    if (comma == std::string_view::npos) break;
    rest.remove_prefix(comma + 1);
  }
  return out;
}

template <typename T>
bool Parse(std::string_view s, T* out) {
  if (s.empty()) return false;
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), *out);
  return ec == std::errc() && p == s.data() + s.size();
}

template <typename V>
std::vector<std::pair<int, V>> ParsePairs(const std::string& text, const char* what) {
  std::vector<std::pair<int, V>> out;
  for (std::string_view item : Items(text)) {
    const size_t colon = item.find(':');
    int k = 0;
    V v{};
    if (colon == std::string_view::npos || !Parse(item.substr(0, colon), &k) ||
        !Parse(item.substr(colon + 1), &v)) {
      throw std::invalid_argument(std::string(what) + ": bad item '" + std::string(item) +
                                  "' (expected LAYER:VALUE)");
    }
    out.emplace_back(k, v);
  }
  return out;
}

// "K:V,K:V,...", each value written by `text`.
template <typename V, typename Text>
std::string FormatPairs(const std::vector<std::pair<int, V>>& list, Text text) {
  std::string out;
  for (const auto& [k, v] : list) {
    if (!out.empty()) out += ',';
    out += std::to_string(k);
    out += ':';
    out += text(v);
  }
  return out;
}

}  // namespace

std::vector<std::pair<int, double>> ParseLayerEfficiencies(const std::string& text) {
  return ParsePairs<double>(text, "layer efficiency");
}

std::vector<std::pair<int, int>> ParseDeadAsics(const std::string& text) {
  return ParsePairs<int>(text, "dead ASICs");
}

std::string FormatLayerEfficiencies(const std::vector<std::pair<int, double>>& list) {
  return FormatPairs(list, [](double e) { return FormatDouble(e); });
}

std::string FormatDeadAsics(const std::vector<std::pair<int, int>>& list) {
  return FormatPairs(list, [](int a) { return std::to_string(a); });
}

}  // namespace sdhcal
