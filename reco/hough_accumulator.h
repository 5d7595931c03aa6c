// Filling a Hough accumulator (paper §2.2, SPEC §3.3): every point votes once per θ sample.
// Peak finding is a separate piece (hough_peaks.h); one θ row's binning and counting are
// shared with the (z, y) index (hough_row.h).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "reco/hough_binning.h"
#include "reco/hough_row.h"

namespace sdhcal {

/// One accumulator bin: θ sample index, ρ bin index (0-based) and its entries (a peak of
/// FindPeaks, hough_peaks.h).
struct HoughPeak {
  int theta_index = 0;
  int rho_bin = 0;
  int votes = 0;
};

/// The (θ, ρ) histogram of one view. Caller-owned and reused: a fill clears only the bins
/// the previous fill touched. A display can draw `counts` directly.
struct HoughAccumulator {
  int n_theta = 0;
  int n_rho = 0;
  int first_theta = 0;  ///< θ samples outside [first_theta, end_theta) are vetoed (not filled)
  int end_theta = 0;
  int n_points = 0;
  std::vector<uint16_t> counts;  ///< entries of bin (i, b) at counts[i * n_rho + b]
  /// Per θ row (n_theta of each), the ρ bins the last fill may have touched: [row_lo[i],
  /// row_hi[i]], empty when row_lo[i] > row_hi[i] (vetoed rows, no points). Every entry lies
  /// in these ranges; the peak finding scans them.
  std::vector<int16_t> row_lo, row_hi;

  /// With at most kMaxStoredPoints points, the ρ bin of point p at every filled θ_i, row by
  /// row: point_bins[(i − first_theta) · n_points + p] (kRhoOutside off the axis), so that
  /// CollectPeakPoints reads them; with more, the fill does not keep them (they would fill
  /// the caches), and CollectPeakPoints recomputes its row.
  std::vector<int16_t> point_bins;
  bool has_point_bins = false;
  static constexpr int kMaxStoredPoints = 512;

  // Scratch of the fill, FindPeaks and CollectPeakPoints, not part of the value.
  mutable std::vector<int16_t> row_bins;       ///< ρ bins of the points at one θ
  mutable std::vector<int> vote_counts;        ///< FindPeaks: peaks per vote count
  mutable std::vector<int> peak_bins;          ///< FindPeaks: one row's peak bins
  mutable std::vector<HoughPeak> found_peaks;  ///< FindPeaks: the peaks before the sort

  /// Entries of bin (i, b); 0 outside the grid.
  int Count(int i, int b) const {
    if (i < 0 || i >= n_theta || b < 0 || b >= n_rho) return 0;
    return counts[static_cast<size_t>(i) * n_rho + b];
  }
};

/// Fills *acc with the points (z[p], u[p]) (cm): for each non-vetoed θ_i, one entry in the ρ
/// bin of ρ = z cos θ_i + u sin θ_i. Points outside the ρ axis do not vote. z and u must
/// have the same size.
void FillAccumulator(const HoughBinning& binning, std::span<const double> z,
                     std::span<const double> u, HoughAccumulator* acc);

}  // namespace sdhcal
