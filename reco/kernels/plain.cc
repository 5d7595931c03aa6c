// The plain C++ kernels (kernels.h): the readable versions, and the table of the plain level.
// The AVX-512 kernels (avx512_*.cc) give exactly what these give.
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>

#include "reco/bit_counters.h"
#include "reco/kernels/kernels.h"
#include "reco/kernels/plain_kernels.h"
#include "reco/kernels/simd_clones.h"

namespace sdhcal::kernels::plain {

// Compiled for AVX2 and the baseline by the compiler (simd_clones.h); both loops vectorise.
SDHCAL_SIMD_CLONES
RowBins RhoBins(const RhoAxis& a, const double* z, const double* u, int n, bool on_axis,
                int16_t* out) {
  const double c = a.cos_theta, s = a.sin_theta, rho_min = a.rho_min, inv = a.inv_bin;
  if (on_axis) {
    // Every bin is on the axis: no test per point.
    int16_t lo = static_cast<int16_t>(a.n_rho), hi = -1;
    for (int p = 0; p < n; ++p) {
      const int16_t v = static_cast<int16_t>(FloorToBin((z[p] * c + u[p] * s - rho_min) * inv));
      out[p] = v;
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
    return {0, lo, hi};
  }
  // The range in the same pass, as plain min/max reductions so that it vectorises: as an
  // unsigned 16-bit number kRhoOutside is above every bin, as a signed one below.
  int outside = 0;
  uint16_t lo = 0xFFFF;
  int16_t hi = kRhoOutside;
  for (int p = 0; p < n; ++p) {
    const int b = FloorToBin((z[p] * c + u[p] * s - rho_min) * inv);
    const bool in = b >= 0 && b < a.n_rho;
    outside += !in;
    const int16_t v = static_cast<int16_t>(in ? b : kRhoOutside);
    out[p] = v;
    lo = std::min(lo, static_cast<uint16_t>(v));
    hi = std::max(hi, v);
  }
  if (outside == n) return {outside, 0, -1};
  return {outside, lo, hi};
}

int CompactBinsInRange(const int16_t* bins, int n, int lo, int hi, const uint8_t* skip, int* out) {
  // Without a branch: which points match is data-dependent and would mispredict.
  int kept = 0;
  for (int p = 0; p < n; ++p) {
    out[kept] = p;
    kept += (bins[p] >= lo) & (bins[p] <= hi) & !(skip && skip[p]);
  }
  return kept;
}

bool IsPeakAt(const uint16_t* up, const uint16_t* row, const uint16_t* down, int b, int n_rho,
              int threshold) {
  const int c = row[b];
  const auto at = [n_rho](const uint16_t* r, int k) { return k < 0 || k >= n_rho ? 0 : r[k]; };
  return c >= threshold && c > at(up, b - 1) && c > at(up, b) && c > at(up, b + 1) &&
         c > at(row, b - 1) && c >= at(row, b + 1) && c >= at(down, b - 1) &&
         c >= at(down, b) && c >= at(down, b + 1);
}

int RowPeaks(const uint16_t* up, const uint16_t* row, const uint16_t* down, int lo, int hi,
             int n_rho, int threshold, int* out) {
  int found = 0;
  for (int b = lo; b <= hi; ++b) {
    if (IsPeakAt(up, row, down, b, n_rho, threshold)) out[found++] = b;
  }
  return found;
}

int TakeAtLeastAndClear(uint16_t* row, int lo, int hi, int threshold, int* out) {
  int kept = 0;
  for (int b = lo; b <= hi; ++b) {
    out[kept] = b;
    kept += row[b] >= threshold;
    row[b] = 0;
  }
  return kept;
}

namespace {

// Calls sink(p, label) for each p < n in increasing p: label = h mod kHotLabels when bins[p] is
// hot_bins[h], else −1. When the hot bins lie within 64 bins of the first, by a table of their
// labels; else by comparing with each hot bin (the caller's rows have few:
// kMaxHotBinsCompared in zy_index.cc).
template <typename Sink>
void ForEachHotPoint(const int16_t* bins, int n, const int* hot_bins, int n_hot, Sink sink) {
  const int front = hot_bins[0], span = hot_bins[n_hot - 1] - front;
  if (span < 64) {
    int8_t label[64];
    std::fill_n(label, 64, -1);
    for (int h = 0; h < n_hot; ++h) label[hot_bins[h] - front] = static_cast<int8_t>(h % kHotLabels);
    for (int p = 0; p < n; ++p) {
      // Bins below front wrap above span (bins ≥ −kMaxRhoBins, front ≥ 0).
      const unsigned offset = static_cast<unsigned>(bins[p] - front);
      sink(p, offset <= static_cast<unsigned>(span) ? label[offset] : -1);
    }
    return;
  }
  for (int p = 0; p < n; ++p) {
    int label = -1;
    for (int h = 0; h < n_hot; ++h) label = bins[p] == hot_bins[h] ? h % kHotLabels : label;
    sink(p, label);
  }
}

}  // namespace

int HotPointCodes(const int16_t* bins, int n, const int* hot_bins, int n_hot, int* codes) {
  // Without a branch: which points are hot is data-dependent and would mispredict.
  int kept = 0;
  ForEachHotPoint(bins, n, hot_bins, n_hot, [&](int p, int label) {
    codes[kept] = p * kHotLabels + (label & (kHotLabels - 1));
    kept += label >= 0;
  });
  return kept;
}

void HotPointsOfRows(const uint64_t* masks, int words, const int* index, int m,
                     const uint64_t* at_least, int w, uint64_t rows, uint64_t* row_points) {
  const int point_words = (m + 63) / 64;
  for (uint64_t left = rows; left; left &= left - 1) {
    std::fill_n(row_points + std::countr_zero(left) * point_words, point_words, 0);
  }
  for (int q = 0; q < m; ++q) {
    const uint64_t* h = masks + static_cast<size_t>(index[q]) * kHotLabels * words;
    uint64_t hot = 0;
    for (int k = 0; k < kHotLabels; ++k) hot |= h[k * words + w] & at_least[k * words + w];
    for (uint64_t b = hot; b; b &= b - 1) {
      row_points[std::countr_zero(b) * point_words + (q >> 6)] |= uint64_t{1} << (q & 63);
    }
  }
}

void IsolatedInLayer(const double* x, const double* y, const int32_t* hits, int m, int max_hits,
                     double half_window_cm, int max_neighbours, int dense_hits, int base,
                     std::vector<int>* out) {
  for (int c = 0; c < m; ++c) {
    if (hits[c] > max_hits) continue;
    // Branch-free over the layer (the window test is data-dependent and would mispredict).
    int neighbours = 0;
    bool dense = false;
    for (int d = 0; d < m; ++d) {
      const bool in = (d != c) & (std::abs(x[d] - x[c]) < half_window_cm) &
                      (std::abs(y[d] - y[c]) < half_window_cm);
      neighbours += in;
      dense |= in & (hits[d] > dense_hits);
    }
    if (neighbours <= max_neighbours && !dense) out->push_back(base + c);
  }
}

uint32_t NearLine8(const double* x, const double* y, const double* z, const int32_t* hits,
                   const int* owner, int count, double ax, double bx, double ay, double by,
                   int max_hits, double limit_cm) {
  uint32_t near = 0;
  for (int c = 0; c < count; ++c) {
    const bool maybe = (owner[c] < 0) & (hits[c] <= max_hits) &
                       (std::abs(x[c] - (ax + bx * z[c])) <= limit_cm) &
                       (std::abs(y[c] - (ay + by * z[c])) <= limit_cm);
    near |= static_cast<uint32_t>(maybe) << c;
  }
  return near;
}

bool InsideAndLayerStarts(const Hit* hits, int n, int n_i, int n_j, int n_layers, bool* inside,
                          int* start) {
  bool all = true;
  for (int h = 0; h < n; ++h) all &= (hits[h].i < n_i) & (hits[h].j < n_j) & (hits[h].k < n_layers);
  *inside = all;
  if (!all) return false;
  int prev = 0;
  start[0] = 0;
  for (int h = 0; h < n; ++h) {
    const int k = hits[h].k;
    if (k == prev) continue;
    if (k < prev) return false;
    for (int l = prev + 1; l <= k; ++l) start[l] = h;
    prev = k;
  }
  for (int l = prev + 1; l <= n_layers; ++l) start[l] = n;
  return true;
}

}  // namespace sdhcal::kernels::plain

namespace sdhcal::kernels {

const Kernels kPlainKernels = {
    .level = SimdLevel::kPlain,
    .rho_bins = plain::RhoBins,
    .compact_bins_in_range = plain::CompactBinsInRange,
    .row_peaks = plain::RowPeaks,
    .take_at_least_and_clear = plain::TakeAtLeastAndClear,
    .hot_point_codes = plain::HotPointCodes,
    .count_at_least = CountAtLeast,
    .hot_points_of_rows = plain::HotPointsOfRows,
    .isolated_in_layer = plain::IsolatedInLayer,
    .near_line8 = plain::NearLine8,
    .inside_and_layer_starts = plain::InsideAndLayerStarts,
};

}  // namespace sdhcal::kernels
