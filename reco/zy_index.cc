#include "reco/zy_index.h"

#include <algorithm>

namespace sdhcal {
namespace {

// Tag of a hot bin: kTagHot | label.
constexpr uint8_t kTagHot = 0x80;
static_assert((ZyIndex::kClasses & (ZyIndex::kClasses - 1)) == 0, "labels are taken mod 2^k");

// Up to this many hot bins in a row, each one's points are found by comparing bins (one pass
// per hot bin, 8 points a compare) rather than by a tag look-up per point.
constexpr int kFewHot = 4;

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
    x.tag.assign(x.n_rho + 1, 0);
  }
  uint16_t* count = x.row.data();
  // Row by row: a row's counts are final once its points have voted, so one zeroed row of
  // counts suffices (it stays in L1).
  const size_t point_stride = static_cast<size_t>(ZyIndex::kClasses) * x.words;
  const int votes = std::max(1, min_votes);
  for (int r = 0; r < rows; ++r) {
    int16_t* bins = x.bins.data() + static_cast<size_t>(r) * n;  // data(): n may be 0
    const RowBins range = RhoBinsAtTheta(binning_zy, x.first_theta + r, z, y, bins);
    if (range.lo > range.hi) continue;
    x.hot_list.clear();
    int n_hot;
    if (n < range.hi - range.lo + 1) {
      n_hot = CountRowListing(bins, n, range.outside > 0, count, votes, 0, &x.hot_list);
    } else {
      CountRow(bins, n, range.outside > 0, count);
      n_hot = AppendAtLeast(count, range.lo, range.hi, votes, 0, &x.hot_list);
    }
    const int w = r >> 6;
    const uint64_t bit = uint64_t{1} << (r & 63);
    uint64_t* hot = x.hot.data() + w;
    if (n_hot > 0 && n_hot <= kFewHot) {
      // Few hot bins: find each one's points by comparing 8 bins at a time (hot bin number h
      // has label h mod kClasses).
      for (int h = 0; h < n_hot; ++h) {
        uint64_t* lane = hot + (h & (ZyIndex::kClasses - 1)) * x.words;
        const int bin = x.hot_list[h];
        ForEachBinInRange(bins, n, bin, bin, [&](int p) { lane[p * point_stride] |= bit; });
      }
    } else if (n_hot > 0) {
      // Hot bin number h gets label h mod kClasses; tags hold kTagHot | label (0: not hot,
      // and the spare last tag stands for the points off the axis).
      for (int h = 0; h < n_hot; ++h) {
        x.tag[x.hot_list[h]] = static_cast<uint8_t>(kTagHot | (h & (ZyIndex::kClasses - 1)));
      }
      // Branch-free: whether a point is hot is data-dependent and would mispredict.
      auto mark = [&](int p, int b) {
        const unsigned t = x.tag[b];
        const uint64_t is_hot = uint64_t{0} - (t >> 7);
        hot[p * point_stride + (t & (ZyIndex::kClasses - 1)) * x.words] |= bit & is_hot;
      };
      if (range.outside == 0) {
        for (int p = 0; p < n; ++p) mark(p, bins[p]);
      } else {
        for (int p = 0; p < n; ++p) mark(p, bins[p] == kRhoOutside ? x.n_rho : bins[p]);
      }
      for (int h = 0; h < n_hot; ++h) x.tag[x.hot_list[h]] = 0;
    }
    std::fill(count + range.lo, count + range.hi + 1, 0);
  }
}

}  // namespace sdhcal
