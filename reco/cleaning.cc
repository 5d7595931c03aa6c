#include "reco/cleaning.h"

#include <cstdlib>

namespace sdhcal {
namespace {

// Removal marks are stored in place as −id − 1, so a pass needs no extra buffer.
int Decode(int v) { return v >= 0 ? v : -v - 1; }

}  // namespace

bool CleanTrack(const Clusters& clusters, const CleaningConfig& config, std::vector<int>* track) {
  std::vector<int>& t = *track;
  bool changed = true;
  while (changed && !t.empty()) {
    changed = false;
    const size_t n = t.size();
    // Judge every cluster against the same set (order-independent), marking removals.
    for (size_t a = 0; a < n; ++a) {
      const int ka = clusters[Decode(t[a])].layer;
      int neighbours = 0;
      for (size_t b = 0; b < n && neighbours < config.min_neighbours; ++b) {
        if (a == b) continue;
        const int dk = std::abs(clusters[Decode(t[b])].layer - ka);
        if (dk <= config.layer_window && (dk > 0 || config.count_same_layer)) ++neighbours;
      }
      if (neighbours < config.min_neighbours) {
        t[a] = -t[a] - 1;
        changed = true;
      }
    }
    size_t kept = 0;
    for (size_t a = 0; a < n; ++a) {
      if (t[a] >= 0) t[kept++] = t[a];
    }
    t.resize(kept);
  }
  return static_cast<int>(t.size()) >= config.min_clusters;
}

}  // namespace sdhcal
