#include "reco/reconstruct_event.h"

#include <algorithm>

#include "reco/cleaning.h"
#include "reco/event_features.h"
#include "reco/growth.h"
#include "reco/isolation.h"
#include "reco/split.h"
#include "reco/track_fit.h"
#include "reco/trim.h"

namespace sdhcal {
namespace {

// The settings HoughBinning is made from: min_votes only through the in-layer veto.
bool SameBinning(const HoughConfig& a, const HoughConfig& b) {
  return a.n_theta == b.n_theta && a.rho_bin_cm == b.rho_bin_cm && a.rho_min_cm == b.rho_min_cm &&
         a.rho_max_cm == b.rho_max_cm && a.in_layer_veto == b.in_layer_veto &&
         (!a.in_layer_veto || a.min_votes == b.min_votes);
}

void PrepareBinnings(const Geometry& g, const HoughConfig& h, RecoScratch* s) {
  if (s->zx_binning && SameBinning(h, s->binning_config) && s->binning_width_x == g.WidthX() &&
      s->binning_width_y == g.WidthY() && s->binning_pitch == g.layer_pitch_cm) {
    return;
  }
  s->zx_binning = std::make_unique<HoughBinning>(h, g.WidthX(), g.layer_pitch_cm);
  s->zy_binning = std::make_unique<HoughBinning>(h, g.WidthY(), g.layer_pitch_cm);
  s->binning_config = h;
  s->binning_width_x = g.WidthX();
  s->binning_width_y = g.WidthY();
  s->binning_pitch = g.layer_pitch_cm;
}

}  // namespace

void EventReco::Clear() {
  clusters.Clear();
  candidates.clear();
  owner.clear();
  track_clusters.clear();
  tracks.clear();
  incoming = {};
  shower_start = -1;
  features = {};
}

namespace {

// Appends the track of s->track (peaks in both views, its fit) to out->tracks with its
// quality and observables, and marks its clusters and candidates as used.
void AcceptTrack(const HoughPeak& peak, const HoughPeak& peak_zy, const TrackFit& fit,
                 const Geometry& geometry, const RecoConfig& config, RecoScratch* s,
                 EventReco* out) {
  Track t;
  t.theta = s->zx_binning->Theta(peak.theta_index);
  t.rho_cm = s->zx_binning->RhoCentre(peak.rho_bin);
  t.theta_p = s->zy_binning->Theta(peak_zy.theta_index);
  t.rho_p_cm = s->zy_binning->RhoCentre(peak_zy.rho_bin);
  t.fit = fit;
  t.quality =
      fit.x.Chi2PerNdf() < config.fit.max_chi2ndf && fit.y.Chi2PerNdf() < config.fit.max_chi2ndf;
  t.cluster_begin = static_cast<int>(out->track_clusters.size());
  out->track_clusters.insert(out->track_clusters.end(), s->track.begin(), s->track.end());
  t.cluster_end = static_cast<int>(out->track_clusters.size());
  ComputeTrackObservables(out->clusters, s->track, out->incoming, geometry, config.observables, &t);
  const int index = static_cast<int>(out->tracks.size());
  for (const int c : s->track) out->owner[c] = index;
  out->tracks.push_back(t);
  // Without a branch (which candidates the track took is data-dependent and mispredicts),
  // through local pointers (byte stores could alias the vectors' bounds, which would be
  // reloaded after each).
  const int* candidates = out->candidates.data();
  const int* owner = out->owner.data();
  uint8_t* used = s->used.data();
  const size_t n = out->candidates.size();
  for (size_t p = 0; p < n; ++p) used[p] |= static_cast<uint8_t>(owner[candidates[p]] >= 0);
}

}  // namespace

void ReconstructEvent(const Event& event, const Geometry& geometry, const RecoConfig& config,
                      RecoScratch* s, EventReco* out, RecoDiagnostics* diagnostics,
                      RecoStageTimes* times) {
  using Stage = RecoStageTimes;
  StageClock clock(times);
  clock.Enter(Stage::kClustering);
  out->Clear();
  PrepareBinnings(geometry, config.hough, s);
  const HoughConfig& hough = config.hough;

  // 1. Clusters; 2. isolated MIP candidates.
  BuildClusters(event, geometry, &s->cluster, &out->clusters);
  const Clusters& clusters = out->clusters;
  clock.Enter(Stage::kIsolation);
  SelectIsolated(clusters, config.isolation, &out->candidates);
  out->owner.assign(clusters.size(), -1);

  // Incoming direction and shower start (needed by the track observables).
  clock.Enter(Stage::kProfile);
  // Hits already in (k, j, i) order are summed directly (the identity order, no look-up).
  const HitsByLayer& by_layer = s->cluster.by_layer;
  BuildLayerProfile(event,
                    by_layer.ordered == by_layer.identity.data() ? nullptr : by_layer.ordered,
                    geometry, &s->profile);
  out->incoming =
      FitIncomingDirection(s->profile, geometry, config.observables.incoming_fit_layers);
  out->shower_start = ShowerStart(s->profile, config.observables);

  // 3. (z, x) Hough transform of the candidates; 4. its peaks.
  clock.Enter(Stage::kZxFill);
  s->z.clear();
  s->x.clear();
  s->y.clear();
  for (const int c : out->candidates) {
    s->z.push_back(clusters[c].z_cm);
    s->x.push_back(clusters[c].x_cm);
    s->y.push_back(clusters[c].y_cm);
  }
  FillAccumulator(*s->zx_binning, s->z, s->x, &s->first);
  clock.Enter(Stage::kZxPeaks);
  FindPeaks(s->first, hough.min_votes, &s->peaks);
  if (diagnostics) {
    diagnostics->zx_accumulator = s->first;
    diagnostics->zx_binning = *s->zx_binning;
    diagnostics->zx_peaks = s->peaks;
  }
  // The (z, y) transform of all candidates, which step 5 uses to skip most of its work.
  clock.Enter(Stage::kZyIndex);
  BuildZyIndex(*s->zy_binning, s->z, s->y, hough.min_votes, &s->zy_index);
  s->used.assign(out->candidates.size(), 0);
  if (diagnostics) diagnostics->peak_traces.clear();
  // Studies only: records where the peak stopped (a null diagnostics costs one test).
  auto trace = [&](const HoughPeak& peak, PeakOutcome outcome, const std::vector<int>* cleaned) {
    if (!diagnostics) return;
    PeakTrace& t = diagnostics->peak_traces.emplace_back();
    t.peak = peak;
    t.outcome = outcome;
    for (const int p : s->points) t.points.push_back(out->candidates[p]);
    std::sort(t.points.begin(), t.points.end());
    if (cleaned) t.cleaned = *cleaned;
    if (outcome == PeakOutcome::kAccepted) t.track = static_cast<int>(out->tracks.size()) - 1;
  };

  for (const HoughPeak& peak : s->peaks) {
    // Unused candidates within ±1 ρ bin of the peak.
    clock.Enter(Stage::kPeakPoints);
    CollectPeakPoints(s->first, *s->zx_binning, s->z, s->x, peak, hough.collect_rho_bins,
                      s->used.data(), &s->points);
    if (static_cast<int>(s->points.size()) < hough.min_votes) {
      trace(peak, PeakOutcome::kFewPoints, nullptr);
      continue;
    }
    // 5. (z, y) transform of the peak's clusters (ConfirmInZY's result, via the index).
    clock.Enter(Stage::kConfirm);
    HoughPeak peak_zy;
    if (!ConfirmInZYIndexed(s->zy_index, hough, &s->points, &s->second, &peak_zy)) {
      trace(peak, PeakOutcome::kNotConfirmed, nullptr);
      continue;
    }
    s->track.clear();
    for (const int p : s->points) s->track.push_back(out->candidates[p]);
    // 6. Topological cleaning; 6a. optional gap splitting (off in the paper): each piece goes
    // on as a candidate of its own.
    clock.Enter(Stage::kCleanAndFit);
    if (!CleanTrack(clusters, config.cleaning, &s->track)) {
      trace(peak, PeakOutcome::kCleanedAway, nullptr);
      continue;
    }
    SplitAtGaps(clusters, config.split, config.cleaning.min_clusters, &s->track, &s->pieces);
    if (s->pieces.empty()) trace(peak, PeakOutcome::kCleanedAway, nullptr);
    for (std::vector<int>& piece : s->pieces) {
      s->track.swap(piece);
      // The growth of an earlier piece may have taken some of this one's clusters.
      if (!TakeUnowned(out->owner, config.cleaning.min_clusters, &s->track)) {
        trace(peak, PeakOutcome::kCleanedAway, nullptr);
        continue;
      }
      // 7. Fit; 6b. growth (refits as it adds clusters).
      TrackFit fit = FitTrack(clusters, s->track, geometry.pad_pitch_cm);
      if (!fit.ok()) {
        trace(peak, PeakOutcome::kFitFailed, &s->track);
        continue;
      }
      if (diagnostics) s->cleaned = s->track;
      clock.Enter(Stage::kGrowth);
      GrowTrack(clusters, config.growth, geometry.pad_pitch_cm, out->owner, &s->track, &fit);
      // 6c. Optional outlier trimming (off by default); the track must stay a track.
      if (TrimTrack(clusters, config.trim, geometry.pad_pitch_cm, &s->track, &fit,
                    config.cleaning.min_clusters, geometry.n_layers - 1) > 0 &&
          (static_cast<int>(s->track.size()) < config.cleaning.min_clusters || !fit.ok())) {
        trace(peak, PeakOutcome::kTrimmedAway, &s->cleaned);
        continue;
      }
      // Accept: record the track (8. with its observables) and take its clusters out of
      // later peaks.
      clock.Enter(Stage::kAccept);
      AcceptTrack(peak, peak_zy, fit, geometry, config, s, out);
      trace(peak, PeakOutcome::kAccepted, &s->cleaned);
    }
  }

  // 9. Per-event features.
  clock.Enter(Stage::kFeatures);
  out->features = ComputeEventFeatures(event, clusters, out->track_clusters,
                                       static_cast<int>(out->tracks.size()), out->shower_start);
}

EventReco ReconstructEvent(const Event& event, const Geometry& geometry, const RecoConfig& config,
                           RecoScratch* scratch) {
  EventReco out;
  ReconstructEvent(event, geometry, config, scratch, &out);
  return out;
}

}  // namespace sdhcal
