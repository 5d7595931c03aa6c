#include "reco/observables.h"

#include <algorithm>
#include <cmath>

namespace sdhcal {

namespace {

// The sums of the current layer stay in registers while the hits stay in it (they come layer
// by layer): the same additions in the same order, without a store and a reload of each sum
// per hit. hit(o) is the o-th hit to add.
template <typename HitAt>
void SumLayers(size_t n, HitAt hit, const Geometry& geometry, LayerProfile* p) {
  int layer = -1, hits = 0;
  double sum_x = 0, sum_y = 0;
  const auto flush = [&] {
    if (layer < 0) return;
    p->hits[layer] = hits;
    p->sum_x_cm[layer] = sum_x;
    p->sum_y_cm[layer] = sum_y;
  };
  for (size_t o = 0; o < n; ++o) {
    const Hit& h = hit(o);
    if (h.k >= geometry.n_layers) continue;
    if (h.k != layer) {
      flush();
      layer = h.k;
      hits = p->hits[layer];
      sum_x = p->sum_x_cm[layer];
      sum_y = p->sum_y_cm[layer];
    }
    ++hits;
    sum_x += geometry.X(h.i);
    sum_y += geometry.Y(h.j);
  }
  flush();
}

}  // namespace

void BuildLayerProfile(const Event& event, const int* order, const Geometry& geometry,
                       LayerProfile* p) {
  p->hits.assign(geometry.n_layers, 0);
  p->sum_x_cm.assign(geometry.n_layers, 0.0);
  p->sum_y_cm.assign(geometry.n_layers, 0.0);
  const Hit* hits = event.hits.data();
  if (order) {
    SumLayers(event.hits.size(), [&](size_t o) -> const Hit& { return hits[order[o]]; }, geometry, p);
  } else {
    SumLayers(event.hits.size(), [&](size_t o) -> const Hit& { return hits[o]; }, geometry, p);
  }
}

IncomingDirection FitIncomingDirection(const LayerProfile& p, const Geometry& geometry,
                                       int fit_layers) {
  double s = 0, sz = 0, szz = 0, sx = 0, szx = 0, sy = 0, szy = 0;
  int used = 0;
  for (int k = 0; k < static_cast<int>(p.hits.size()) && used < fit_layers; ++k) {
    if (p.hits[k] == 0) continue;
    ++used;
    const double z = geometry.Z(k), x = p.sum_x_cm[k] / p.hits[k], y = p.sum_y_cm[k] / p.hits[k];
    s += 1;
    sz += z;
    szz += z * z;
    sx += x;
    szx += z * x;
    sy += y;
    szy += z * y;
  }
  IncomingDirection d;
  const double det = s * szz - sz * sz;
  if (used < 2 || !(det > 0)) return d;
  d.dx_dz = (s * szx - sz * sx) / det;
  d.dy_dz = (s * szy - sz * sy) / det;
  d.ok = true;
  return d;
}

int ShowerStart(const LayerProfile& p, const ObservablesConfig& config) {
  const int n = static_cast<int>(p.hits.size());
  int run = 0;
  for (int k = 0; k < n; ++k) {
    run = p.hits[k] >= config.shower_start_min_hits ? run + 1 : 0;
    if (run >= config.shower_start_layers) return k - config.shower_start_layers + 1;
  }
  return -1;
}

double AngleBetweenSlopes(double sx1, double sy1, double sx2, double sy2) {
  const double dot = sx1 * sx2 + sy1 * sy2 + 1.0;
  const double n1 = std::sqrt(sx1 * sx1 + sy1 * sy1 + 1.0);
  const double n2 = std::sqrt(sx2 * sx2 + sy2 * sy2 + 1.0);
  return std::acos(std::clamp(std::abs(dot) / (n1 * n2), 0.0, 1.0));
}

void ComputeTrackObservables(const Clusters& clusters, std::span<const int> ids,
                             const IncomingDirection& incoming, const Geometry& geometry,
                             const ObservablesConfig& config, Track* t) {
  t->n_clusters = static_cast<int>(ids.size());
  t->n_hits = 0;
  t->first_layer = ids.empty() ? 0 : clusters[ids.front()].layer;
  t->last_layer = ids.empty() ? 0 : clusters[ids.back()].layer;
  for (const int id : ids) {
    t->n_hits += clusters[id].n_hits;
    t->first_layer = std::min(t->first_layer, clusters[id].layer);
    t->last_layer = std::max(t->last_layer, clusters[id].layer);
  }
  // Most upstream to most downstream cluster; with several clusters in an end layer, the
  // largest such distance.
  double len2 = 0;
  for (const int a : ids) {
    if (clusters[a].layer != t->first_layer) continue;
    for (const int b : ids) {
      if (clusters[b].layer != t->last_layer) continue;
      const double dx = clusters[b].x_cm - clusters[a].x_cm;
      const double dy = clusters[b].y_cm - clusters[a].y_cm;
      const double dz = clusters[b].z_cm - clusters[a].z_cm;
      len2 = std::max(len2, dx * dx + dy * dy + dz * dz);
    }
  }
  t->length_cm = std::sqrt(len2);
  t->length_lambda =
      t->length_cm * (geometry.absorber_cm / geometry.layer_pitch_cm) / geometry.lambda_i_cm;
  t->angle_rad = AngleBetweenSlopes(t->fit.x.slope, t->fit.y.slope, incoming.dx_dz, incoming.dy_dz);
  t->incoming = t->first_layer <= config.incoming_max_first_layer &&
                t->angle_rad <= config.incoming_max_angle_rad;
}

}  // namespace sdhcal
