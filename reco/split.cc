#include "reco/split.h"

namespace sdhcal {

void SplitAtGaps(const Clusters& clusters, const SplitConfig& config, int min_clusters,
                 std::vector<int>* track, std::vector<std::vector<int>>* pieces) {
  if (!config.enabled) {
    pieces->resize(1);
    (*pieces)[0].swap(*track);
    return;
  }
  const std::vector<int>& t = *track;
  size_t n = 0, begin = 0;
  for (size_t c = 1; c <= t.size(); ++c) {
    const bool cut = c == t.size() ||
                     clusters[t[c]].layer - clusters[t[c - 1]].layer - 1 > config.max_gap_layers;
    if (!cut) continue;
    if (static_cast<int>(c - begin) >= min_clusters) {
      if (pieces->size() <= n) pieces->emplace_back();
      (*pieces)[n++].assign(t.begin() + static_cast<std::ptrdiff_t>(begin),
                            t.begin() + static_cast<std::ptrdiff_t>(c));
    }
    begin = c;
  }
  pieces->resize(n);
}

}  // namespace sdhcal
