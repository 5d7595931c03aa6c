#include "reco/second_transform.h"

#include <cstdlib>

namespace sdhcal {

bool ConfirmInZY(const Clusters& clusters, const HoughBinning& binning_zy,
                 const HoughConfig& config, std::vector<int>* track,
                 SecondTransformScratch* s, HoughPeak* peak) {
  const int m = static_cast<int>(track->size());
  const int nr = binning_zy.n_rho();
  s->z.resize(m);
  s->y.resize(m);
  s->bins.resize(m);
  if (s->count.size() != static_cast<size_t>(nr)) s->count.assign(nr, 0);
  for (int p = 0; p < m; ++p) {
    s->z[p] = clusters[(*track)[p]].z_cm;
    s->y[p] = clusters[(*track)[p]].y_cm;
  }
  const double* cs = binning_zy.cos_theta().data();
  const double* sn = binning_zy.sin_theta().data();
  const double rho_min = binning_zy.rho_min(), inv = binning_zy.inv_rho_bin();
  int best_theta = -1, best_bin = 0, best_count = 0;
  uint16_t* count = s->count.data();
  int* bins = s->bins.data();
  for (int i = binning_zy.first_theta(); i < binning_zy.end_theta(); ++i) {
    for (int p = 0; p < m; ++p) {
      bins[p] = HoughBinning::FloorToBin((s->z[p] * cs[i] + s->y[p] * sn[i] - rho_min) * inv);
    }
    int row_best = 0, row_bin = 0;
    for (int p = 0; p < m; ++p) {
      const int b = bins[p];
      if (b < 0 || b >= nr) continue;
      const int c = ++count[b];
      if (c > row_best || (c == row_best && b < row_bin)) {
        row_best = c;
        row_bin = b;
      }
    }
    for (int p = 0; p < m; ++p) {
      if (bins[p] >= 0 && bins[p] < nr) count[bins[p]] = 0;
    }
    if (row_best > best_count) {
      best_count = row_best;
      best_theta = i;
      best_bin = row_bin;
    }
  }
  if (best_theta < 0 || best_count < config.min_votes) return false;
  int kept = 0;
  for (int p = 0; p < m; ++p) {
    const int b = binning_zy.RhoBin(best_theta, s->z[p], s->y[p]);
    if (b >= 0 && b < nr && std::abs(b - best_bin) <= config.collect_rho_bins) {
      (*track)[kept++] = (*track)[p];
    }
  }
  track->resize(kept);
  *peak = {best_theta, best_bin, best_count};
  return true;
}

}  // namespace sdhcal
