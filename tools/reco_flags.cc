#include "tools/reco_flags.h"

#include <gflags/gflags.h>

#include <numbers>

namespace {
const sdhcal::RecoConfig kReco;  // the defaults of every --ht_* flag
}  // namespace

// Paper §2.2 (isolation).
DEFINE_int32(ht_max_cluster_hits, kReco.isolation.max_hits, "MIP candidates: clusters with at most this many hits (paper: < 5)");
DEFINE_double(ht_isolation_half_window_cm, kReco.isolation.half_window_cm, "Isolation square half-width, cm (paper: 10 x 10 cm)");
DEFINE_int32(ht_isolation_max_neighbours, kReco.isolation.max_neighbours, "Reject a candidate with more other clusters in the square (paper: 2)");
DEFINE_int32(ht_isolation_dense_hits, kReco.isolation.dense_neighbour_hits, "Reject a candidate if a cluster in the square has more hits (paper: 5)");
// Paper §2.2 (Hough transforms).
DEFINE_int32(ht_theta_bins, kReco.hough.n_theta, "theta samples i*pi/N over [0, pi) (paper: 100)");
DEFINE_double(ht_rho_bin_cm, kReco.hough.rho_bin_cm, "rho bin width, cm (paper: 1)");
DEFINE_double(ht_rho_min_cm, kReco.hough.rho_min_cm, "rho axis start, cm (paper: 0; widened for rho < 0)");
DEFINE_double(ht_rho_max_cm, kReco.hough.rho_max_cm, "rho axis end, cm (paper: 150; widened to cover the far corner)");
DEFINE_int32(ht_min_votes, kReco.hough.min_votes, "Minimum entries of a Hough bin (paper: more than 6)");
DEFINE_int32(ht_collect_rho_bins, kReco.hough.collect_rho_bins, "Clusters of a peak: within +-N rho bins (SPEC 3.4: 1)");
DEFINE_bool(ht_in_layer_veto, kReco.hough.in_layer_veto, "Veto theta samples whose lines cannot cross min_votes layers");
// Paper §2.2 (topological cleaning).
DEFINE_int32(ht_clean_layers, kReco.cleaning.layer_window, "Cleaning window: +-N layers (paper: 3)");
DEFINE_int32(ht_clean_min_neighbours, kReco.cleaning.min_neighbours, "Cleaning: keep clusters with at least N others in the window (paper: 2)");
DEFINE_bool(ht_clean_same_layer, kReco.cleaning.count_same_layer, "Cleaning: count clusters of the same layer as neighbours");
DEFINE_int32(ht_min_clusters, kReco.cleaning.min_clusters, "Drop tracks with fewer clusters after cleaning (SPEC 3.6: 7)");
// Not in the paper (issue 32, docs/RECO.md): gap splitting after cleaning.
DEFINE_bool(ht_split, kReco.split.enabled, "Split a cleaned track at gaps that look like a vertex (false: the paper)");
DEFINE_int32(ht_split_max_gap_layers, kReco.split.max_gap_layers, "Split: a longer run of layers without a track cluster always splits");
DEFINE_double(ht_split_activity_cm, kReco.split.activity_radius_cm, "Split: a shorter gap splits when a cluster of its layers lies within this distance of the line across it, cm");
// SPEC §3.6b (growth).
DEFINE_bool(ht_grow, kReco.growth.enabled, "Grow tracks with nearby unassigned clusters (false: the paper's literal algorithm)");
DEFINE_int32(ht_grow_max_cluster_hits, kReco.growth.max_cluster_hits, "Growth: add clusters with at most this many hits");
DEFINE_double(ht_grow_distance_cm, kReco.growth.max_distance_cm, "Growth: maximum distance of a cluster to the line, cm");
DEFINE_int32(ht_grow_layer_margin, kReco.growth.layer_margin, "Growth: layers beyond the track ends that may be added");
DEFINE_int32(ht_grow_max_iterations, kReco.growth.max_iterations, "Growth: maximum add-and-refit passes");
// Not in the paper (docs/RECO.md): outlier trimming after growth.
DEFINE_double(ht_trim_distance_cm, kReco.trim.max_distance_cm, "Trim: drop track clusters farther than this from the fitted line and refit, cm (0: off, the paper)");
DEFINE_int32(ht_trim_end_max_hits, kReco.trim.end_max_hits, "End trimming: drop a track's end clusters with more hits than this (0: off, the paper)");
DEFINE_int32(ht_trim_end_clusters, kReco.trim.end_max_clusters, "End trimming: at most this many clusters dropped at each end");
// Paper §3.1 (quality).
DEFINE_double(ht_quality_max_chi2ndf, kReco.fit.max_chi2ndf, "High-quality tracks: chi2/ndf below this in both views (paper: 1)");
// Paper §4 and SPEC §3.8 (observables).
DEFINE_int32(ht_incoming_fit_layers, kReco.observables.incoming_fit_layers, "Incoming direction: fit of the first N fired layers (paper: 10)");
DEFINE_int32(ht_incoming_max_first_layer, kReco.observables.incoming_max_first_layer, "Incoming track: starts at or before this layer (0-based)");
DEFINE_double(ht_incoming_max_angle_deg, kReco.observables.incoming_max_angle_rad * 180 / std::numbers::pi, "Incoming track: at most this angle to the incoming direction, degrees");
DEFINE_int32(ht_shower_start_min_hits, kReco.observables.shower_start_min_hits, "Shower start: layers with at least this many hits ...");
DEFINE_int32(ht_shower_start_layers, kReco.observables.shower_start_layers, "... for this many consecutive layers");

