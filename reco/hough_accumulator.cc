#include "reco/hough_accumulator.h"

#include <algorithm>
#include <cstring>

#include "core/simd_level.h"

namespace sdhcal {

void FillAccumulator(const HoughBinning& binning, std::span<const double> z,
                     std::span<const double> u, int min_votes, HoughAccumulator* acc) {
  const int nt = binning.n_theta(), nr = binning.n_rho();
  const int first = binning.first_theta(), end = binning.end_theta();
  if (acc->n_theta != nt || acc->n_rho != nr ||
      acc->counts.size() != static_cast<size_t>(nt) * nr ||
      acc->row_lo.size() != static_cast<size_t>(nt)) {
    acc->n_theta = nt;
    acc->n_rho = nr;
    acc->counts.assign(static_cast<size_t>(nt) * nr, 0);
    acc->row_lo.assign(nt, 0);
    acc->row_hi.assign(nt, -1);
  } else {
    // Clear what the previous fill touched (a track's points span a few ρ bins per row).
    for (int i = 0; i < nt; ++i) {
      if (acc->row_lo[i] > acc->row_hi[i]) continue;
      std::memset(acc->counts.data() + static_cast<size_t>(i) * nr + acc->row_lo[i], 0,
                  sizeof(uint16_t) * (acc->row_hi[i] - acc->row_lo[i] + 1));
      acc->row_lo[i] = 0;
      acc->row_hi[i] = -1;
    }
  }
  acc->first_theta = first;
  acc->end_theta = end;
  acc->min_votes = min_votes;
  acc->hot_bins.clear();
  const int n = static_cast<int>(z.size());
  acc->n_points = n;
  acc->has_point_bins = n <= HoughAccumulator::kMaxStoredPoints;
  if (n == 0) return;
  const size_t stored = acc->has_point_bins ? static_cast<size_t>(end - first) * n : 0;
  if (acc->point_bins.size() < stored) acc->point_bins.resize(stored);
  if (acc->row_bins.size() < static_cast<size_t>(n)) acc->row_bins.resize(n);
  const PointBox box(z, u);
  for (int i = first; i < end; ++i) {
    // The row's bins and their range (one vectorised pass), its votes, its candidates.
    int16_t* bins = acc->has_point_bins
                        ? acc->point_bins.data() + static_cast<size_t>(i - first) * n
                        : acc->row_bins.data();
    uint16_t* row = acc->counts.data() + static_cast<size_t>(i) * nr;
    const RowBins r = RhoBinsAtTheta(binning, i, z, u, bins, &box);
    if (r.lo > r.hi) continue;
    acc->row_lo[i] = static_cast<int16_t>(r.lo);
    acc->row_hi[i] = static_cast<int16_t>(r.hi);
    // Sparse rows list their candidates vote by vote; with AVX-512, a scan of the row 32
    // bins at a time costs less even there (measured).
    if (n < r.hi - r.lo + 1 && !UseAvx512()) {
      CountRowListing(bins, n, r.outside > 0, row, min_votes, i * nr, &acc->hot_bins);
    } else {
      CountRow(bins, n, r.outside > 0, row);
      AppendAtLeast(row, r.lo, r.hi, min_votes, i * nr, &acc->hot_bins);
    }
  }
}

}  // namespace sdhcal
