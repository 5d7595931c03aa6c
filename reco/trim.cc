#include "reco/trim.h"

#include "reco/growth.h"

namespace sdhcal {

int TrimTrack(const Clusters& clusters, const TrimConfig& config, double pad_pitch_cm,
              std::vector<int>* track, TrackFit* fit) {
  if (!(config.max_distance_cm > 0)) return 0;
  int removed = 0;
  for (int iteration = 0; iteration < config.max_iterations && fit->ok(); ++iteration) {
    size_t kept = 0;
    for (const int c : *track) {
      const Cluster& cl = clusters[c];
      if (DistanceToLine(*fit, cl.x_cm, cl.y_cm, cl.z_cm) <= config.max_distance_cm) {
        (*track)[kept++] = c;
      }
    }
    if (kept == track->size()) break;
    removed += static_cast<int>(track->size() - kept);
    track->resize(kept);
    *fit = FitTrack(clusters, *track, pad_pitch_cm);
  }
  return removed;
}

}  // namespace sdhcal
