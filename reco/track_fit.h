// Stage 7 (paper §3.1, SPEC §3.7): least-χ² straight lines x(z) and y(z) through a track's
// clusters, with σ² = (transverse cluster size · pad pitch)² / 12.
#pragma once

#include <limits>
#include <span>

#include "reco/clustering.h"

namespace sdhcal {

/// u(z) = intercept_cm + slope · z (u = x or y, cm). ndf = N_layers − 2.
struct LineFit {
  double intercept_cm = 0;  ///< u at z = 0, cm
  double slope = 0;         ///< du/dz, dimensionless
  double chi2 = 0;
  int ndf = 0;
  bool ok = false;          ///< false when the clusters span fewer than 2 distinct z
  double At(double z_cm) const { return intercept_cm + slope * z_cm; }
  /// χ²/ndf; +infinity when ndf ≤ 0 or the fit failed.
  double Chi2PerNdf() const {
    return ok && ndf > 0 ? chi2 / ndf : std::numeric_limits<double>::infinity();
  }
};

/// Both views of a track fit. n_layers counts distinct layers among the clusters.
struct TrackFit {
  LineFit x;
  LineFit y;
  int n_layers = 0;
  bool ok() const { return x.ok && y.ok; }
};

/// Fits the clusters `ids` of `clusters`. σ_x² = (size_i · pad_pitch_cm)²/12, and likewise
/// σ_y² with size_j (the paper writes "size divided by 12"; the squared form is the variance
/// of a uniform width, as in the original code). Fewer than 2 distinct layers gives ok=false.
TrackFit FitTrack(const Clusters& clusters, std::span<const int> ids, double pad_pitch_cm);

}  // namespace sdhcal
