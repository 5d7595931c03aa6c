#include "reco/reco_config.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "core/config_check.h"
#include "reco/hough_binning.h"

namespace sdhcal {
namespace {

void Require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("reconstruction settings: " + what);
}

}  // namespace

// The ranges are wide (a reconstruction may want odd settings), but every value is finite and
// small enough that no index, product or loop bound derived from it can overflow.
RecoConfig RecoConfig::Paper() {
  RecoConfig c;
  c.hough.min_votes = 7;
  c.cleaning.min_clusters = 7;
  c.split.enabled = false;
  c.growth.max_distance_cm = 2.0;
  c.trim.max_distance_cm = 0;
  c.trim.end_max_hits = 0;
  return c;
}

void RecoConfig::Validate(const Geometry& g) const {
  const RecoConfig& c = *this;
  const RangeCheck r("reconstruction settings");
  const int64_t layers = g.n_layers;
  r.Int(c.isolation.max_hits, 1, 10000, "isolation.max_hits (--ht_max_cluster_hits)");
  r.AboveUpTo(c.isolation.half_window_cm, 0, 1000,
              "isolation.half_window_cm (--ht_isolation_half_window_cm)");
  r.Int(c.isolation.max_neighbours, 0, 100000,
        "isolation.max_neighbours (--ht_isolation_max_neighbours)");
  r.Int(c.isolation.dense_neighbour_hits, 0, 100000,
        "isolation.dense_neighbour_hits (--ht_isolation_dense_hits)");
  r.Int(c.hough.n_theta, 2, 10000, "hough.n_theta (--ht_theta_bins)");
  r.AboveUpTo(c.hough.rho_bin_cm, 0, 1000, "hough.rho_bin_cm (--ht_rho_bin_cm)");
  r.Closed(c.hough.rho_min_cm, -100000, 100000, "hough.rho_min_cm (--ht_rho_min_cm)");
  r.Closed(c.hough.rho_max_cm, -100000, 100000, "hough.rho_max_cm (--ht_rho_max_cm)");
  Require(c.hough.rho_max_cm > c.hough.rho_min_cm,
          "hough.rho_max_cm (--ht_rho_max_cm) must exceed hough.rho_min_cm (--ht_rho_min_cm)");
  Require(
      (c.hough.rho_max_cm - c.hough.rho_min_cm) / c.hough.rho_bin_cm <= HoughBinning::kMaxRhoBins,
      "too many rho bins (--ht_rho_min_cm, --ht_rho_max_cm, --ht_rho_bin_cm: at most " +
          std::to_string(HoughBinning::kMaxRhoBins) + ")");
  r.Int(c.hough.min_votes, 2, 60000, "hough.min_votes (--ht_min_votes)");
  r.Int(c.hough.collect_rho_bins, 0, 100, "hough.collect_rho_bins (--ht_collect_rho_bins)");
  r.Int(c.cleaning.layer_window, 1, layers, "cleaning.layer_window (--ht_clean_layers)");
  r.Int(c.cleaning.min_neighbours, 0, 100000,
        "cleaning.min_neighbours (--ht_clean_min_neighbours)");
  r.Int(c.cleaning.min_clusters, 2, 10000, "cleaning.min_clusters (--ht_min_clusters)");
  r.Int(c.split.max_gap_layers, 0, layers, "split.max_gap_layers (--ht_split_max_gap_layers)");
  r.Closed(c.split.activity_radius_cm, 0, 1000,
           "split.activity_radius_cm (--ht_split_activity_cm)");
  r.Int(c.growth.max_cluster_hits, 1, 10000,
        "growth.max_cluster_hits (--ht_grow_max_cluster_hits)");
  r.Closed(c.growth.max_distance_cm, 0, 1000, "growth.max_distance_cm (--ht_grow_distance_cm)");
  r.Int(c.growth.layer_margin, 0, layers, "growth.layer_margin (--ht_grow_layer_margin)");
  r.Int(c.growth.max_iterations, 1, 10000, "growth.max_iterations (--ht_grow_max_iterations)");
  r.Closed(c.trim.max_distance_cm, 0, 1000, "trim.max_distance_cm (--ht_trim_distance_cm, 0: off)");
  r.Int(c.trim.max_iterations, 1, 10000, "trim.max_iterations");
  r.Int(c.trim.end_max_hits, 0, 10000, "trim.end_max_hits (--ht_trim_end_max_hits, 0: off)");
  r.Int(c.trim.end_max_clusters, 0, 10000, "trim.end_max_clusters (--ht_trim_end_clusters)");
  r.AboveUpTo(c.fit.max_chi2ndf, 0, 1e6, "fit.max_chi2ndf (--ht_quality_max_chi2ndf)");
  r.Int(c.observables.incoming_fit_layers, 2, layers,
        "observables.incoming_fit_layers (--ht_incoming_fit_layers)");
  r.Int(c.observables.incoming_max_first_layer, 0, layers - 1,
        "observables.incoming_max_first_layer (--ht_incoming_max_first_layer)");
  r.Closed(c.observables.incoming_max_angle_rad * 180 / std::numbers::pi, 0, 90,
           "observables.incoming_max_angle_rad (--ht_incoming_max_angle_deg, in degrees)");
  r.Int(c.observables.shower_start_min_hits, 1, 100000,
        "observables.shower_start_min_hits (--ht_shower_start_min_hits)");
  r.Int(c.observables.shower_start_layers, 1, layers,
        "observables.shower_start_layers (--ht_shower_start_layers)");
  const RhoSpan span = DetectorRhoSpan(g, c.hough.n_theta);
  Require(c.hough.rho_min_cm <= span.lo && c.hough.rho_max_cm > span.hi,
          "the rho axis (--ht_rho_min_cm, --ht_rho_max_cm) [" + FormatDouble(c.hough.rho_min_cm) +
              ", " + FormatDouble(c.hough.rho_max_cm) + ") cm does not cover the detector's [" +
              FormatDouble(std::floor(span.lo)) + ", " + FormatDouble(std::ceil(span.hi)) +
              "] cm");
}

RhoSpan DetectorRhoSpan(const Geometry& g, int n_theta) {
  // Every line through the detector box z ∈ [0, z_max], u ∈ [0, W] must have its ρ on the
  // axis. ρ is linear in (z, u), so the corners bound it.
  const double z_max = g.Z(g.n_layers - 1);
  RhoSpan span;
  for (const double width : {g.WidthX(), g.WidthY()}) {
    for (int i = 0; i < n_theta; ++i) {
      const double t = i * std::numbers::pi / n_theta;
      for (const double z : {0.0, z_max}) {
        for (const double u : {0.0, width}) {
          const double rho = z * std::cos(t) + u * std::sin(t);
          span.lo = std::min(span.lo, rho);
          span.hi = std::max(span.hi, rho);
        }
      }
    }
  }
  return span;
}

void CoverDetector(const Geometry& g, HoughConfig* hough) {
  const RhoSpan span = DetectorRhoSpan(g, hough->n_theta);
  const double bin = hough->rho_bin_cm;
  // Whole bins added to the ends, so the bins of the narrower axis stay bins of this one.
  if (hough->rho_min_cm > span.lo) {
    hough->rho_min_cm -= std::ceil((hough->rho_min_cm - span.lo) / bin) * bin;
  }
  if (hough->rho_max_cm <= span.hi) {
    hough->rho_max_cm += (std::floor((span.hi - hough->rho_max_cm) / bin) + 1) * bin;
  }
}

}  // namespace sdhcal
