#include "reco/event_features.h"

#include <algorithm>

namespace sdhcal {

EventFeatures ComputeEventFeatures(const Event& event, const Clusters& clusters,
                                   std::span<const int> track_clusters, int n_tracks,
                                   int shower_start) {
  EventFeatures f;
  f.run = event.run;
  f.event = event.event;
  int by_threshold[3] = {0, 0, 0};
  for (const Hit& h : event.hits) ++by_threshold[std::clamp<int>(h.threshold, 1, 3) - 1];
  f.n1 = by_threshold[0];
  f.n2 = by_threshold[1];
  f.n3 = by_threshold[2];
  f.nhit = static_cast<int>(event.hits.size());
  for (const int c : track_clusters) {
    f.nht1 += clusters[c].n_threshold[0];
    f.nht2 += clusters[c].n_threshold[1];
    f.nht3 += clusters[c].n_threshold[2];
  }
  f.nht = f.nht1 + f.nht2 + f.nht3;
  f.ntracks = n_tracks;
  f.shower_start = shower_start;
  return f;
}

}  // namespace sdhcal
