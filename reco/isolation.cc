#include "reco/isolation.h"

#include <cmath>

namespace sdhcal {

void SelectIsolated(const Clusters& clusters, const IsolationConfig& config,
                    std::vector<int>* candidates) {
  candidates->clear();
  const int n_layers = static_cast<int>(clusters.layer_begin.size()) - 1;
  for (int k = 0; k < n_layers; ++k) {
    const int begin = clusters.layer_begin[k], end = clusters.layer_begin[k + 1];
    for (int c = begin; c < end; ++c) {
      const Cluster& a = clusters[c];
      if (a.n_hits > config.max_hits) continue;
      int neighbours = 0;
      bool isolated = true;
      for (int d = begin; d < end && isolated; ++d) {
        if (d == c) continue;
        const Cluster& b = clusters[d];
        if (std::abs(b.x_cm - a.x_cm) >= config.half_window_cm ||
            std::abs(b.y_cm - a.y_cm) >= config.half_window_cm) {
          continue;
        }
        if (++neighbours > config.max_neighbours || b.n_hits > config.dense_neighbour_hits) {
          isolated = false;
        }
      }
      if (isolated) candidates->push_back(c);
    }
  }
}

}  // namespace sdhcal
