#include "reco/hough_accumulator.h"

#include <algorithm>
#include <cstring>

namespace sdhcal {

// Compiled twice on x86-64 with GCC (AVX2 and baseline), chosen at load time. Only
// multiplies, adds and truncations (no FMA), so both versions give the same bits.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__)
__attribute__((target_clones("avx2", "default")))
#endif
int RhoBinsAtTheta(const HoughBinning& binning, int i, std::span<const double> z,
                   std::span<const double> u, int16_t* out) {
  const double c = binning.cos_theta()[i], s = binning.sin_theta()[i];
  const double rho_min = binning.rho_min(), inv = binning.inv_rho_bin();
  const int nr = binning.n_rho();
  const int n = static_cast<int>(z.size());
  const double* zp = z.data();
  const double* up = u.data();
  // The same expression as HoughBinning::RhoBin, so both give the same bin to the last bit.
  int outside = 0;
  for (int p = 0; p < n; ++p) {
    const int b = HoughBinning::FloorToBin((zp[p] * c + up[p] * s - rho_min) * inv);
    const bool in = b >= 0 && b < nr;
    outside += !in;
    out[p] = static_cast<int16_t>(in ? b : HoughAccumulator::kOutside);
  }
  return outside;
}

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
  } else if (acc->n_points > 0) {
    // Clear the rows of the previous fill: bin by bin when it had few points, else whole.
    const bool sparse = acc->n_points * 8 < nr;
    for (int i = acc->first_theta; i < acc->end_theta; ++i) {
      uint16_t* row = acc->counts.data() + static_cast<size_t>(i) * nr;
      if (!sparse) {
        std::memset(row, 0, sizeof(uint16_t) * nr);
        continue;
      }
      const int16_t* bins = acc->PointBinRow(i);
      for (int p = 0; p < acc->n_points; ++p) {
        if (bins[p] != HoughAccumulator::kOutside) row[bins[p]] = 0;
      }
    }
  }
  acc->first_theta = first;
  acc->end_theta = end;
  acc->hot_bins.clear();
  const int n = static_cast<int>(z.size());
  acc->n_points = n;
  const size_t cells = static_cast<size_t>(std::max(0, end - first)) * n;
  if (acc->point_bins.size() < cells) acc->point_bins.resize(cells);
  uint16_t* counts = acc->counts.data();
  for (int i = first; i < end; ++i) {
    // Bins of the row first (a vectorisable loop), then the scattered increments.
    int16_t* bins = acc->point_bins.data() + static_cast<size_t>(i - first) * n;
    const int outside = RhoBinsAtTheta(binning, i, z, u, bins);
    uint16_t* row = counts + static_cast<size_t>(i) * nr;
    const int row_flat = i * nr;
    if (outside == 0) {  // the usual case (ValidateRecoConfig: the axis covers the detector)
      for (int p = 0; p < n; ++p) {
        if (++row[bins[p]] == min_votes) acc->hot_bins.push_back(row_flat + bins[p]);
      }
      continue;
    }
    for (int p = 0; p < n; ++p) {
      const int b = bins[p];
      if (b == HoughAccumulator::kOutside) continue;
      if (++row[b] == min_votes) acc->hot_bins.push_back(row_flat + b);
    }
  }
}

}  // namespace sdhcal
