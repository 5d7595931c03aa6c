// The reconstruction's hot loops as kernels on plain data (spans as pointer and count, ρ bins,
// vote counts, bit masks), behind one table of function pointers per SIMD level (issue 30, in
// the manner of simdjson's `implementation` and Highway's dispatch table). Each kernel has a
// plain C++ version written for reading (plain.cc) and, where it pays, SSE2 (sse2.cc) and
// AVX-512 (avx512_*.cc) ones. The table of the active level (simd_level.h) is chosen once at
// start-up; the stages call Active().kernel(...) and contain no intrinsics and no test of the
// level. Every version of a kernel gives the same bits: the same double operations in the
// same order (no fused multiply-add, -ffp-contract=off), the same lists in the same order.
// Where a kernel has no vector version, a level's table holds the plain one.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/event.h"
#include "reco/kernels/simd_level.h"

namespace sdhcal::kernels {

/// Most ρ bins an axis may have (bins are stored as 16-bit numbers, kRhoOutside below them).
inline constexpr int kMaxRhoBins = 16000;

/// ρ bin stored for a point that falls off the ρ axis (below every bin of the axis).
inline constexpr int16_t kRhoOutside = -kMaxRhoBins;

/// floor(t) for |t| < 16384 without a libm call (vectorisable); every ρ bin of the
/// reconstruction is computed with it, so all agree.
inline int FloorToBin(double t) { return static_cast<int>(t + 16384.0) - 16384; }

/// The ρ axis at one θ sample: ρ bin of (z, u) = FloorToBin((z·cos + u·sin − rho_min)·inv_bin),
/// on the axis when in [0, n_rho). cm, and 1/cm for inv_bin.
struct RhoAxis {
  double cos_theta = 1, sin_theta = 0, rho_min = 0, inv_bin = 1;
  int n_rho = 0;
};

/// What rho_bins found in one row.
struct RowBins {
  int outside = 0;  ///< points off the ρ axis
  int lo = 0;       ///< lowest bin on the axis (lo > hi: none)
  int hi = -1;      ///< highest bin on the axis
};

/// Labels of the hot bins of one θ′ row of the (z, y) index (ZyIndex::kClasses).
inline constexpr int kHotLabels = 4;

/// The table. Index bases are 0; counts are ≥ 0; "room" is the size an output needs.
struct Kernels {
  SimdLevel level;

  /// ρ bins of the n points (z[p], u[p]) on `axis` into out[0, n), kRhoOutside off the axis,
  /// and their range. `on_axis`: the caller knows every point is on the axis (no test then).
  RowBins (*rho_bins)(const RhoAxis& axis, const double* z, const double* u, int n, bool on_axis,
                      int16_t* out);

  /// Writes to out, in increasing p, every p < n with lo ≤ bins[p] ≤ hi and !(skip && skip[p])
  /// (skip may be null); returns how many. out needs room for n entries (those past the count
  /// may be overwritten).
  int (*compact_bins_in_range)(const int16_t* bins, int n, int lo, int hi, const uint8_t* skip,
                               int* out);

  /// The peaks among bins [lo, hi] of `row` (0 ≤ lo ≤ hi < n_rho) to out, in increasing bin:
  /// count ≥ threshold (≥ 1), above the 4 neighbours of lower flat index (the row `up` and the
  /// bin to the left) and not below the other 4; neighbours off the ρ axis count 0, and `up` and
  /// `down` are rows of n_rho (zeros beyond the θ axis, with 16 readable entries past the end).
  /// Returns how many (room: hi − lo + 1).
  int (*row_peaks)(const uint16_t* up, const uint16_t* row, const uint16_t* down, int lo, int hi,
                   int n_rho, int threshold, int* out);

  /// The bins b of row[lo, hi] (0 ≤ lo ≤ hi) with row[b] ≥ threshold, in increasing b, to out
  /// (room: hi − lo + 17); row[lo, hi] is zeroed. Returns how many.
  int (*take_at_least_and_clear)(uint16_t* row, int lo, int hi, int threshold, int* out);

