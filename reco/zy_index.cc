#include "reco/zy_index.h"

#include <algorithm>

#include "reco/hough_accumulator.h"

namespace sdhcal {
namespace {

// Count values from here on mark a labelled hot bin (a count never gets there: it is at
// most the number of points, an int).
constexpr uint32_t kLabelled = 0x80000000u;
static_assert((ZyIndex::kClasses & (ZyIndex::kClasses - 1)) == 0, "labels are taken mod 2^k");

}  // namespace

void BuildZyIndex(const HoughBinning& binning_zy, std::span<const double> z,
                  std::span<const double> y, int min_votes, ZyIndex* index) {
  ZyIndex& x = *index;
  const int n = static_cast<int>(z.size());
  x.n_points = n;
  x.first_theta = binning_zy.first_theta();
  x.end_theta = binning_zy.end_theta();
  x.n_rho = binning_zy.n_rho();
  x.min_votes = min_votes;
  const int rows = std::max(0, x.end_theta - x.first_theta);
  x.words = (rows + 63) / 64;
  const size_t cells = static_cast<size_t>(rows) * n;
  if (x.bins.size() < cells) x.bins.resize(cells);
  x.hot.assign(static_cast<size_t>(n) * ZyIndex::kClasses * x.words, 0);
  if (x.row.size() != static_cast<size_t>(x.n_rho) + 1) x.row.assign(x.n_rho + 1, 0);
  uint32_t* count = x.row.data();
  // Row by row: a row's counts are final once its points have voted, so one zeroed row of
  // counts suffices (it stays in L1).
  const size_t point_stride = static_cast<size_t>(ZyIndex::kClasses) * x.words;
  const uint32_t votes = static_cast<uint32_t>(std::max(1, min_votes));
  const bool sparse_clear = n * 8 < x.n_rho;
  for (int r = 0; r < rows; ++r) {
    int16_t* bins = &x.bins[static_cast<size_t>(r) * n];
    const int outside = RhoBinsAtTheta(binning_zy, x.first_theta + r, z, y, bins);
    // Off-axis points vote into the spare last count and are never hot.
    auto bin = [&](int p) { return bins[p] == HoughAccumulator::kOutside ? x.n_rho : bins[p]; };
    if (outside == 0) {
      for (int p = 0; p < n; ++p) ++count[bins[p]];
    } else {
      for (int p = 0; p < n; ++p) ++count[bin(p)];
      count[x.n_rho] = 0;
    }
    // Hot bins get labels 0, 1, 2, … in order of first appearance (stored in the count
    // row as kLabelled + label so that each bin is labelled once).
    const int w = r >> 6;
    const uint64_t bit = uint64_t{1} << (r & 63);
    uint64_t* hot = x.hot.data() + w;
    int next_label = 0;
    auto label = [&](int p, uint32_t& c) {
      if (c < kLabelled) c = kLabelled + static_cast<uint32_t>(next_label++ % ZyIndex::kClasses);
      hot[p * point_stride + static_cast<size_t>(c - kLabelled) * x.words] |= bit;
    };
    if (outside == 0) {
      for (int p = 0; p < n; ++p) {
        if (count[bins[p]] >= votes) label(p, count[bins[p]]);
      }
    } else {
      for (int p = 0; p < n; ++p) {
        if (count[bin(p)] >= votes) label(p, count[bin(p)]);
      }
    }
    if (sparse_clear) {
      for (int p = 0; p < n; ++p) count[bin(p)] = 0;
    } else {
      std::fill_n(count, x.n_rho + 1, 0);
    }
  }
}

}  // namespace sdhcal
