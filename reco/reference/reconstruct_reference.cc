#include "reco/reference/reconstruct_reference.h"

#include <algorithm>
#include <vector>

#include "reco/cleaning.h"
#include "reco/event_features.h"
#include "reco/growth.h"
#include "reco/observables.h"
#include "reco/reference/clustering.h"
#include "reco/reference/hough.h"
#include "reco/split.h"
#include "reco/track_fit.h"
#include "reco/trim.h"

namespace sdhcal::reference {
namespace {

// Stage 5: the (z, y) transform of a peak's points (indices into z, y): its fullest bin with
// at least min_votes entries (lowest θ′, then ρ′, among ties), and the points within
// ±collect_rho_bins of it, order kept. False when no bin reaches min_votes.
bool ConfirmInZY(const HoughBinning& zy, const HoughConfig& config, const std::vector<double>& z,
                 const std::vector<double>& y, std::vector<int>* points, HoughPeak* peak) {
  std::vector<double> pz, py;
  for (const int p : *points) {
    pz.push_back(z[p]);
    py.push_back(y[p]);
  }
  if (!BestBin(Fill(zy, pz, py, config.min_votes), peak)) return false;
  std::vector<int> kept;
  for (const int q : Collect(zy, pz, py, *peak, config.collect_rho_bins, nullptr)) {
    kept.push_back((*points)[q]);
  }
  *points = kept;
  return true;
}

// Stage 6b: adds every unassigned small cluster within max_distance_cm of the line, in a
// layer within layer_margin of the track's ends, then refits; until nothing is added.
void GrowTrack(const Clusters& clusters, const GrowthConfig& config, double pad_pitch_cm,
               const std::vector<int>& owner, std::vector<int>* track, TrackFit* fit) {
  if (!config.enabled || track->empty()) return;
  const int n_layers = static_cast<int>(clusters.layer_begin.size()) - 1;
  for (int iteration = 0; iteration < config.max_iterations && fit->ok(); ++iteration) {
    const int k_lo = std::max(0, clusters[track->front()].layer - config.layer_margin);
    const int k_hi = std::min(n_layers - 1, clusters[track->back()].layer + config.layer_margin);
    std::vector<int> added;
    for (int c = clusters.LayerBegin(k_lo); c < clusters.LayerBegin(k_hi + 1); ++c) {
      const Cluster& cl = clusters[c];
      if (owner[c] >= 0 || cl.n_hits > config.max_cluster_hits) continue;
      if (std::binary_search(track->begin(), track->end(), c)) continue;
      if (DistanceToLine(*fit, cl.x_cm, cl.y_cm, cl.z_cm) > config.max_distance_cm) continue;
      added.push_back(c);
    }
    if (added.empty()) return;
    track->insert(track->end(), added.begin(), added.end());
    std::sort(track->begin(), track->end());
    *fit = FitTrack(clusters, *track, pad_pitch_cm);
  }
}

}  // namespace

void ReconstructEvent(const Event& event, const Geometry& geometry, const RecoConfig& config,
                      EventReco* out) {
  out->Clear();
  const HoughConfig& hough = config.hough;
  // 1. Clusters; 2. isolated MIP candidates.
  ClusterScratch cluster_scratch;
  reference::BuildClusters(event, geometry, &cluster_scratch, &out->clusters);
  const Clusters& clusters = out->clusters;
  reference::SelectIsolated(clusters, config.isolation, &out->candidates);
  out->owner.assign(clusters.size(), -1);
  // Incoming direction and shower start (for the track observables).
  LayerProfile profile;
  BuildLayerProfile(event, cluster_scratch.order.data(), geometry, &profile);
  out->incoming = FitIncomingDirection(profile, geometry, config.observables.incoming_fit_layers);
  out->shower_start = ShowerStart(profile, config.observables);

  // 3. (z, x) transform of the candidates; 4. its peaks, in decreasing votes.
  const HoughBinning zx(hough, geometry.WidthX(), geometry.layer_pitch_cm);
  const HoughBinning zy(hough, geometry.WidthY(), geometry.layer_pitch_cm);
  std::vector<double> z, x, y;
  for (const int c : out->candidates) {
    z.push_back(clusters[c].z_cm);
    x.push_back(clusters[c].x_cm);
    y.push_back(clusters[c].y_cm);
  }
  std::vector<uint8_t> used(out->candidates.size(), 0);
  for (const HoughPeak& peak : Peaks(Fill(zx, z, x, hough.min_votes))) {
    // The unused candidates within ±1 ρ bin of the peak.
    std::vector<int> points = Collect(zx, z, x, peak, hough.collect_rho_bins, used.data());
    if (static_cast<int>(points.size()) < hough.min_votes) continue;
    // 5. (z, y) transform of the peak's clusters.
    HoughPeak peak_zy;
    if (!ConfirmInZY(zy, hough, z, y, &points, &peak_zy)) continue;
    std::vector<int> track;
    for (const int p : points) track.push_back(out->candidates[p]);
    // 6. Cleaning; 7. fit; 6b. growth; 6c. optional trimming (the track must stay a track).
    if (!CleanTrack(clusters, config.cleaning, &track)) continue;
    // 6a. Optional gap splitting: each piece goes on alone.
    std::vector<std::vector<int>> pieces;
    SplitAtGaps(clusters, config.split, config.cleaning.min_clusters, &track, &pieces);
    for (std::vector<int>& track : pieces) {
      if (!TakeUnowned(out->owner, config.cleaning.min_clusters, &track)) continue;
      TrackFit fit = FitTrack(clusters, track, geometry.pad_pitch_cm);
      if (!fit.ok()) continue;
      GrowTrack(clusters, config.growth, geometry.pad_pitch_cm, out->owner, &track, &fit);
      if (TrimTrack(clusters, config.trim, geometry.pad_pitch_cm, &track, &fit,
                    config.cleaning.min_clusters, geometry.n_layers - 1) > 0 &&
          (static_cast<int>(track.size()) < config.cleaning.min_clusters || !fit.ok())) {
        continue;
      }
      // Accept: the track with its peaks, quality and observables (8.); its clusters leave the
      // later peaks.
      Track t;
      t.theta = zx.Theta(peak.theta_index);
      t.rho_cm = zx.RhoCentre(peak.rho_bin);
      t.theta_p = zy.Theta(peak_zy.theta_index);
      t.rho_p_cm = zy.RhoCentre(peak_zy.rho_bin);
      t.fit = fit;
      t.quality = fit.x.Chi2PerNdf() < config.fit.max_chi2ndf &&
                  fit.y.Chi2PerNdf() < config.fit.max_chi2ndf;
      t.cluster_begin = static_cast<int>(out->track_clusters.size());
      out->track_clusters.insert(out->track_clusters.end(), track.begin(), track.end());
      t.cluster_end = static_cast<int>(out->track_clusters.size());
      ComputeTrackObservables(clusters, track, out->incoming, geometry, config.observables, &t);
      for (const int c : track) out->owner[c] = static_cast<int>(out->tracks.size());
      out->tracks.push_back(t);
      for (size_t p = 0; p < out->candidates.size(); ++p) {
        if (out->owner[out->candidates[p]] >= 0) used[p] = 1;
      }
    }
  }
  // 9. Per-event features.
  out->features = ComputeEventFeatures(event, clusters, out->track_clusters,
                                       static_cast<int>(out->tracks.size()), out->shower_start);
}

}  // namespace sdhcal::reference
