#include "reco/hough_peaks.h"

#include <algorithm>
#include <cstdlib>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace sdhcal {

void FindPeaks(const HoughAccumulator& acc, std::vector<HoughPeak>* peaks) {
  peaks->clear();
  const int nr = acc.n_rho;
  for (const int flat : acc.hot_bins) {
    const int i = flat / nr, b = flat % nr;
    const int count = acc.counts[flat];
    bool is_max = true;
    for (int di = -1; di <= 1 && is_max; ++di) {
      for (int db = -1; db <= 1; ++db) {
        if (di == 0 && db == 0) continue;
        const int other = acc.Count(i + di, b + db);
        const int other_flat = (i + di) * nr + (b + db);
        if (other > count || (other == count && other_flat < flat)) {
          is_max = false;
          break;
        }
      }
    }
    if (is_max) peaks->push_back({i, b, count});
  }
  std::sort(peaks->begin(), peaks->end(), [nr](const HoughPeak& a, const HoughPeak& b) {
    if (a.votes != b.votes) return a.votes > b.votes;
    return a.theta_index * nr + a.rho_bin < b.theta_index * nr + b.rho_bin;
  });
}

bool FindBestBin(const HoughAccumulator& acc, HoughPeak* best) {
  int best_flat = -1, best_count = 0;
  for (const int flat : acc.hot_bins) {
    const int count = acc.counts[flat];
    if (count > best_count || (count == best_count && flat < best_flat)) {
      best_count = count;
      best_flat = flat;
    }
  }
  if (best_flat < 0) return false;
  *best = {best_flat / acc.n_rho, best_flat % acc.n_rho, best_count};
  return true;
}

void CollectPeakPoints(const HoughAccumulator& acc, const HoughPeak& peak, int collect_rho_bins,
                       const uint8_t* skip, std::vector<int>* points) {
  points->clear();
  if (peak.theta_index < acc.first_theta || peak.theta_index >= acc.end_theta) return;
  // Bins on the axis within ±collect_rho_bins of the peak: [lo, hi] ⊂ [0, n_rho).
  const int lo = std::max(0, peak.rho_bin - collect_rho_bins);
  const int hi = std::min(acc.n_rho - 1, peak.rho_bin + collect_rho_bins);
  if (lo > hi) return;
  const int16_t* bins = acc.PointBinRow(peak.theta_index);
  const int n = acc.n_points;
  // Written branch-free: every point is stored at out[kept] and kept advances when it is
  // taken (the data-dependent branches of a plain loop mispredict).
  points->resize(n + 8);
  int* out = points->data();
  int kept = 0, p = 0;
#if defined(__SSE2__)
  // Eight bins per compare.
  const __m128i below = _mm_set1_epi16(static_cast<int16_t>(lo - 1));
  const __m128i above = _mm_set1_epi16(static_cast<int16_t>(hi + 1));
  const __m128i zero = _mm_setzero_si128();
  for (; p + 8 <= n; p += 8) {
    const __m128i b = _mm_loadu_si128(reinterpret_cast<const __m128i*>(bins + p));
    const __m128i in = _mm_and_si128(_mm_cmpgt_epi16(b, below), _mm_cmplt_epi16(b, above));
    unsigned mask = static_cast<unsigned>(_mm_movemask_epi8(_mm_packs_epi16(in, zero)));
    if (skip) {
      const __m128i s = _mm_loadl_epi64(reinterpret_cast<const __m128i*>(skip + p));
      mask &= static_cast<unsigned>(_mm_movemask_epi8(_mm_cmpeq_epi8(s, zero)));
    }
    if (!mask) continue;
    for (int lane = 0; lane < 8; ++lane) {
      out[kept] = p + lane;
      kept += (mask >> lane) & 1;
    }
  }
#endif
  for (; p < n; ++p) {
    out[kept] = p;
    kept += bins[p] >= lo && bins[p] <= hi && !(skip && skip[p]);
  }
  points->resize(kept);
}

}  // namespace sdhcal
