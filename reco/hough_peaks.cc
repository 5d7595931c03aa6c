#include "reco/hough_peaks.h"

#include <algorithm>
#include <cstdlib>

namespace sdhcal {

void FindPeaks(const HoughAccumulator& acc, std::vector<HoughPeak>* peaks) {
  peaks->clear();
  const int nr = acc.n_rho;
  for (const int flat : acc.hot_bins) {
    const int i = flat / nr, b = flat % nr;
    const int count = acc.counts[flat];
    bool is_max = true;
    for (int di = -1; di <= 1 && is_max; ++di) {
      for (int db = -1; db <= 1; ++db) {
        if (di == 0 && db == 0) continue;
        const int other = acc.Count(i + di, b + db);
        const int other_flat = (i + di) * nr + (b + db);
        if (other > count || (other == count && other_flat < flat)) {
          is_max = false;
          break;
        }
      }
    }
    if (is_max) peaks->push_back({i, b, count});
  }
  std::sort(peaks->begin(), peaks->end(), [nr](const HoughPeak& a, const HoughPeak& b) {
    if (a.votes != b.votes) return a.votes > b.votes;
    return a.theta_index * nr + a.rho_bin < b.theta_index * nr + b.rho_bin;
  });
}

bool FindBestBin(const HoughAccumulator& acc, HoughPeak* best) {
  int best_flat = -1, best_count = 0;
  for (const int flat : acc.hot_bins) {
    const int count = acc.counts[flat];
    if (count > best_count || (count == best_count && flat < best_flat)) {
      best_count = count;
      best_flat = flat;
    }
  }
  if (best_flat < 0) return false;
  *best = {best_flat / acc.n_rho, best_flat % acc.n_rho, best_count};
  return true;
}

void CollectPeakPoints(const HoughAccumulator& acc, const HoughPeak& peak, int collect_rho_bins,
                       const uint8_t* skip, std::vector<int>* points) {
  points->clear();
  for (int p = 0; p < acc.n_points; ++p) {
    if (skip && skip[p]) continue;
    const int b = acc.PointBin(p, peak.theta_index);
    if (b != HoughAccumulator::kOutside && std::abs(b - peak.rho_bin) <= collect_rho_bins) {
      points->push_back(p);
    }
  }
}

}  // namespace sdhcal
