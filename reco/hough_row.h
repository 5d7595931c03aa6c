// One θ row of a Hough transform: the ρ bins of the points, their votes and the bins that
// reach a threshold. Shared by the (z, x) accumulator (hough_accumulator.h) and the (z, y)
// index (zy_index.h), so that both bin and count in the same way (paper §2.2, SPEC §3.3).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "reco/hough_binning.h"

namespace sdhcal {

/// ρ bin stored for a point that falls off the ρ axis (below every bin of the axis).
using kernels::kRhoOutside;

/// What RhoBinsAtTheta found in one row.
using kernels::RowBins;

/// The bounding box of a point set (cm), for RhoBinsAtTheta: where the whole box lies on a
/// row's ρ axis, the per-point tests for points off the axis are skipped.
struct PointBox {
  double z_lo = 0, z_hi = -1, u_lo = 0, u_hi = -1;  ///< empty (z_lo > z_hi) for no points
  bool finite = true;  ///< false if a coordinate is NaN or infinite (then never used)

  PointBox(std::span<const double> z, std::span<const double> u);
  /// True when every point in the box has its ρ bin at θ_i on the axis, by a margin of 1e-6 cm,
  /// far above the rounding of ρ (~1e-13 cm), so that the result is exact.
  bool OnAxis(const HoughBinning& binning, int i) const;
};

/// ρ bins of the points (z[p], u[p]) (cm) at θ_i: out[p] = binning.RhoBin(i, z[p], u[p]),
/// or kRhoOutside when that is not in [0, n_rho). One vectorised loop, so that every user
/// agrees with RhoBin to the last bit. `box` (optional) must be the points' PointBox.
RowBins RhoBinsAtTheta(const HoughBinning& binning, int i, std::span<const double> z,
                       std::span<const double> u, int16_t* out, const PointBox* box = nullptr);

/// Adds one vote per bin of bins[0..n) to row, skipping kRhoOutside (`any_outside` says
/// whether there is one).
void CountRow(const int16_t* bins, int n, bool any_outside, uint16_t* row);

/// CountRow for two rows whose bins are all on the axis (row_a and row_b do not overlap),
/// their votes interleaved.
void CountTwoRows(const int16_t* bins_a, const int16_t* bins_b, int n, uint16_t* row_a,
                  uint16_t* row_b);

/// The row loop of both transforms (FillAccumulator, BuildZyIndex): for each θ row i of
/// [first, end), its points' ρ bins into bins_of(i) (RhoBinsAtTheta with `box`), then
/// vote_two(i, r_i, r_next) for rows i and i + 1 when every point of both is on the axis and
/// pairs(r) holds for both (their votes interleaved with CountTwoRows: 14 % faster than one
/// after the other, measured), else vote_one(i, r_i). Rows without a point on the axis are
/// skipped.
template <typename BinsOf, typename Pairs, typename VoteOne, typename VoteTwo>
void ForEachRow(const HoughBinning& binning, int first, int end, std::span<const double> z,
                std::span<const double> u, const PointBox& box, BinsOf bins_of, Pairs pairs,
                VoteOne vote_one, VoteTwo vote_two) {
  RowBins next;
  bool have_next = false;  // next holds row i's bins, computed with row i − 1's
  for (int i = first; i < end; ++i) {
    const RowBins r = have_next ? next : RhoBinsAtTheta(binning, i, z, u, bins_of(i), &box);
    have_next = false;
    if (r.lo > r.hi) continue;
    if (r.outside == 0 && i + 1 < end && pairs(r)) {
      next = RhoBinsAtTheta(binning, i + 1, z, u, bins_of(i + 1), &box);
      have_next = true;
      if (next.outside == 0 && next.lo <= next.hi && pairs(next)) {
        vote_two(i, r, next);
        have_next = false;
        ++i;
        continue;
      }
    }
    vote_one(i, r);
  }
}

/// Writes to out, in increasing p, every p < n with lo ≤ bins[p] ≤ hi and !(skip && skip[p])
/// (skip may be null), and returns how many (the kernel compact_bins_in_range). out must have
/// room for n entries, of which those beyond the count may be overwritten.
inline int CompactBinsInRange(const int16_t* bins, int n, int lo, int hi, const uint8_t* skip,
                              int* out) {
  return kernels::Active().compact_bins_in_range(bins, n, lo, hi, skip, out);
}

}  // namespace sdhcal
