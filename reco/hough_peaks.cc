#include "reco/hough_peaks.h"

#include <algorithm>
#include <cstdlib>

namespace sdhcal {
namespace {

// A row of zeros standing for the rows beyond the θ axis (with the slack row_peaks reads).
const uint16_t kZeroRow[HoughBinning::kMaxRhoBins + 16] = {};

// Writes the peaks of row i among bins [lo, hi] to out, in increasing ρ bin, and returns how
// many (at most one per bin). `bins` is scratch of hi − lo + 1 entries.
int RowPeaks(const kernels::Kernels& k, const HoughAccumulator& acc, int i, int lo, int hi,
             int threshold, int* bins, HoughPeak* out) {
  const int nr = acc.n_rho;
  const uint16_t* row = acc.counts.data() + static_cast<size_t>(i) * nr;
  const uint16_t* up = i > 0 ? row - nr : kZeroRow;
  const uint16_t* down = i + 1 < acc.n_theta ? row + nr : kZeroRow;
  const int found = k.row_peaks(up, row, down, lo, hi, nr, threshold, bins);
  for (int f = 0; f < found; ++f) out[f] = {i, bins[f], row[bins[f]]};
  return found;
}

// The rows of `acc` with a range, [row_lo[i], row_hi[i]] (a hand-made accumulator may have
// fewer range entries than rows).
int RangedRows(const HoughAccumulator& acc) {
  return static_cast<int>(std::min(
      {static_cast<size_t>(std::max(0, acc.n_theta)), acc.row_lo.size(), acc.row_hi.size()}));
}

}  // namespace

void FindPeaks(const HoughAccumulator& acc, int threshold, std::vector<HoughPeak>* peaks) {
  // Row by row over each row's range: the peaks come out in increasing flat index. Found into
  // the accumulator's scratch (at most one peak per bin scanned), then sorted into *peaks.
  const kernels::Kernels& kern = kernels::Active();
  threshold = std::max(1, threshold);
  std::vector<HoughPeak>& found = acc.found_peaks;
  std::vector<int>& bins = acc.peak_bins;
  size_t n = 0;
  int max_votes = 0, min_votes = 1 << 30;
  const int rows = RangedRows(acc);
  for (int i = 0; i < rows; ++i) {
    const int lo = acc.row_lo[i], hi = acc.row_hi[i];
    if (lo > hi) continue;
    if (found.size() < n + (hi - lo + 1)) found.resize(n + (hi - lo + 1));
    if (bins.size() < static_cast<size_t>(hi - lo + 1)) bins.resize(hi - lo + 1);
    const size_t before = n;
    n += RowPeaks(kern, acc, i, lo, hi, threshold, bins.data(), found.data() + n);
    for (size_t f = before; f < n; ++f) {
      max_votes = std::max(max_votes, found[f].votes);
      min_votes = std::min(min_votes, found[f].votes);
    }
  }
  peaks->resize(n);  // constructs only what the last calls' peaks did not reach
  if (n < 2) {
    std::copy(found.begin(), found.begin() + static_cast<std::ptrdiff_t>(n), peaks->begin());
    return;
  }
  // Decreasing votes, then increasing flat index: a stable counting sort of the flat-ordered
  // peaks by votes (vote counts span a few dozen values).
  // The histogram in four interleaved parts: peaks of equal votes are common, and increments
  // of one counter one after the other would each wait for the last (measured: 11 % of the
  // peak finding at 1000 points).
  const size_t span = static_cast<size_t>(max_votes - min_votes + 2);
  std::vector<int>& start = acc.vote_counts;
  start.assign(5 * span, 0);
  int* part = start.data() + span;
  size_t k = 0;
  for (; k + 4 <= n; k += 4) {
    for (size_t j = 0; j < 4; ++j) ++part[j * span + max_votes - found[k + j].votes + 1];
  }
  for (; k < n; ++k) ++part[max_votes - found[k].votes + 1];
  for (size_t v = 0; v < span; ++v) {
    start[v] = part[v] + part[span + v] + part[2 * span + v] + part[3 * span + v];
  }
  for (size_t v = 1; v < span; ++v) start[v] += start[v - 1];
  HoughPeak* sorted = peaks->data();
  for (k = 0; k < n; ++k) {
    const HoughPeak p = found[k];
    sorted[start[max_votes - p.votes]++] = p;
  }
}

bool FindBestBin(const HoughAccumulator& acc, int min_votes, HoughPeak* best) {
  // Strictly more than the best so far, in increasing flat index: ties keep the lowest.
  int best_i = -1, best_b = 0, best_count = std::max(1, min_votes) - 1;
  const int rows = RangedRows(acc);
  for (int i = 0; i < rows; ++i) {
    const uint16_t* row = acc.counts.data() + static_cast<size_t>(i) * acc.n_rho;
    for (int b = acc.row_lo[i]; b <= acc.row_hi[i]; ++b) {
      if (row[b] > best_count) {
        best_count = row[b];
        best_i = i;
        best_b = b;
      }
    }
  }
  if (best_i < 0) return false;
  *best = {best_i, best_b, best_count};
  return true;
}

void CollectPeakPoints(const HoughAccumulator& acc, const HoughBinning& binning,
                       std::span<const double> z, std::span<const double> u, const HoughPeak& peak,
                       int collect_rho_bins, const uint8_t* skip, std::vector<int>* points) {
  points->clear();
  if (peak.theta_index < binning.first_theta() || peak.theta_index >= binning.end_theta()) return;
  // Bins on the axis within ±collect_rho_bins of the peak: [lo, hi] ⊂ [0, n_rho).
  const int lo = std::max(0, peak.rho_bin - collect_rho_bins);
  const int hi = std::min(binning.n_rho() - 1, peak.rho_bin + collect_rho_bins);
  if (lo > hi) return;
  const int n = static_cast<int>(z.size());
  const int16_t* bins;
  if (acc.has_point_bins && acc.n_points == n && acc.first_theta == binning.first_theta()) {
    bins = acc.point_bins.data() + static_cast<size_t>(peak.theta_index - acc.first_theta) * n;
  } else {
    if (acc.row_bins.size() < static_cast<size_t>(n)) acc.row_bins.resize(n);
    RhoBinsAtTheta(binning, peak.theta_index, z, u, acc.row_bins.data());
    bins = acc.row_bins.data();
  }
  // At most n points are taken, in increasing order.
  points->resize(n);
  points->resize(CompactBinsInRange(bins, n, lo, hi, skip, points->data()));
}

}  // namespace sdhcal
