#include "reco/track_fit.h"

#include <bitset>

namespace sdhcal {
namespace {

struct Sums {
  double s = 0, sz = 0, su = 0, szz = 0, szu = 0;
  void Add(double w, double z, double u) {
    s += w;
    sz += w * z;
    su += w * u;
    szz += w * z * z;
    szu += w * z * u;
  }
};

}  // namespace

TrackFit FitTrack(const Clusters& clusters, std::span<const int> ids, double pad_pitch_cm) {
  TrackFit fit;
  std::bitset<256> layers;
  Sums sx, sy;
  const double pitch2 = pad_pitch_cm * pad_pitch_cm;
  for (const int id : ids) {
    const Cluster& c = clusters[id];
    layers.set(c.layer & 255);
    sx.Add(12.0 / (c.size_i * c.size_i * pitch2), c.z_cm, c.x_cm);
    sy.Add(12.0 / (c.size_j * c.size_j * pitch2), c.z_cm, c.y_cm);
  }
  fit.n_layers = static_cast<int>(layers.count());
  auto solve = [&](const Sums& s, LineFit* line) {
    const double det = s.s * s.szz - s.sz * s.sz;
    line->ndf = fit.n_layers - 2;
    if (fit.n_layers < 2 || !(det > 1e-12 * s.s * s.szz)) return;
    line->slope = (s.s * s.szu - s.sz * s.su) / det;
    line->intercept_cm = (s.szz * s.su - s.sz * s.szu) / det;
    line->ok = true;
  };
  solve(sx, &fit.x);
  solve(sy, &fit.y);
  for (const int id : ids) {
    const Cluster& c = clusters[id];
    const double rx = c.x_cm - fit.x.At(c.z_cm), ry = c.y_cm - fit.y.At(c.z_cm);
    fit.x.chi2 += rx * rx * 12.0 / (c.size_i * c.size_i * pitch2);
    fit.y.chi2 += ry * ry * 12.0 / (c.size_j * c.size_j * pitch2);
  }
  return fit;
}

}  // namespace sdhcal
