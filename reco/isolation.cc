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
      // Branch-free over the layer (the window test is data-dependent and would
      // mispredict): count the other clusters in the square, note any dense one.
      int neighbours = 0;
      bool dense = false;
      for (int d = begin; d < end; ++d) {
        const Cluster& b = clusters[d];
        const bool in = (d != c) & (std::abs(b.x_cm - a.x_cm) < config.half_window_cm) &
                        (std::abs(b.y_cm - a.y_cm) < config.half_window_cm);
        neighbours += in;
        dense |= in & (b.n_hits > config.dense_neighbour_hits);
      }
      const bool isolated = neighbours <= config.max_neighbours && !dense;
      if (isolated) candidates->push_back(c);
    }
  }
}

}  // namespace sdhcal
