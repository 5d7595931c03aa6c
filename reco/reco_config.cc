#include "reco/reco_config.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace sdhcal {
namespace {

void Require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("reconstruction settings: " + what);
}

}  // namespace

void RecoConfig::Validate(const Geometry& g) const {
  const RecoConfig& c = *this;
  Require(c.isolation.max_hits >= 1, "isolation.max_hits (--ht_max_cluster_hits) must be >= 1");
  Require(c.isolation.half_window_cm > 0,
          "isolation.half_window_cm (--ht_isolation_half_window_cm) must be > 0");
  Require(c.isolation.max_neighbours >= 0,
          "isolation.max_neighbours (--ht_isolation_max_neighbours) must be >= 0");
  Require(c.hough.n_theta >= 2 && c.hough.n_theta <= 10000,
          "hough.n_theta (--ht_theta_bins) must be in 2 … 10000");
  Require(c.hough.rho_bin_cm > 0, "hough.rho_bin_cm (--ht_rho_bin_cm) must be > 0");
  Require(c.hough.rho_max_cm > c.hough.rho_min_cm,
          "hough.rho_max_cm (--ht_rho_max_cm) must exceed hough.rho_min_cm (--ht_rho_min_cm)");
  Require((c.hough.rho_max_cm - c.hough.rho_min_cm) / c.hough.rho_bin_cm <= 16000,
          "too many rho bins (--ht_rho_min_cm, --ht_rho_max_cm, --ht_rho_bin_cm: at most 16000)");
  Require(c.hough.min_votes >= 2 && c.hough.min_votes <= 60000,
          "hough.min_votes (--ht_min_votes) must be in 2 … 60000");
  Require(c.hough.collect_rho_bins >= 0,
          "hough.collect_rho_bins (--ht_collect_rho_bins) must be >= 0");
  Require(c.cleaning.layer_window >= 1, "cleaning.layer_window (--ht_clean_layers) must be >= 1");
  Require(c.cleaning.min_neighbours >= 0,
          "cleaning.min_neighbours (--ht_clean_min_neighbours) must be >= 0");
  Require(c.cleaning.min_clusters >= 2, "cleaning.min_clusters (--ht_min_clusters) must be >= 2");
  Require(c.growth.max_distance_cm >= 0,
          "growth.max_distance_cm (--ht_grow_distance_cm) must be >= 0");
  Require(c.growth.layer_margin >= 0, "growth.layer_margin (--ht_grow_layer_margin) must be >= 0");
  Require(c.growth.max_iterations >= 1,
          "growth.max_iterations (--ht_grow_max_iterations) must be >= 1");
  Require(c.trim.max_distance_cm >= 0,
          "trim.max_distance_cm (--ht_trim_distance_cm) must be >= 0 (0: off)");
  Require(c.trim.max_iterations >= 1, "trim.max_iterations must be >= 1");
  Require(c.fit.max_chi2ndf > 0, "fit.max_chi2ndf (--ht_quality_max_chi2ndf) must be > 0");
  Require(c.observables.incoming_fit_layers >= 2,
          "observables.incoming_fit_layers (--ht_incoming_fit_layers) must be >= 2");
  Require(c.observables.shower_start_layers >= 1,
          "observables.shower_start_layers (--ht_shower_start_layers) must be >= 1");
  // Every line through the detector box z ∈ [0, z_max], u ∈ [0, W] must have its ρ on the
  // axis. ρ is linear in (z, u), so the corners bound it.
  const double z_max = g.Z(g.n_layers - 1);
  for (const double width : {g.WidthX(), g.WidthY()}) {
    double lo = 0, hi = 0;
    for (int i = 0; i < c.hough.n_theta; ++i) {
      const double t = i * std::numbers::pi / c.hough.n_theta;
      for (const double z : {0.0, z_max}) {
        for (const double u : {0.0, width}) {
          const double rho = z * std::cos(t) + u * std::sin(t);
          lo = std::min(lo, rho);
          hi = std::max(hi, rho);
        }
      }
    }
    Require(c.hough.rho_min_cm <= lo && c.hough.rho_max_cm > hi,
            "the rho axis (--ht_rho_min_cm, --ht_rho_max_cm) [" + FormatDouble(c.hough.rho_min_cm) + ", " +
                FormatDouble(c.hough.rho_max_cm) + ") cm does not cover the detector's [" +
                FormatDouble(std::floor(lo)) + ", " + FormatDouble(std::ceil(hi)) + "] cm");
  }
}

}  // namespace sdhcal
