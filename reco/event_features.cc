#include "reco/event_features.h"

#include <algorithm>

namespace sdhcal {

EventFeatures ComputeEventFeatures(const Event& event, const Clusters& clusters,
                                   std::span<const int> track_clusters, int n_tracks,
                                   int shower_start) {
  EventFeatures f;
  f.run = event.run;
  f.event = event.event;
  // Thresholds count as clamp(t, 1, 3). Counted in registers, not by incrementing a table
  // entry per hit (most hits share one threshold: each increment would wait for the last).
  int n2 = 0, n3 = 0;
  for (const Hit& h : event.hits) {
    n2 += h.threshold == 2;
    n3 += h.threshold >= 3;
  }
  f.nhit = static_cast<int>(event.hits.size());
  f.n1 = f.nhit - n2 - n3;
  f.n2 = n2;
  f.n3 = n3;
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
