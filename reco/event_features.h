// Stage 9 (SPEC §3.9): per-event features for calibration and reporting.
#pragma once

#include <span>

#include "reco/clustering.h"
#include "core/event.h"
#include "core/features.h"
#include "reco/track.h"

namespace sdhcal {

/// Features of one event: hit counts by highest threshold (N1, N2, N3), the hits of all
/// track clusters by threshold (N_HT1…3), the number of tracks and the shower start.
/// run/event are copied from `event`; particle and energy_gev are left for the caller
/// (they come from the run metadata). `track_clusters` lists the cluster indices of all
/// tracks (each cluster at most once).
EventFeatures ComputeEventFeatures(const Event& event, const Clusters& clusters,
                                   std::span<const int> track_clusters, int n_tracks,
                                   int shower_start);

}  // namespace sdhcal
