// gflags of the Hough-transform reconstruction (--ht_*), shared by the sub-commands that
// reconstruct (reco, evaluate, and later effmap, display). configs/hough_paper.flags holds
// the paper's values.
#pragma once

#include <string>
#include <vector>

#include "reco/reco_config.h"

namespace sdhcal::tools {

/// Names of the --ht_* flags, for Command::flags. An inline variable: every file that
/// includes this header before registering a command sees it initialised (partially-ordered
/// initialisation), whatever the link order.
inline const std::vector<std::string> kRecoFlags = {
    "ht_max_cluster_hits",      "ht_isolation_half_window_cm", "ht_isolation_max_neighbours",
    "ht_isolation_dense_hits",  "ht_theta_bins",               "ht_rho_bin_cm",
    "ht_rho_min_cm",            "ht_rho_max_cm",               "ht_min_votes",
    "ht_collect_rho_bins",      "ht_in_layer_veto",            "ht_clean_layers",
    "ht_clean_min_neighbours",  "ht_clean_same_layer",         "ht_min_clusters",
    "ht_split",                 "ht_split_max_gap_layers",     "ht_split_activity_cm",
    "ht_grow",                  "ht_grow_max_cluster_hits",    "ht_grow_distance_cm",
    "ht_grow_layer_margin",     "ht_grow_max_iterations",      "ht_trim_distance_cm",
    "ht_trim_end_max_hits",     "ht_trim_end_clusters",
    "ht_quality_max_chi2ndf",
    "ht_incoming_fit_layers",   "ht_incoming_max_first_layer", "ht_incoming_max_angle_deg",
    "ht_shower_start_min_hits", "ht_shower_start_layers"};
/// The same list (for callers that prefer a function).
inline const std::vector<std::string>& RecoFlagNames() { return kRecoFlags; }

/// RecoConfig from the --ht_* flags (not yet validated against a geometry).
RecoConfig RecoConfigFromFlags();

}  // namespace sdhcal::tools
