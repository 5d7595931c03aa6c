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
  if (acc->row_bins.size() < 2 * static_cast<size_t>(n)) acc->row_bins.resize(2 * n);
  const PointBox box(z, u);
  // Row i's bins: kept, or in one of two scratch rows (so that rows i and i + 1 can be
  // counted together).
  const auto bins_of = [&](int i) {
    return acc->has_point_bins ? acc->point_bins.data() + static_cast<size_t>(i - first) * n
                               : acc->row_bins.data() + static_cast<size_t>((i - first) & 1) * n;
  };
  // Rows with fewer votes than bins in their range list their candidates vote by vote; with
  // AVX-512, a scan of the row 32 bins at a time costs less even there (measured).
  const bool may_list = !UseAvx512();
  const auto lists = [&](const RowBins& r) { return may_list && n < r.hi - r.lo + 1; };
  // After a row's votes: its range and its candidates.
  const auto finish = [&](int i, const RowBins& r) {
    acc->row_lo[i] = static_cast<int16_t>(r.lo);
    acc->row_hi[i] = static_cast<int16_t>(r.hi);
    AppendAtLeast(acc->counts.data() + static_cast<size_t>(i) * nr, r.lo, r.hi, min_votes, i * nr,
                  &acc->hot_bins);
  };
  ForEachRow(
      binning, first, end, z, u, box, bins_of, [&](const RowBins& r) { return !lists(r); },
      [&](int i, const RowBins& r) {
        uint16_t* row = acc->counts.data() + static_cast<size_t>(i) * nr;
        if (lists(r)) {
          acc->row_lo[i] = static_cast<int16_t>(r.lo);
          acc->row_hi[i] = static_cast<int16_t>(r.hi);
          CountRowListing(bins_of(i), n, r.outside > 0, row, min_votes, i * nr, &acc->hot_bins);
          return;
        }
        CountRow(bins_of(i), n, r.outside > 0, row);
        finish(i, r);
      },
      [&](int i, const RowBins& r, const RowBins& next) {
        uint16_t* row = acc->counts.data() + static_cast<size_t>(i) * nr;
        CountTwoRows(bins_of(i), bins_of(i + 1), n, row, row + nr);
        finish(i, r);
        finish(i + 1, next);
      });
}

}  // namespace sdhcal
