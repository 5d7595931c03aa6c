// A reconstructed Hough-transform track segment and its observables (SPEC §3.4–3.8).
#pragma once

#include "reco/track_fit.h"

namespace sdhcal {

/// One track. Its clusters are EventReco::track_clusters[cluster_begin, cluster_end),
/// ascending cluster indices (hence by layer).
struct Track {
  int cluster_begin = 0;
  int cluster_end = 0;
  int n_clusters = 0;
  int n_hits = 0;         ///< hits of the track's clusters
  int first_layer = 0;    ///< most upstream layer, 0-based
  int last_layer = 0;     ///< most downstream layer, 0-based
  double theta = 0;       ///< (z, x) peak θ, radians, θ = i·π/N
  double rho_cm = 0;      ///< (z, x) peak ρ bin centre, cm
  double theta_p = 0;     ///< (z, y) peak θ′, radians
  double rho_p_cm = 0;    ///< (z, y) peak ρ′ bin centre, cm
  TrackFit fit;           ///< least-χ² lines x(z), y(z)
  double length_cm = 0;   ///< distance between the most upstream and downstream clusters
  double length_lambda = 0;  ///< length_cm in interaction lengths of the traversed steel
  double angle_rad = 0;   ///< ψ: angle to the incoming direction, 0 … π/2
  bool quality = false;   ///< χ²/ndf below FitConfig::max_chi2ndf in both views
  bool incoming = false;  ///< the incoming hadron's track (SPEC §3.8)
};

}  // namespace sdhcal
