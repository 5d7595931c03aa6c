#include "reco/split.h"

namespace sdhcal {
namespace {

// Whether a layer strictly between clusters a and b holds a cluster within the radius of the
// straight line from a to b.
bool ActivityInGap(const Clusters& clusters, const Cluster& a, const Cluster& b, double radius) {
  const double r2 = radius * radius;
  for (int k = a.layer + 1; k < b.layer; ++k) {
    const double f = (static_cast<double>(k) - a.layer) / (b.layer - a.layer);
    const double x = a.x_cm + f * (b.x_cm - a.x_cm), y = a.y_cm + f * (b.y_cm - a.y_cm);
    for (int c = clusters.LayerBegin(k); c < clusters.LayerBegin(k + 1); ++c) {
      const double dx = clusters[c].x_cm - x, dy = clusters[c].y_cm - y;
      if (dx * dx + dy * dy <= r2) return true;
    }
  }
  return false;
}

}  // namespace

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
    bool cut = c == t.size();
    if (!cut) {
      const Cluster& a = clusters[t[c - 1]];
      const Cluster& b = clusters[t[c]];
      const int gap = b.layer - a.layer - 1;
      cut = gap > config.max_gap_layers ||
            (gap >= 1 && ActivityInGap(clusters, a, b, config.activity_radius_cm));
    }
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

bool TakeUnowned(const std::vector<int>& owner, int min_clusters, std::vector<int>* piece) {
  std::erase_if(*piece, [&](int c) { return owner[c] >= 0; });
  return static_cast<int>(piece->size()) >= min_clusters;
}

}  // namespace sdhcal
