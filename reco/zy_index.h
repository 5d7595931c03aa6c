// The (z, y) Hough transform of all MIP candidates of an event, kept as an index for the
// second transform (paper §2.2, SPEC §3.5). A (z, x) peak's clusters are a subset of the
// candidates, so one of their (z, y) bins can hold min_votes of them only if it holds at
// least min_votes of all candidates ("hot"). Per candidate the index stores its ρ′ bin at
// every θ′ and, per θ′, whether that bin is hot and a label of the hot bin (the rank at which
// it became hot while the θ′ row was filled, modulo kClasses): points of one bin share it, so
// min_votes points in one bin are min_votes hot points of one label. ConfirmInZYIndexed uses
// this to examine only a few samples and points. It only saves time: the result is
// ConfirmInZY's.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "reco/hough_binning.h"
#include "reco/hough_row.h"

namespace sdhcal {

/// Per-event index of the (z, y) view. Caller-owned, reused across events.
struct ZyIndex {
  int n_points = 0;     ///< candidates indexed (p = 0 … n_points − 1)
  int first_theta = 0;  ///< θ′ samples [first_theta, end_theta) survive the in-layer veto
  int end_theta = 0;
  int n_rho = 0;
  int min_votes = 0;  ///< the "hot" threshold the index was built for
  int words = 0;      ///< 64-bit words per θ′ mask (bit r ↔ θ′ sample first_theta + r)
  static constexpr int kClasses = 4;  ///< labels of the hot bins of a θ′ row
  /// ρ′ bin of point p at θ′_i: bins[(i − first_theta) · n_points + p]; kRhoOutside off the
  /// ρ′ axis.
  std::vector<int16_t> bins;
  /// hot[(p · kClasses + k) · words + w], bit r: the bin of point p at θ′ sample
  /// first_theta + 64w + r holds ≥ min_votes candidates and has label k.
  std::vector<uint64_t> hot;
  std::vector<uint16_t> row;    ///< scratch: two θ′ rows of counts, kept zeroed
  std::vector<uint8_t> tag;     ///< scratch: per bin of the row, hot flag and label (kept 0)
  std::vector<int> hot_buffer;  ///< scratch: the row's hot bins in increasing ρ′ (n_rho + 16)
  std::vector<int> hot_points;  ///< scratch: the points between the row's first and last hot bin

  /// ρ′ bin of point p at the θ′ sample i (first_theta ≤ i < end_theta).
  int Bin(int p, int i) const { return bins[static_cast<size_t>(i - first_theta) * n_points + p]; }
  /// Mask word w of point p for label k.
  const uint64_t* Masks(int p) const { return &hot[static_cast<size_t>(p) * kClasses * words]; }
  /// True when point p's bin at θ′_i is hot.
  bool Hot(int p, int i) const {
    const int r = i - first_theta;
    bool any = false;
    for (int k = 0; k < kClasses; ++k) any |= (Masks(p)[k * words + (r >> 6)] >> (r & 63)) & 1;
    return any;
  }
};

/// Builds *index from the candidates (z[p], y[p]) (cm) with the (z, y) binning, hot
/// threshold `min_votes`. z and y must have the same size.
void BuildZyIndex(const HoughBinning& binning_zy, std::span<const double> z,
                  std::span<const double> y, int min_votes, ZyIndex* index);

}  // namespace sdhcal
