// Text forms of the per-layer list settings, shared by the command lines, the run metadata
// and the efficiency counts: "K:E,..." per-layer efficiencies (sim) and "K:A,..." dead ASICs
// (sim, reco's efficiency maps, report).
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
