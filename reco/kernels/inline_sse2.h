// Inline helpers in SSE2 (every x86-64 CPU has it) for two loops of the stages that run per hit
// or per point inside a stage's own loop, where a call through the kernels' table per element
// would cost more than the loop itself: a cluster's pad sums (clustering.cc) and a point set's
// bounding box (hough_row.cc). Not a SIMD level: both levels use them, and each has a plain
// C++ form for other CPUs. Kept because the compiler does not vectorise the plain forms (the
// min/max of doubles with NaN, the 16-bit lanes of a hit): measured ~2 µs an 80 GeV event
// (docs/ARCHITECTURE.md).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "core/event.h"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace sdhcal::kernels {

/// i and j of a cluster's pads: sums (< 2^31), minima and maxima over the hits added.
struct PadExtent {
  int sum_i = 0, sum_j = 0, min_i = 0, max_i = 0, min_j = 0, max_j = 0;
};

#if defined(__SSE2__)
// In vector lanes: a hit's bytes (i, j, k, threshold, …) widened to 16 bits for the minima and
// maxima, to 32 bits for the sums.
class PadSums {
 public:
  explicit PadSums(const Hit& h) : min_(Widen(h)), max_(min_), sum_(Sum32(min_)) {}
  void Add(const Hit& h) {
    const __m128i v = Widen(h);
    min_ = _mm_min_epi16(min_, v);
    max_ = _mm_max_epi16(max_, v);
    sum_ = _mm_add_epi32(sum_, Sum32(v));
  }
  PadExtent Result() const {
    PadExtent e;
    e.min_i = _mm_extract_epi16(min_, 0);
    e.min_j = _mm_extract_epi16(min_, 1);
    e.max_i = _mm_extract_epi16(max_, 0);
    e.max_j = _mm_extract_epi16(max_, 1);
    e.sum_i = _mm_cvtsi128_si32(sum_);
    e.sum_j = _mm_cvtsi128_si32(_mm_srli_si128(sum_, 4));
    return e;
  }

 private:
  static_assert(sizeof(Hit) == 8);
  static __m128i Widen(const Hit& h) {
    return _mm_unpacklo_epi8(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(&h)),
                             _mm_setzero_si128());
  }
  static __m128i Sum32(__m128i v16) { return _mm_unpacklo_epi16(v16, _mm_setzero_si128()); }
  __m128i min_, max_, sum_;
};
#else
class PadSums {
 public:
  explicit PadSums(const Hit& h) {
    e_.min_i = e_.max_i = h.i;
    e_.min_j = e_.max_j = h.j;
    e_.sum_i = h.i;
    e_.sum_j = h.j;
  }
  void Add(const Hit& h) {
    e_.min_i = std::min<int>(e_.min_i, h.i);
    e_.max_i = std::max<int>(e_.max_i, h.i);
    e_.min_j = std::min<int>(e_.min_j, h.j);
    e_.max_j = std::max<int>(e_.max_j, h.j);
    e_.sum_i += h.i;
    e_.sum_j += h.j;
  }
  PadExtent Result() const { return e_; }

 private:
  PadExtent e_;
};
#endif

/// The bounding box of n ≥ 1 points (z[p], u[p]) (cm) into lo/hi, and whether every coordinate
/// is finite (a NaN or infinity may be left out of the extremes).
inline bool BoundingBox(const double* z, const double* u, size_t n, double* z_lo, double* z_hi,
                        double* u_lo, double* u_hi) {
  *z_lo = *z_hi = z[0];
  *u_lo = *u_hi = u[0];
  bool finite = std::isfinite(z[0]) & std::isfinite(u[0]);
  size_t p = 0;
#if defined(__SSE2__)
  // Two points per step. v − v is +0 (all bits zero) for a finite v and NaN otherwise, so
  // OR-ing the differences flags a NaN or infinity (which min/max alone could drop).
  __m128d zl = _mm_set1_pd(*z_lo), zh = zl, ul = _mm_set1_pd(*u_lo), uh = ul;
  __m128d bad = _mm_setzero_pd();
  for (; p + 2 <= n; p += 2) {
    const __m128d vz = _mm_loadu_pd(z + p), vu = _mm_loadu_pd(u + p);
    zl = _mm_min_pd(zl, vz);
    zh = _mm_max_pd(zh, vz);
    ul = _mm_min_pd(ul, vu);
    uh = _mm_max_pd(uh, vu);
    bad = _mm_or_pd(bad, _mm_or_pd(_mm_sub_pd(vz, vz), _mm_sub_pd(vu, vu)));
  }
  double lanes[2];
  const auto reduce = [&lanes](__m128d v, bool low) {
    _mm_storeu_pd(lanes, v);
    return low ? std::min(lanes[0], lanes[1]) : std::max(lanes[0], lanes[1]);
  };
  *z_lo = reduce(zl, true);
  *z_hi = reduce(zh, false);
  *u_lo = reduce(ul, true);
  *u_hi = reduce(uh, false);
  finite &= _mm_movemask_epi8(_mm_cmpeq_epi8(_mm_castpd_si128(bad), _mm_setzero_si128())) == 0xFFFF;
#endif
  for (; p < n; ++p) {
    finite &= std::isfinite(z[p]) & std::isfinite(u[p]);
    *z_lo = std::min(*z_lo, z[p]);
    *z_hi = std::max(*z_hi, z[p]);
    *u_lo = std::min(*u_lo, u[p]);
    *u_hi = std::max(*u_hi, u[p]);
  }
  return finite;
}

}  // namespace sdhcal::kernels
