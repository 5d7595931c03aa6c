#include "reco/zy_index.h"

#include <algorithm>

#include "core/simd_level.h"

namespace sdhcal {
namespace {

// Tag of a hot bin: kTagHot | label.
constexpr uint8_t kTagHot = 0x80;
static_assert((ZyIndex::kClasses & (ZyIndex::kClasses - 1)) == 0, "labels are taken mod 2^k");

// Sets row r's bits of the points in the row's hot bins (x->hot_list, n_hot ≥ 1): hot bin
// number h gets label h mod kClasses. The points between the first and the last hot bin are
// listed without branches (CompactBinsInRange), then marked by a tag look-up per point, also
// without branches: which points are hot is data-dependent and would mispredict.
void MarkHotPoints(const int16_t* bins, int n, int r, ZyIndex* x) {
  const std::vector<int>& hot_list = x->hot_list;
  for (size_t h = 0; h < hot_list.size(); ++h) {
    x->tag[hot_list[h]] = static_cast<uint8_t>(kTagHot | (h & (ZyIndex::kClasses - 1)));
  }
  if (x->hot_points.size() < static_cast<size_t>(n)) x->hot_points.resize(n);
  const int m =
      CompactBinsInRange(bins, n, hot_list.front(), hot_list.back(), nullptr, x->hot_points.data());
  const size_t point_stride = static_cast<size_t>(ZyIndex::kClasses) * x->words;
  uint64_t* hot = x->hot.data() + (r >> 6);
  const uint64_t bit = uint64_t{1} << (r & 63);
  for (int q = 0; q < m; ++q) {
    const int p = x->hot_points[q];
    const unsigned t = x->tag[bins[p]];
    const uint64_t is_hot = uint64_t{0} - (t >> 7);
    hot[p * point_stride + (t & (ZyIndex::kClasses - 1)) * static_cast<size_t>(x->words)] |=
        bit & is_hot;
  }
  for (const int b : hot_list) x->tag[b] = 0;
}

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
  if (x.row.size() != static_cast<size_t>(x.n_rho)) {
    x.row.assign(x.n_rho, 0);
    x.tag.assign(x.n_rho, 0);
  }
  uint16_t* count = x.row.data();
  // Row by row: a row's counts are final once its points have voted, so one zeroed row of
  // counts suffices (it stays in L1).
  const int votes = std::max(1, min_votes);
  const PointBox box(z, y);
  for (int r = 0; r < rows; ++r) {
    int16_t* bins = x.bins.data() + static_cast<size_t>(r) * n;  // data(): n may be 0
    const RowBins range = RhoBinsAtTheta(binning_zy, x.first_theta + r, z, y, bins, &box);
    if (range.lo > range.hi) continue;
    x.hot_list.clear();
    int n_hot;
    if (n < range.hi - range.lo + 1 && !UseAvx512()) {  // as FillAccumulator
      n_hot = CountRowListing(bins, n, range.outside > 0, count, votes, 0, &x.hot_list);
    } else {
      CountRow(bins, n, range.outside > 0, count);
      n_hot = AppendAtLeast(count, range.lo, range.hi, votes, 0, &x.hot_list);
    }
    if (n_hot > 0) MarkHotPoints(bins, n, r, &x);
    std::fill(count + range.lo, count + range.hi + 1, 0);
  }
}

}  // namespace sdhcal
