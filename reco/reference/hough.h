// The reference Hough core (paper §2.2, SPEC §3.3–3.5), part of the reference reconstruction
// (reconstruct_reference.h) that the fast one (reco/hough_accumulator, hough_peaks, hough_row,
// zy_index, second_transform) must match exactly at every SIMD level: one HoughBinning::RhoBin
// per point and θ, a full accumulator, the 8-neighbour test bin by bin and a comparison sort.
// These are the project's first implementations, before issue 18. Written for reading, not
// speed.
#pragma once

#include <algorithm>
#include <cstdint>
#include <span>
#include <vector>

#include "reco/hough_binning.h"
#include "reco/hough_peaks.h"

namespace sdhcal::reference {

struct Accumulator {
  int n_theta = 0, n_rho = 0;
  std::vector<int> counts;  ///< counts[i * n_rho + b]
  std::vector<int> hot;     ///< flat bins with ≥ min_votes entries, ascending
  int Count(int i, int b) const {
    if (i < 0 || i >= n_theta || b < 0 || b >= n_rho) return 0;
    return counts[static_cast<size_t>(i) * n_rho + b];
  }
};

inline Accumulator Fill(const HoughBinning& binning, std::span<const double> z,
                        std::span<const double> u, int min_votes) {
  Accumulator a;
  a.n_theta = binning.n_theta();
  a.n_rho = binning.n_rho();
  a.counts.assign(static_cast<size_t>(a.n_theta) * a.n_rho, 0);
  for (int i = binning.first_theta(); i < binning.end_theta(); ++i) {
    for (size_t p = 0; p < z.size(); ++p) {
      const int b = binning.RhoBin(i, z[p], u[p]);
      if (b >= 0 && b < a.n_rho) ++a.counts[static_cast<size_t>(i) * a.n_rho + b];
    }
  }
  for (size_t f = 0; f < a.counts.size(); ++f) {
    if (a.counts[f] >= min_votes) a.hot.push_back(static_cast<int>(f));
  }
  return a;
}

inline std::vector<HoughPeak> Peaks(const Accumulator& a) {
  std::vector<HoughPeak> peaks;
  const int nr = a.n_rho;
  for (const int flat : a.hot) {
    const int i = flat / nr, b = flat % nr;
    const int count = a.counts[flat];
    bool is_max = true;
    for (int di = -1; di <= 1; ++di) {
      for (int db = -1; db <= 1; ++db) {
        if (di == 0 && db == 0) continue;
        const int other = a.Count(i + di, b + db);
        const int other_flat = (i + di) * nr + (b + db);
        if (other > count || (other == count && other_flat < flat)) is_max = false;
      }
    }
    if (is_max) peaks.push_back({i, b, count});
  }
  std::sort(peaks.begin(), peaks.end(), [nr](const HoughPeak& x, const HoughPeak& y) {
    if (x.votes != y.votes) return x.votes > y.votes;
    return x.theta_index * nr + x.rho_bin < y.theta_index * nr + y.rho_bin;
  });
  return peaks;
}

/// The fullest hot bin, the lowest flat index among ties; false when none is hot.
inline bool BestBin(const Accumulator& a, HoughPeak* best) {
  int best_flat = -1;
  for (const int flat : a.hot) {
    if (best_flat < 0 || a.counts[flat] > a.counts[best_flat]) best_flat = flat;
  }
  if (best_flat < 0) return false;
  *best = {best_flat / a.n_rho, best_flat % a.n_rho, a.counts[best_flat]};
  return true;
}

inline std::vector<int> Collect(const HoughBinning& binning, std::span<const double> z,
                                std::span<const double> u, const HoughPeak& peak,
                                int collect_rho_bins, const uint8_t* skip) {
  std::vector<int> points;
  if (peak.theta_index < binning.first_theta() || peak.theta_index >= binning.end_theta()) {
    return points;
  }
  for (size_t p = 0; p < z.size(); ++p) {
    const int b = binning.RhoBin(peak.theta_index, z[p], u[p]);
    if (b < 0 || b >= binning.n_rho() || (skip && skip[p])) continue;
    if (std::abs(b - peak.rho_bin) <= collect_rho_bins) points.push_back(static_cast<int>(p));
  }
  return points;
}

}  // namespace sdhcal::reference
