#include "reco/second_transform.h"

namespace sdhcal {

bool ConfirmInZY(const Clusters& clusters, const HoughBinning& binning_zy,
                 const HoughConfig& config, std::vector<int>* track,
                 SecondTransformScratch* s, HoughPeak* peak) {
  s->z.clear();
  s->y.clear();
  for (const int c : *track) {
    s->z.push_back(clusters[c].z_cm);
    s->y.push_back(clusters[c].y_cm);
  }
  FillAccumulator(binning_zy, s->z, s->y, config.min_votes, &s->acc);
  HoughPeak best;
  if (!FindBestBin(s->acc, &best)) return false;
  CollectPeakPoints(s->acc, best, config.collect_rho_bins, nullptr, &s->points);
  for (size_t n = 0; n < s->points.size(); ++n) (*track)[n] = (*track)[s->points[n]];
  track->resize(s->points.size());
  *peak = best;
  return true;
}

}  // namespace sdhcal
