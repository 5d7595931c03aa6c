// Text forms of the simulation's list settings, shared by the command line and the run
// metadata: "K:E,..." per-layer efficiencies and "K:A,..." dead ASICs.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace sdhcal {

/// Parses "K:E,K:E,..." (layer 0-based, efficiency). Throws std::invalid_argument naming the
/// bad item. The empty string gives an empty list.
std::vector<std::pair<int, double>> ParseLayerEfficiencies(const std::string& text);
/// Parses "K:A,K:A,..." (layer, ASIC index within the layer, both 0-based).
std::vector<std::pair<int, int>> ParseDeadAsics(const std::string& text);

std::string FormatLayerEfficiencies(const std::vector<std::pair<int, double>>& list);
std::string FormatDeadAsics(const std::vector<std::pair<int, int>>& list);

}  // namespace sdhcal
