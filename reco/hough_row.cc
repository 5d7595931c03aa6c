#include "reco/hough_row.h"

#include <algorithm>
#include <cmath>

#include "reco/kernels/inline_sse2.h"

namespace sdhcal {

PointBox::PointBox(std::span<const double> z, std::span<const double> u) {
  if (z.empty()) return;
  finite = kernels::BoundingBox(z.data(), u.data(), z.size(), &z_lo, &z_hi, &u_lo, &u_hi);
}

bool PointBox::OnAxis(const HoughBinning& binning, int i) const {
  if (!finite || z_lo > z_hi) return false;
  const double c = binning.cos_theta()[i], s = binning.sin_theta()[i];
  // ρ is linear in z and u: its extremes over the box are at corners.
  const double rho_lo = std::min(z_lo * c, z_hi * c) + std::min(u_lo * s, u_hi * s);
  const double rho_hi = std::max(z_lo * c, z_hi * c) + std::max(u_lo * s, u_hi * s);
  constexpr double kMarginCm = 1e-6;
  const double axis_hi = binning.rho_min() + binning.n_rho() / binning.inv_rho_bin();
  return rho_lo - kMarginCm >= binning.rho_min() && rho_hi + kMarginCm < axis_hi - kMarginCm;
}

RowBins RhoBinsAtTheta(const HoughBinning& binning, int i, std::span<const double> z,
                       std::span<const double> u, int16_t* out, const PointBox* box) {
  const bool on_axis = box && box->OnAxis(binning, i);
  return kernels::Active().rho_bins(binning.Axis(i), z.data(), u.data(),
                                    static_cast<int>(z.size()), on_axis, out);
}

void CountRow(const int16_t* __restrict bins, int n, bool any_outside, uint16_t* __restrict row) {
  if (!any_outside) {
    // Four bins read before their increments (bins and row do not overlap): ~10 % faster
    // than one at a time (measured).
    int p = 0;
    for (; p + 4 <= n; p += 4) {
      const int a = bins[p], b = bins[p + 1], c = bins[p + 2], d = bins[p + 3];
      ++row[a];
      ++row[b];
      ++row[c];
      ++row[d];
    }
    for (; p < n; ++p) ++row[bins[p]];
    return;
  }
  for (int p = 0; p < n; ++p) {
    if (bins[p] != kRhoOutside) ++row[bins[p]];
  }
}

// CountTwoRows interleaves the halves of the point list from this many points. In A/B runs:
// 1 % faster at 80 GeV (206 candidates), and 5 % slower for 40 GeV muons if used for all.
constexpr int kHalvesFrom = 64;

void CountTwoRows(const int16_t* __restrict bins_a, const int16_t* __restrict bins_b, int n,
                  uint16_t* __restrict row_a, uint16_t* __restrict row_b) {
  // The votes of four points in both rows, the eight bins read before any increment.
  const auto four = [&](int p0, int p1, int p2, int p3) {
    const int a0 = bins_a[p0], b0 = bins_b[p0], a1 = bins_a[p1], b1 = bins_b[p1];
    const int a2 = bins_a[p2], b2 = bins_b[p2], a3 = bins_a[p3], b3 = bins_b[p3];
    ++row_a[a0];
    ++row_b[b0];
    ++row_a[a1];
    ++row_b[b1];
    ++row_a[a2];
    ++row_b[b2];
    ++row_a[a3];
    ++row_b[b3];
  };
  const auto one = [&](int p) {
    ++row_a[bins_a[p]];
    ++row_b[bins_b[p]];
  };
  int p = 0;
  if (n < kHalvesFrom) {
    for (; p + 4 <= n; p += 4) four(p, p + 1, p + 2, p + 3);
  } else {
    // The two halves of the points interleaved too: points of one track are neighbours in
    // the list and share a bin, and increments of one counter in a row wait for each other.
    const int h = n / 2;
    for (; p + 2 <= h; p += 2) four(p, h + p, p + 1, h + p + 1);
    if (p < h) {
      one(p);
      one(h + p);
    }
    p = 2 * h;
  }
  for (; p < n; ++p) one(p);
}

}  // namespace sdhcal
