#include "reco/isolation.h"

#include "reco/kernels/kernels.h"

namespace sdhcal {

void SelectIsolated(const Clusters& clusters, const IsolationConfig& config,
                    std::vector<int>* candidates) {
  candidates->clear();
  Clusters copy;
  const ClusterColumns col = Columns(clusters, &copy);
  const kernels::Kernels& k = kernels::Active();
  const int n_layers = static_cast<int>(clusters.layer_begin.size()) - 1;
  for (int layer = 0; layer < n_layers; ++layer) {
    // A cluster's neighbours are the other clusters of its layer.
    const int begin = clusters.layer_begin[layer], end = clusters.layer_begin[layer + 1];
    if (begin == end) continue;
    k.isolated_in_layer(col.x_cm + begin, col.y_cm + begin, col.n_hits + begin, end - begin,
                        config.max_hits, config.half_window_cm, config.max_neighbours,
                        config.dense_neighbour_hits, begin, candidates);
  }
}

}  // namespace sdhcal
