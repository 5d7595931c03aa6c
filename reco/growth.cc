#include "reco/growth.h"

#include <algorithm>
#include <cmath>

namespace sdhcal {

double DistanceToLine(const TrackFit& fit, double x_cm, double y_cm, double z_cm) {
  // Line through (a_x, a_y, 0) with direction (b_x, b_y, 1).
  const double px = x_cm - fit.x.intercept_cm, py = y_cm - fit.y.intercept_cm, pz = z_cm;
  const double dx = fit.x.slope, dy = fit.y.slope, dz = 1.0;
  const double cx = py * dz - pz * dy, cy = pz * dx - px * dz, cz = px * dy - py * dx;
  return std::sqrt((cx * cx + cy * cy + cz * cz) / (dx * dx + dy * dy + dz * dz));
}

namespace {

// A point of the plane z whose in-plane offset from the line's crossing, e, has a component
// above this limit is farther than max_distance_cm from the line: its distance is at least
// |e| / |d| for the direction d = (b_x, b_y, 1) (e is perpendicular to the z axis), so
// |e_x| > max · |d| suffices. The relative and absolute margins of 1e-9 are far above the
// rounding of both computations (~1e-15 relative), so only points that DistanceToLine puts
// beyond max_distance_cm are left out, and the result is the same.
double InPlaneLimit(const TrackFit& fit, double max_distance_cm) {
  const double norm = std::sqrt(fit.x.slope * fit.x.slope + fit.y.slope * fit.y.slope + 1.0);
  return max_distance_cm * norm * (1 + 1e-9) + 1e-9;
}

}  // namespace

int GrowTrack(const Clusters& clusters, const GrowthConfig& config, double pad_pitch_cm,
              std::span<const int> owner, std::vector<int>* track, TrackFit* fit) {
  if (!config.enabled || track->empty()) return 0;
  int added_total = 0;
  const int n_layers = static_cast<int>(clusters.layer_begin.size()) - 1;
  for (int iteration = 0; iteration < config.max_iterations && fit->ok(); ++iteration) {
    const int first = clusters[track->front()].layer, last = clusters[track->back()].layer;
    const int k_lo = std::max(0, first - config.layer_margin);
    const int k_hi = std::min(n_layers - 1, last + config.layer_margin);
    const size_t before = track->size();
    const double limit = InPlaneLimit(*fit, config.max_distance_cm);
    for (int c = clusters.LayerBegin(k_lo); c < clusters.LayerBegin(k_hi + 1); ++c) {
      // Most clusters are far from the line: a test without square root or division first,
      // all conditions in one branch (each alone would mispredict).
      const Cluster& cl = clusters[c];
      const bool maybe = (owner[c] < 0) & (cl.n_hits <= config.max_cluster_hits) &
                         (std::abs(cl.x_cm - fit->x.At(cl.z_cm)) <= limit) &
                         (std::abs(cl.y_cm - fit->y.At(cl.z_cm)) <= limit);
      if (!maybe) continue;
      if (DistanceToLine(*fit, cl.x_cm, cl.y_cm, cl.z_cm) > config.max_distance_cm) continue;
      // The original members are sorted; binary search them (new ones are appended).
      if (std::binary_search(track->begin(), track->begin() + before, c)) continue;
      track->push_back(c);
    }
    const int added = static_cast<int>(track->size() - before);
    if (added == 0) break;
    std::inplace_merge(track->begin(), track->begin() + before, track->end());
    added_total += added;
    *fit = FitTrack(clusters, *track, pad_pitch_cm);
  }
  return added_total;
}

}  // namespace sdhcal
