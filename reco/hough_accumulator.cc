#include "reco/hough_accumulator.h"

#include <algorithm>

namespace sdhcal {

void FillAccumulator(const HoughBinning& binning, std::span<const double> z,
                     std::span<const double> u, int min_votes, HoughAccumulator* acc) {
  const int nt = binning.n_theta(), nr = binning.n_rho();
  const int first = binning.first_theta(), end = binning.end_theta();
  if (acc->n_theta != nt || acc->n_rho != nr ||
      acc->counts.size() != static_cast<size_t>(nt) * nr) {
    acc->n_theta = nt;
    acc->n_rho = nr;
    acc->counts.assign(static_cast<size_t>(nt) * nr, 0);
    acc->n_points = 0;
  } else {
    // Sparse clear of the previous fill (its θ range and points).
    for (int p = 0; p < acc->n_points; ++p) {
      const int16_t* row = &acc->point_bins[static_cast<size_t>(p) * nt];
      for (int i = acc->first_theta; i < acc->end_theta; ++i) {
        if (row[i] != HoughAccumulator::kOutside) acc->counts[static_cast<size_t>(i) * nr + row[i]] = 0;
      }
    }
  }
  acc->first_theta = first;
  acc->end_theta = end;
  acc->hot_bins.clear();
  const int n = static_cast<int>(z.size());
  acc->n_points = n;
  if (acc->point_bins.size() < static_cast<size_t>(n) * nt) {
    acc->point_bins.resize(static_cast<size_t>(n) * nt);
  }
  const double* cs = binning.cos_theta().data();
  const double* sn = binning.sin_theta().data();
  const double rho_min = binning.rho_min(), inv = binning.inv_rho_bin();
  uint16_t* counts = acc->counts.data();
  for (int p = 0; p < n; ++p) {
    int16_t* row = &acc->point_bins[static_cast<size_t>(p) * nt];
    const double zp = z[p], up = u[p];
    // Bins first (a vectorisable loop), then the scattered increments.
    for (int i = first; i < end; ++i) {
      const int b = HoughBinning::FloorToBin((zp * cs[i] + up * sn[i] - rho_min) * inv);
      row[i] = static_cast<int16_t>((b >= 0 && b < nr) ? b : HoughAccumulator::kOutside);
    }
    for (int i = first; i < end; ++i) {
      if (row[i] == HoughAccumulator::kOutside) continue;
      const int flat = i * nr + row[i];
      if (++counts[flat] == min_votes) acc->hot_bins.push_back(flat);
    }
  }
}

}  // namespace sdhcal
