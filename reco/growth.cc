#include "reco/growth.h"

#include <algorithm>
#include <bit>
#include <cmath>

#include "reco/kernels/kernels.h"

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
  Clusters copy;
  const ClusterColumns col = Columns(clusters, &copy);
  const kernels::Kernels& k = kernels::Active();
  int added_total = 0;
  const int n_layers = static_cast<int>(clusters.layer_begin.size()) - 1;
  for (int iteration = 0; iteration < config.max_iterations && fit->ok(); ++iteration) {
    const int first = clusters[track->front()].layer, last = clusters[track->back()].layer;
    const int k_lo = std::max(0, first - config.layer_margin);
    const int k_hi = std::min(n_layers - 1, last + config.layer_margin);
    const size_t before = track->size();
    const double limit = InPlaneLimit(*fit, config.max_distance_cm);
    const int c_end = clusters.LayerBegin(k_hi + 1);
    int c = clusters.LayerBegin(k_lo);
    // Eight clusters a test without square root or division (most are far from the line);
    // the few that pass take the exact test, in order. The track's own clusters pass the first
    // test and are most of those: they are left out, found by walking the sorted members
    // alongside (a binary search each cost more, measured).
    size_t member = static_cast<size_t>(
        std::lower_bound(track->begin(), track->begin() + before, c) - track->begin());
    for (; c < c_end; c += 8) {
      const int count = std::min(8, c_end - c);
      uint32_t members = 0;
      for (; member < before && (*track)[member] < c + 8; ++member) {
        members |= 1u << ((*track)[member] - c);
      }
      uint32_t near = k.near_line8(col.x_cm + c, col.y_cm + c, col.z_cm + c, col.n_hits + c,
                                   owner.data() + c, count, fit->x.intercept_cm, fit->x.slope,
                                   fit->y.intercept_cm, fit->y.slope, config.max_cluster_hits,
                                   limit);
      for (near &= ~members; near; near &= near - 1) {
        const int q = c + std::countr_zero(near);
        const Cluster& cl = clusters[q];
        if (DistanceToLine(*fit, cl.x_cm, cl.y_cm, cl.z_cm) <= config.max_distance_cm) {
          track->push_back(q);
        }
      }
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