  /// For each p < n whose bin bins[p] is hot_bins[h] for some h < n_hot, appends
  /// p · kHotLabels + h mod kHotLabels to codes, in increasing p (room: n + 16). hot_bins
  /// (n_hot ≥ 1) are increasing, ≥ 0 and below kMaxRhoBins. Returns how many.
  int (*hot_point_codes)(const int16_t* bins, int n, const int* hot_bins, int n_hot, int* codes);

  /// out[l] (l < lanes) gets bit b set when at least `threshold` (≥ 1) of the m masks
  /// masks[index[q] · lanes + l], q < m, have bit b set. *scratch is a caller-owned buffer.
  void (*count_at_least)(const uint64_t* masks, int lanes, const int* index, int m, int threshold,
                         std::vector<uint64_t>* scratch, uint64_t* out);

  /// For each bit r of `rows` (samples of word w of masks of `words` words per label):
  /// row_points[r · point_words + …] (point_words = ⌈m / 64⌉) gets bit q set when, for some
  /// label k, bit r is set in masks[index[q] · kHotLabels · words + k · words + w] and in
  /// at_least[k · words + w]. Other entries are left alone.
  void (*hot_points_of_rows)(const uint64_t* masks, int words, const int* index, int m,
                             const uint64_t* at_least, int w, uint64_t rows, uint64_t* row_points);

  /// Isolation of one layer's m clusters (barycentres x, y in cm, hit counts): appends
  /// base + c, in increasing c, for every c with hits[c] ≤ max_hits that has at most
  /// max_neighbours other clusters d with |x_d − x_c| < half_window_cm and |y_d − y_c| <
  /// half_window_cm, none of them with more than dense_hits hits.
  void (*isolated_in_layer)(const double* x, const double* y, const int32_t* hits, int m,
                            int max_hits, double half_window_cm, int max_neighbours,
                            int dense_hits, int base, std::vector<int>* out);

  /// Growth's first test for clusters [0, count) (count ≤ 8) of the columns x, y, z (cm),
  /// hits and owner: bit c set when owner[c] < 0, hits[c] ≤ max_hits and both in-plane
  /// offsets |x − (ax + bx·z)|, |y − (ay + by·z)| are ≤ limit_cm (LineFit::At's expression).
  uint32_t (*near_line8)(const double* x, const double* y, const double* z, const int32_t* hits,
                         const int* owner, int count, double ax, double bx, double ay, double by,
                         int max_hits, double limit_cm);

  /// Whether every hit lies in [0, n_i) × [0, n_j) × [0, n_layers) (all ≥ 1), to *inside; when
  /// it does, returns whether the hits are in layer order, with start[k] then where layer k
  /// starts (k = 0 … n_layers; start has room for n_layers + 2).
  bool (*inside_and_layer_starts)(const Hit* hits, int n, int n_i, int n_j, int n_layers,
                                  bool* inside, int* start);
};

/// The plain table (plain.cc), the SSE2 one (sse2.cc) and the AVX-512 one (avx512_stages.cc);
/// a build without SSE2 or AVX-512 has the plain table under those names. Constant-initialised,
/// so usable during static start-up.
extern const Kernels kPlainKernels;
extern const Kernels kSse2Kernels;
extern const Kernels kAvx512Kernels;
/// The table of `level`.
inline const Kernels& KernelsFor(SimdLevel level) {
  return level == SimdLevel::kAvx512 ? kAvx512Kernels
         : level == SimdLevel::kSse2 ? kSse2Kernels
                                      : kPlainKernels;
}

namespace internal {
/// The table in use: the plain one until start-up chooses (simd_level.cc), then the one of
/// ActiveSimdLevel().
extern const Kernels* active;
}  // namespace internal

/// The table in use (ActiveSimdLevel()): one load of a pointer.
inline const Kernels& Active() { return *internal::active; }

}  // namespace sdhcal::kernels
