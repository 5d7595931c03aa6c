#include "reco/zy_index.h"

#include <algorithm>

namespace sdhcal {
namespace {

// Rows with at most this many hot bins are marked by the kernel that compares each point with
// the hot bins (hot_point_codes), whose cost grows with them; past it the tag look-up per point
// is cheaper (by a count of operations).
constexpr int kMaxHotBinsCompared = 24;

// Tag of a hot bin: kTagHot | label.
constexpr uint8_t kTagHot = 0x80;
static_assert((ZyIndex::kClasses & (ZyIndex::kClasses - 1)) == 0, "labels are taken mod 2^k");
static_assert(kernels::kHotLabels == ZyIndex::kClasses);

// Calls mark(p, tag) for the points p whose bins lie between the row's first and last hot
// bin (hot_list[0, n_hot), n_hot ≥ 1): tag = kTagHot | label when the bin is hot number h
// (label h mod kClasses), else 0. The points are listed without branches
// (CompactBinsInRange) and `mark` should be branch-free too: which points are hot is
// data-dependent and would mispredict.
template <typename Mark>
void ForEachTaggedPoint(const int16_t* bins, int n, const int* hot_list, int n_hot, ZyIndex* x,
                        Mark mark) {
  for (int h = 0; h < n_hot; ++h) {
    x->tag[hot_list[h]] = static_cast<uint8_t>(kTagHot | (h & (ZyIndex::kClasses - 1)));
  }
  if (x->hot_points.size() < static_cast<size_t>(n)) x->hot_points.resize(n);
  const int m =
      CompactBinsInRange(bins, n, hot_list[0], hot_list[n_hot - 1], nullptr, x->hot_points.data());
  for (int q = 0; q < m; ++q) {
    const int p = x->hot_points[q];
    mark(p, x->tag[bins[p]]);
  }
  for (int h = 0; h < n_hot; ++h) x->tag[hot_list[h]] = 0;
}

// Sets row r's bits of the points in the row's hot bins (hot_list[0, n_hot), n_hot ≥ 1): hot
// bin number h gets label h mod kClasses.
void MarkHotPoints(const kernels::Kernels& k, const int16_t* bins, int n, int r,
                   const int* hot_list, int n_hot, ZyIndex* x) {
  uint64_t* hot = x->hot.data() + (r >> 6);
  const uint64_t bit = uint64_t{1} << (r & 63);
  // A few hot bins (the common case): one compare per hot bin and point, and writes for the
  // hot points only.
  if (n_hot <= kMaxHotBinsCompared) {
    if (x->hot_points.size() < static_cast<size_t>(n) + 16) x->hot_points.resize(n + 16);
    int* codes = x->hot_points.data();
    const int m = k.hot_point_codes(bins, n, hot_list, n_hot, codes);
    // codes[q] = p · kClasses + label: the mask word of point p and that label.
    for (int q = 0; q < m; ++q) hot[static_cast<size_t>(codes[q]) * x->words] |= bit;
    return;
  }
  const size_t point_stride = static_cast<size_t>(ZyIndex::kClasses) * x->words;
  ForEachTaggedPoint(bins, n, hot_list, n_hot, x, [&](int p, unsigned t) {
    const uint64_t is_hot = uint64_t{0} - (t >> 7);
    hot[p * point_stride + (t & (ZyIndex::kClasses - 1)) * static_cast<size_t>(x->words)] |=
        bit & is_hot;
  });
}

}  // namespace

void BuildZyIndex(const HoughBinning& binning_zy, std::span<const double> z,
                  std::span<const double> y, int min_votes, ZyIndex* index) {
  const kernels::Kernels& k = kernels::Active();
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
  if (x.row.size() != 2 * static_cast<size_t>(x.n_rho)) {
    x.row.assign(2 * static_cast<size_t>(x.n_rho), 0);
    x.tag.assign(x.n_rho, 0);
    x.hot_buffer.assign(x.n_rho + 16, 0);
  }
  // Row by row: a row's counts are final once its points have voted, so one zeroed row of
  // counts suffices (it stays in L1); two, so that rows r and r + 1 can be counted together
  // as in FillAccumulator.
  uint16_t* const counts[2] = {x.row.data(), x.row.data() + x.n_rho};
  const int votes = std::max(1, min_votes);
  const PointBox box(z, y);
  // Rows r = i − first_theta of the θ′ axis; bins data(): n may be 0.
  const auto bins_of = [&](int i) {
    return x.bins.data() + static_cast<size_t>(i - x.first_theta) * n;
  };
  // After row i's votes in `count`: its hot bins listed and the counts zeroed in one pass,
  // then its hot points marked.
  const auto finish = [&](int i, const RowBins& range, uint16_t* count) {
    int* hot = x.hot_buffer.data();
    const int n_hot = k.take_at_least_and_clear(count, range.lo, range.hi, votes, hot);
    if (n_hot > 0) MarkHotPoints(k, bins_of(i), n, i - x.first_theta, hot, n_hot, &x);
  };
  ForEachRow(
      binning_zy, x.first_theta, x.end_theta, z, y, box, bins_of,
      [](const RowBins&) { return true; },
      [&](int i, const RowBins& range) {
        CountRow(bins_of(i), n, range.outside > 0, counts[0]);
        finish(i, range, counts[0]);
      },
      [&](int i, const RowBins& range, const RowBins& next) {
        CountTwoRows(bins_of(i), bins_of(i + 1), n, counts[0], counts[1]);
        finish(i, range, counts[0]);
        finish(i + 1, next, counts[1]);
      });
}

}  // namespace sdhcal
