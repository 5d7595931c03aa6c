#include "reco/trim.h"

#include "reco/growth.h"

namespace sdhcal {
namespace {

// Drops the clusters farther than max_distance_cm from the line, refitting, until stable.
int TrimByDistance(const Clusters& clusters, const TrimConfig& config, double pad_pitch_cm,
                   std::vector<int>* track, TrackFit* fit) {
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

// End trimming: the first and last clusters with more than end_max_hits hits, up to
// end_max_clusters from each end, never leaving fewer than min_clusters, and not at an end on
// a face of the detector. Returns how many were
// dropped (the fit is not redone).
int TrimEnds(const Clusters& clusters, const TrimConfig& config, int min_clusters, int last_layer,
             std::vector<int>* track) {
  std::vector<int>& t = *track;
  size_t front = 0, back = t.size();
  auto room = [&] { return static_cast<int>(back - front) > min_clusters; };
  const bool at_front_face = !t.empty() && clusters[t.front()].layer == 0;
  const bool at_back_face = !t.empty() && clusters[t.back()].layer == last_layer;
  while (!at_front_face && room() && static_cast<int>(front) < config.end_max_clusters &&
         clusters[t[front]].n_hits > config.end_max_hits) {
    ++front;
  }
  while (!at_back_face && room() && static_cast<int>(t.size() - back) < config.end_max_clusters &&
         clusters[t[back - 1]].n_hits > config.end_max_hits) {
    --back;
  }
  const int removed = static_cast<int>(front + (t.size() - back));
  t.erase(t.begin() + static_cast<std::ptrdiff_t>(back), t.end());
  t.erase(t.begin(), t.begin() + static_cast<std::ptrdiff_t>(front));
  return removed;
}

}  // namespace

int TrimTrack(const Clusters& clusters, const TrimConfig& config, double pad_pitch_cm,
              std::vector<int>* track, TrackFit* fit, int min_clusters, int last_layer) {
  int removed = 0;
  if (config.max_distance_cm > 0) {
    removed += TrimByDistance(clusters, config, pad_pitch_cm, track, fit);
  }
  if (config.end_max_hits > 0 && fit->ok()) {
    const int ends = TrimEnds(clusters, config, min_clusters, last_layer, track);
    if (ends > 0) *fit = FitTrack(clusters, *track, pad_pitch_cm);
    removed += ends;
  }
  return removed;
}

}  // namespace sdhcal
