#include "reco/second_transform.h"

#include <algorithm>
#include <bit>
#include <cstdlib>
#include <stdexcept>

#include "reco/hough_accumulator.h"

namespace sdhcal {

bool ConfirmInZY(const Clusters& clusters, const HoughBinning& binning_zy,
                 const HoughConfig& config, std::vector<int>* track, SecondTransformScratch* s,
                 HoughPeak* peak) {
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

namespace {

// The fullest bin of one θ′ row over the points whose bits are set in `members` (ties: the
// lowest bin), counted in `count` (all zero on entry and on return).
void BestBinOfRow(const int16_t* bins, const uint64_t* members, int point_words, const int* pts,
                  uint16_t* count, int* row_best, int* row_bin) {
  uint32_t best = 0;
  for (int k = 0; k < point_words; ++k) {
    for (uint64_t b = members[k]; b; b &= b - 1) {
      // The fullest bin as count << 16 | (0xFFFF − bin): a max without branches.
      const int bin = bins[pts[k * 64 + std::countr_zero(b)]];
      const uint32_t c = ++count[bin];
      best = std::max(best, c << 16 | (0xFFFFu - static_cast<uint32_t>(bin)));
    }
  }
  *row_best = static_cast<int>(best >> 16);
  *row_bin = static_cast<int>(0xFFFFu - (best & 0xFFFFu));
  for (int k = 0; k < point_words; ++k) {
    for (uint64_t b = members[k]; b; b &= b - 1) {
      count[bins[pts[k * 64 + std::countr_zero(b)]]] = 0;
    }
  }
}

}  // namespace

bool ConfirmInZYIndexed(const ZyIndex& x, const HoughConfig& config, std::vector<int>* points,
                        SecondTransformScratch* s, HoughPeak* peak) {
  const int votes = config.min_votes;
  if (votes < x.min_votes) {
    throw std::invalid_argument("ConfirmInZYIndexed: index built for a higher min_votes");
  }
  const int m = static_cast<int>(points->size());
  if (m < votes || votes < 1) return false;
  const int* pts = points->data();
  const int words = x.words;
  const int lanes = ZyIndex::kClasses * words;  // lane k · words + w: label k, word w
  // 1. Per θ′ sample and label, whether at least `votes` of the points lie in hot bins of
  // that label (a bin holding ≥ votes points needs ≥ votes of one label).
  const kernels::Kernels& k = kernels::Active();
  s->at_least.resize(lanes);
  k.count_at_least(x.hot.data(), lanes, pts, m, votes, &s->planes, s->at_least.data());
  if (s->count.size() != static_cast<size_t>(x.n_rho)) s->count.assign(x.n_rho, 0);
  uint16_t* count = s->count.data();
  // Per surviving sample of one word, the points whose bin is hot there (a bit per point).
  const int point_words = (m + 63) / 64;
  s->row_points.resize(static_cast<size_t>(64) * point_words);
  uint64_t* row_points = s->row_points.data();
  int best_row = -1, best_bin = 0, best_count = votes - 1;
  for (int w = 0; w < words; ++w) {
    // 2. Samples where some label has ≥ votes points. No other sample can reach votes.
    uint64_t rows = 0;
    for (int label = 0; label < ZyIndex::kClasses; ++label) {
      rows |= s->at_least[label * words + w];
    }
    if (!rows) continue;
    // 3. Transpose: for each surviving sample, its hot points of the labels that reached
    // votes there (a bin of another label holds fewer than votes of the points).
    k.hot_points_of_rows(x.hot.data(), words, pts, m, s->at_least.data(), w, rows, row_points);
    // 4. Exact counts of those bins of each surviving sample (all their points are among
    // the ones taken), in increasing θ′ so that the lowest θ′ wins ties as in ConfirmInZY.
    for (uint64_t left = rows; left; left &= left - 1) {
      const int r = std::countr_zero(left);
      const int row = w * 64 + r;
      const int16_t* bins = x.bins.data() + static_cast<size_t>(row) * x.n_points;
      int row_best = 0, row_bin = 0;
      BestBinOfRow(bins, row_points + r * point_words, point_words, pts, count, &row_best,
                   &row_bin);
      if (row_best > best_count) {
        best_count = row_best;
        best_row = row;
        best_bin = row_bin;
      }
    }
  }
  if (best_row < 0) return false;
  // 5. The points within ±collect_rho_bins of the best bin (all points, hot or not).
  const int16_t* bins = x.bins.data() + static_cast<size_t>(best_row) * x.n_points;
  int kept = 0;
  for (int q = 0; q < m; ++q) {
    const int b = bins[pts[q]];
    if (b != kRhoOutside && std::abs(b - best_bin) <= config.collect_rho_bins) {
      (*points)[kept++] = pts[q];
    }
  }
  points->resize(kept);
  *peak = {x.first_theta + best_row, best_bin, best_count};
  return true;
}

}  // namespace sdhcal
