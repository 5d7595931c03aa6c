#include "reco/growth.h"

#include <algorithm>
#include <bit>
#include <cmath>

#include "core/avx512_intrinsics.h"

namespace sdhcal {

double DistanceToLine(const TrackFit& fit, double x_cm, double y_cm, double z_cm) {
  // Line through (a_x, a_y, 0) with direction (b_x, b_y, 1).
  const double px = x_cm - fit.x.intercept_cm, py = y_cm - fit.y.intercept_cm, pz = z_cm;
  const double dx = fit.x.slope, dy = fit.y.slope, dz = 1.0;
  const double cx = py * dz - pz * dy, cy = pz * dx - px * dz, cz = px * dy - py * dx;
  return std::sqrt((cx * cx + cy * cy + cz * cz) / (dx * dx + dy * dy + dz * dz));
}

namespace {

// A point of the plane z whose in-plane offset from the line's crossing, e, has a component
// above this limit is farther than max_distance_cm from the line: its distance is at least
// |e| / |d| for the direction d = (b_x, b_y, 1) (e is perpendicular to the z axis), so
// |e_x| > max · |d| suffices. The relative and absolute margins of 1e-9 are far above the
// rounding of both computations (~1e-15 relative), so only points that DistanceToLine puts
// beyond max_distance_cm are left out, and the result is the same.
double InPlaneLimit(const TrackFit& fit, double max_distance_cm) {
  const double norm = std::sqrt(fit.x.slope * fit.x.slope + fit.y.slope * fit.y.slope + 1.0);
  return max_distance_cm * norm * (1 + 1e-9) + 1e-9;
}

#if SDHCAL_HAVE_AVX512
// The first test of GrowTrack's loop for clusters [c, c + 8) (lanes of `valid`), from the
// column copies: owner < 0, n_hits ≤ max, and both in-plane offsets within `limit`, each
// computed as LineFit::At (intercept + slope · z, no FMA) so that the bits are the same.
SDHCAL_AVX512 uint32_t MaybeNear(const Clusters& cl, const int* owner, int c, __mmask8 valid,
                                 const TrackFit& fit, int max_hits, double limit) {
  const __m256i own = _mm256_maskz_loadu_epi32(valid, owner + c);
  const __m256i hits = _mm256_maskz_loadu_epi32(valid, cl.n_hits.data() + c);
  __mmask8 m = _mm256_mask_cmplt_epi32_mask(valid, own, _mm256_setzero_si256());
  m = _mm256_mask_cmple_epi32_mask(m, hits, _mm256_set1_epi32(max_hits));
  const __m512d z = _mm512_maskz_loadu_pd(valid, cl.z_cm.data() + c);
  const __m512d x = _mm512_maskz_loadu_pd(valid, cl.x_cm.data() + c);
  const __m512d y = _mm512_maskz_loadu_pd(valid, cl.y_cm.data() + c);
  const __m512d ex = _mm512_sub_pd(x, _mm512_add_pd(_mm512_set1_pd(fit.x.intercept_cm),
                                                    _mm512_mul_pd(_mm512_set1_pd(fit.x.slope), z)));
  const __m512d ey = _mm512_sub_pd(y, _mm512_add_pd(_mm512_set1_pd(fit.y.intercept_cm),
                                                    _mm512_mul_pd(_mm512_set1_pd(fit.y.slope), z)));
  const __m512d lim = _mm512_set1_pd(limit);
  m = _mm512_mask_cmp_pd_mask(m, _mm512_abs_pd(ex), lim, _CMP_LE_OQ);
  m = _mm512_mask_cmp_pd_mask(m, _mm512_abs_pd(ey), lim, _CMP_LE_OQ);
  return m;
}
#endif

}  // namespace

int GrowTrack(const Clusters& clusters, const GrowthConfig& config, double pad_pitch_cm,
              std::span<const int> owner, std::vector<int>* track, TrackFit* fit) {
  if (!config.enabled || track->empty()) return 0;
  int added_total = 0;
  const int n_layers = static_cast<int>(clusters.layer_begin.size()) - 1;
  for (int iteration = 0; iteration < config.max_iterations && fit->ok(); ++iteration) {
    const int first = clusters[track->front()].layer, last = clusters[track->back()].layer;
    const int k_lo = std::max(0, first - config.layer_margin);
    const int k_hi = std::min(n_layers - 1, last + config.layer_margin);
    const size_t before = track->size();
    const double limit = InPlaneLimit(*fit, config.max_distance_cm);
    const int c_end = clusters.LayerBegin(k_hi + 1);
    int c = clusters.LayerBegin(k_lo);
    // The exact tests of a cluster that passed the first one.
    const auto consider = [&](int q) {
      const Cluster& cl = clusters[q];
      if (DistanceToLine(*fit, cl.x_cm, cl.y_cm, cl.z_cm) > config.max_distance_cm) return;
      // The original members are sorted; binary search them (new ones are appended).
      if (std::binary_search(track->begin(), track->begin() + before, q)) return;
      track->push_back(q);
    };
#if SDHCAL_HAVE_AVX512
    if (UseAvx512() && clusters.x_cm.size() == clusters.clusters.size() &&
        owner.size() >= clusters.clusters.size()) {
      // Eight clusters a test; the few that pass take the exact tests below, in order. The
      // track's own clusters pass the first test and are most of those: they are left out
      // here, found by walking the sorted members alongside (a binary search each cost more).
      size_t member = static_cast<size_t>(
          std::lower_bound(track->begin(), track->begin() + before, c) - track->begin());
      for (; c < c_end; c += 8) {
        const __mmask8 valid = static_cast<__mmask8>(FirstLanes(c_end - c));
        uint32_t members = 0;
        for (; member < before && (*track)[member] < c + 8; ++member) {
          members |= 1u << ((*track)[member] - c);
        }
        for (uint32_t m =
                 MaybeNear(clusters, owner.data(), c, valid, *fit, config.max_cluster_hits, limit) &
                 ~members;
             m; m &= m - 1) {
          consider(c + std::countr_zero(m));
        }
      }
    }
#endif
    for (; c < c_end; ++c) {
      // Most clusters are far from the line: a test without square root or division first,
      // all conditions in one branch (each alone would mispredict).
      const Cluster& cl = clusters[c];
      const bool maybe = (owner[c] < 0) & (cl.n_hits <= config.max_cluster_hits) &
                         (std::abs(cl.x_cm - fit->x.At(cl.z_cm)) <= limit) &
                         (std::abs(cl.y_cm - fit->y.At(cl.z_cm)) <= limit);
      if (maybe) consider(c);
    }
    const int added = static_cast<int>(track->size() - before);
    if (added == 0) break;
    std::inplace_merge(track->begin(), track->begin() + before, track->end());
    added_total += added;
    *fit = FitTrack(clusters, *track, pad_pitch_cm);
  }
  return added_total;
}

}  // namespace sdhcal
