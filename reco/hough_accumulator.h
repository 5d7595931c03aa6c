// Filling a Hough accumulator (paper §2.2, SPEC §3.3): every point votes once per θ sample.
// Peak finding is a separate piece (hough_peaks.h).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "reco/hough_binning.h"

namespace sdhcal {

/// The (θ, ρ) histogram of one view, plus the ρ bin of every point at every θ so that the
/// points of a peak can be collected without recomputation. Caller-owned and reused: a fill
/// clears only the rows the previous fill touched. A display can draw `counts` directly.
struct HoughAccumulator {
  int n_theta = 0;
  int n_rho = 0;
  int first_theta = 0;  ///< θ samples outside [first_theta, end_theta) are vetoed (not filled)
  int end_theta = 0;
  int n_points = 0;
  std::vector<uint16_t> counts;    ///< entries of bin (i, b) at counts[i * n_rho + b]
  /// ρ bin of point p at a filled θ_i, row by row (all points of one θ are contiguous):
  /// point_bins[(i − first_theta) * n_points + p]; kOutside off the ρ axis.
  std::vector<int16_t> point_bins;
  /// Flat bins i*n_rho+b that reached min_votes, in fill order (θ row by row, then point
  /// order); the set, not the order, is what FindPeaks and FindBestBin use.
  std::vector<int> hot_bins;

  /// Entries of bin (i, b); 0 outside the grid.
  int Count(int i, int b) const {
    if (i < 0 || i >= n_theta || b < 0 || b >= n_rho) return 0;
    return counts[static_cast<size_t>(i) * n_rho + b];
  }
  /// ρ bin of point p at θ_i (kOutside when the point falls outside the ρ axis or θ_i is
  /// vetoed).
  int PointBin(int p, int i) const {
    if (i < first_theta || i >= end_theta) return kOutside;
    return point_bins[static_cast<size_t>(i - first_theta) * n_points + p];
  }
  /// The ρ bins of all points at a filled θ_i (first_theta ≤ i < end_theta), n_points long.
  const int16_t* PointBinRow(int i) const {
    return point_bins.data() + static_cast<size_t>(i - first_theta) * n_points;
  }
  static constexpr int16_t kOutside = -16000;
};

/// ρ bins of the points (z[p], u[p]) (cm) at θ_i: out[p] = binning.RhoBin(i, z[p], u[p]),
/// or HoughAccumulator::kOutside when that is not in [0, n_rho). One vectorisable loop,
/// shared by both transforms so that they always agree with RhoBin. Returns the number of
/// points outside.
int RhoBinsAtTheta(const HoughBinning& binning, int i, std::span<const double> z,
                    std::span<const double> u, int16_t* out);

/// Fills *acc with the points (z[p], u[p]) (cm): for each non-vetoed θ_i, one entry in the ρ
/// bin of ρ = z cos θ_i + u sin θ_i. Points outside the ρ axis do not vote. Bins whose
/// count reaches `min_votes` are listed in hot_bins. z and u must have the same size.
void FillAccumulator(const HoughBinning& binning, std::span<const double> z,
                     std::span<const double> u, int min_votes, HoughAccumulator* acc);

}  // namespace sdhcal
