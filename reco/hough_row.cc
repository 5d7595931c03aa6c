#include "reco/hough_row.h"

#include <algorithm>
#include <cmath>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "core/simd_clones.h"
#include "core/simd_level.h"
#include "reco/hough_avx512.h"

namespace sdhcal {

PointBox::PointBox(std::span<const double> z, std::span<const double> u) {
  const size_t n = z.size();
  if (n == 0) return;
  z_lo = z_hi = z[0];
  u_lo = u_hi = u[0];
  size_t p = 0;
#if defined(__SSE2__)
  // Two points per step. v − v is +0 (all bits zero) for a finite v and NaN otherwise, so
  // OR-ing the differences flags a NaN or infinity (which min/max alone could drop).
  __m128d zl = _mm_set1_pd(z_lo), zh = zl, ul = _mm_set1_pd(u_lo), uh = ul;
  __m128d bad = _mm_setzero_pd();
  for (; p + 2 <= n; p += 2) {
    const __m128d vz = _mm_loadu_pd(z.data() + p), vu = _mm_loadu_pd(u.data() + p);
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
  z_lo = reduce(zl, true);
  z_hi = reduce(zh, false);
  u_lo = reduce(ul, true);
  u_hi = reduce(uh, false);
  finite = _mm_movemask_epi8(_mm_cmpeq_epi8(_mm_castpd_si128(bad), _mm_setzero_si128())) == 0xFFFF;
#endif
  for (; p < n; ++p) {
    finite &= std::isfinite(z[p]) & std::isfinite(u[p]);
    z_lo = std::min(z_lo, z[p]);
    z_hi = std::max(z_hi, z[p]);
    u_lo = std::min(u_lo, u[p]);
    u_hi = std::max(u_hi, u[p]);
  }
  finite &= std::isfinite(z[0]) & std::isfinite(u[0]);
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

namespace {

SDHCAL_SIMD_CLONES
RowBins RhoBinsPlain(const HoughBinning& binning, int i, std::span<const double> z,
                     std::span<const double> u, int16_t* out, bool on_axis) {
  const double c = binning.cos_theta()[i], s = binning.sin_theta()[i];
  const double rho_min = binning.rho_min(), inv = binning.inv_rho_bin();
  const int nr = binning.n_rho();
  const int n = static_cast<int>(z.size());
  const double* zp = z.data();
  const double* up = u.data();
  // The same expression as HoughBinning::RhoBin, so both give the same bin to the last bit.
  if (on_axis) {
    // Every bin is on the axis: no test per point.
    int16_t lo = static_cast<int16_t>(nr), hi = -1;
    for (int p = 0; p < n; ++p) {
      const int16_t v =
          static_cast<int16_t>(HoughBinning::FloorToBin((zp[p] * c + up[p] * s - rho_min) * inv));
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
    const int b = HoughBinning::FloorToBin((zp[p] * c + up[p] * s - rho_min) * inv);
    const bool in = b >= 0 && b < nr;
    outside += !in;
    const int16_t v = static_cast<int16_t>(in ? b : kRhoOutside);
    out[p] = v;
    lo = std::min(lo, static_cast<uint16_t>(v));
    hi = std::max(hi, v);
  }
  if (outside == n) return {outside, 0, -1};
  return {outside, lo, hi};
}

}  // namespace

RowBins RhoBinsAtTheta(const HoughBinning& binning, int i, std::span<const double> z,
                       std::span<const double> u, int16_t* out, const PointBox* box) {
  const bool on_axis = box && box->OnAxis(binning, i);
#if SDHCAL_HAVE_AVX512
  if (UseAvx512()) {
    return avx512::RhoBins(binning.cos_theta()[i], binning.sin_theta()[i], binning.rho_min(),
                           binning.inv_rho_bin(), binning.n_rho(), z.data(), u.data(),
                           static_cast<int>(z.size()), on_axis, out);
  }
#endif
  return RhoBinsPlain(binning, i, z, u, out, on_axis);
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

int CountRowListing(const int16_t* bins, int n, bool any_outside, uint16_t* row, int threshold,
                    std::vector<int>* out) {
  const size_t start = out->size();
  const uint16_t at = static_cast<uint16_t>(threshold);
  if (!any_outside) {
    for (int p = 0; p < n; ++p) {
      if (++row[bins[p]] == at) out->push_back(bins[p]);
    }
  } else {
    for (int p = 0; p < n; ++p) {
      if (bins[p] != kRhoOutside && ++row[bins[p]] == at) out->push_back(bins[p]);
    }
  }
  // In the order the bins reached the threshold: sort them (rarely more than one).
  if (out->size() - start > 1) {
    std::sort(out->begin() + static_cast<std::ptrdiff_t>(start), out->end());
  }
  return static_cast<int>(out->size() - start);
}

namespace {

// lanes[m]: the lanes set in the 4-bit mask m, in increasing order, then zeros (lane l of a
// group of four is index base + l); count[m]: how many (the baseline x86-64 has no popcount
// instruction).
struct LaneTable {
  alignas(16) int32_t lanes[16][4] = {};
  int count[16] = {};
  constexpr LaneTable() {
    for (int m = 0; m < 16; ++m) {
      for (int l = 0; l < 4; ++l) {
        if (m >> l & 1) lanes[m][count[m]++] = l;
      }
    }
  }
};
constexpr LaneTable kLanes;

#if defined(__SSE2__)
// Writes base + l for each 16-bit lane l of `keep` (all-ones or zero) that is set to
// out[kept …], in increasing l, without branches; returns the new count. Writes 8 entries
// past `kept` whatever the count.
int CompactLanes(__m128i keep, int base, int* out, int kept) {
  // One mask bit per lane (lanes are all-ones or zero, so packing keeps them).
  const unsigned mask =
      static_cast<unsigned>(_mm_movemask_epi8(_mm_packs_epi16(keep, _mm_setzero_si128())));
  const auto lanes = [](unsigned m) {
    return _mm_load_si128(reinterpret_cast<const __m128i*>(kLanes.lanes[m]));
  };
  const unsigned m_lo = mask & 15u, m_hi = mask >> 4;
  _mm_storeu_si128(reinterpret_cast<__m128i*>(out + kept),
                   _mm_add_epi32(_mm_set1_epi32(base), lanes(m_lo)));
  kept += kLanes.count[m_lo];
  _mm_storeu_si128(reinterpret_cast<__m128i*>(out + kept),
                   _mm_add_epi32(_mm_set1_epi32(base + 4), lanes(m_hi)));
  return kept + kLanes.count[m_hi];
}
#endif

}  // namespace

int CompactBinsInRange(const int16_t* bins, int n, int lo, int hi, const uint8_t* skip, int* out) {
#if SDHCAL_HAVE_AVX512
  if (UseAvx512() && lo >= 0) return avx512::CompactBinsInRange(bins, n, lo, hi, skip, out);
#endif
  int kept = 0;
  int p = 0;
#if defined(__SSE2__)
  const __m128i below = _mm_set1_epi16(static_cast<int16_t>(lo - 1));
  const __m128i above = _mm_set1_epi16(static_cast<int16_t>(hi + 1));
  const __m128i zero = _mm_setzero_si128();
  for (; p + 8 <= n; p += 8) {
    // Signed compares: kRhoOutside is below any lo ≥ 0.
    const __m128i b = _mm_loadu_si128(reinterpret_cast<const __m128i*>(bins + p));
    __m128i keep = _mm_and_si128(_mm_cmpgt_epi16(b, below), _mm_cmplt_epi16(b, above));
    if (skip) {
      // skip bytes widened to 16-bit lanes: 0 ⇔ kept.
      const __m128i s8 = _mm_loadl_epi64(reinterpret_cast<const __m128i*>(skip + p));
      keep = _mm_and_si128(keep, _mm_cmpeq_epi16(_mm_unpacklo_epi8(s8, zero), zero));
    }
    // The last group writes at most out[p + 7] < n.
    kept = CompactLanes(keep, p, out, kept);
  }
#endif
  for (; p < n; ++p) {
    out[kept] = p;
    kept += (bins[p] >= lo) & (bins[p] <= hi) & !(skip && skip[p]);
  }
  return kept;
}

int AppendAtLeast(const uint16_t* row, int lo, int hi, int threshold, std::vector<int>* out) {
  const size_t start = out->size();
  // Compacted into a local buffer a chunk of bins at a time (a compaction step writes 8
  // entries past its count), then appended at once.
  constexpr int kChunk = 256;
  int chunk[kChunk + 8];
  for (int from = lo; from <= hi; from += kChunk) {
    const int to = std::min(hi, from + kChunk - 1);
    int kept = 0;
    int b = from;
#if defined(__SSE2__)
    // Eight bins per compare: row[b] ≥ threshold ⇔ row[b] − (threshold − 1) saturates above
    // 0. Which bins pass is data-dependent, so they are compacted without branches.
    const __m128i below = _mm_set1_epi16(static_cast<int16_t>(threshold - 1));
    const __m128i zero = _mm_setzero_si128();
    const __m128i ones = _mm_set1_epi16(-1);
    for (; b + 8 <= to + 1; b += 8) {
      const __m128i v = _mm_loadu_si128(reinterpret_cast<const __m128i*>(row + b));
      const __m128i keep = _mm_xor_si128(_mm_cmpeq_epi16(_mm_subs_epu16(v, below), zero), ones);
      kept = CompactLanes(keep, b, chunk, kept);
    }
#endif
    for (; b <= to; ++b) {
      chunk[kept] = b;
      kept += row[b] >= threshold;
    }
    out->insert(out->end(), chunk, chunk + kept);
  }
  return static_cast<int>(out->size() - start);
}

}  // namespace sdhcal