namespace sdhcal::tools {

RecoConfig RecoConfigFromFlags() {
  RecoConfig c;
  c.isolation.max_hits = FLAGS_ht_max_cluster_hits;
  c.isolation.half_window_cm = FLAGS_ht_isolation_half_window_cm;
  c.isolation.max_neighbours = FLAGS_ht_isolation_max_neighbours;
  c.isolation.dense_neighbour_hits = FLAGS_ht_isolation_dense_hits;
  c.hough.n_theta = FLAGS_ht_theta_bins;
  c.hough.rho_bin_cm = FLAGS_ht_rho_bin_cm;
  c.hough.rho_min_cm = FLAGS_ht_rho_min_cm;
  c.hough.rho_max_cm = FLAGS_ht_rho_max_cm;
  c.hough.min_votes = FLAGS_ht_min_votes;
  c.hough.collect_rho_bins = FLAGS_ht_collect_rho_bins;
  c.hough.in_layer_veto = FLAGS_ht_in_layer_veto;
  c.cleaning.layer_window = FLAGS_ht_clean_layers;
  c.cleaning.min_neighbours = FLAGS_ht_clean_min_neighbours;
  c.cleaning.count_same_layer = FLAGS_ht_clean_same_layer;
  c.cleaning.min_clusters = FLAGS_ht_min_clusters;
  c.split.enabled = FLAGS_ht_split;
  c.split.max_gap_layers = FLAGS_ht_split_max_gap_layers;
  c.split.activity_radius_cm = FLAGS_ht_split_activity_cm;
  c.growth.enabled = FLAGS_ht_grow;
  c.growth.max_cluster_hits = FLAGS_ht_grow_max_cluster_hits;
  c.growth.max_distance_cm = FLAGS_ht_grow_distance_cm;
  c.growth.layer_margin = FLAGS_ht_grow_layer_margin;
  c.growth.max_iterations = FLAGS_ht_grow_max_iterations;
  c.trim.max_distance_cm = FLAGS_ht_trim_distance_cm;
  c.trim.end_max_hits = FLAGS_ht_trim_end_max_hits;
  c.trim.end_max_clusters = FLAGS_ht_trim_end_clusters;
  c.fit.max_chi2ndf = FLAGS_ht_quality_max_chi2ndf;
  c.observables.incoming_fit_layers = FLAGS_ht_incoming_fit_layers;
  c.observables.incoming_max_first_layer = FLAGS_ht_incoming_max_first_layer;
  c.observables.incoming_max_angle_rad = FLAGS_ht_incoming_max_angle_deg * std::numbers::pi / 180;
  c.observables.shower_start_min_hits = FLAGS_ht_shower_start_min_hits;
  c.observables.shower_start_layers = FLAGS_ht_shower_start_layers;
  return c;
}

}  // namespace sdhcal::tools
