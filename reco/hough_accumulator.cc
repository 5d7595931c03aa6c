#include "reco/hough_accumulator.h"

#include <algorithm>
#include <cstring>

namespace sdhcal {

void FillAccumulator(const HoughBinning& binning, std::span<const double> z,
                     std::span<const double> u, HoughAccumulator* acc) {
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
  // A row's range is what the next fill clears and what FindPeaks scans (with AVX-512 a scan
  // of the range costs less than listing the bins that reach min_votes, measured).
  const auto finish = [&](int i, const RowBins& r) {
    acc->row_lo[i] = static_cast<int16_t>(r.lo);
    acc->row_hi[i] = static_cast<int16_t>(r.hi);
  };
  ForEachRow(
      binning, first, end, z, u, box, bins_of, [](const RowBins&) { return true; },
      [&](int i, const RowBins& r) {
        CountRow(bins_of(i), n, r.outside > 0, acc->counts.data() + static_cast<size_t>(i) * nr);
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
