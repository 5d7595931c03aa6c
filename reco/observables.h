// Stage 8 (paper §4, SPEC §3.8): track length, angle to the incoming hadron, the
// incoming-track tag and the shower start.
#pragma once

#include <span>
#include <vector>

#include "reco/clustering.h"
#include "core/event.h"
#include "core/geometry.h"
#include "reco/track.h"

namespace sdhcal {

/// Settings of the observables. Only incoming_fit_layers is from the paper.
struct ObservablesConfig {
  int incoming_fit_layers = 10;      ///< incoming direction from the first 10 fired layers (§4)
  int incoming_max_first_layer = 2;  ///< an incoming track starts in layers 0 … 2 (SPEC §3.8)
  double incoming_max_angle_rad = 0.17453292519943295;  ///< ψ ≤ 10° (not in the paper)
  /// Shower start: the first layer of shower_start_layers consecutive layers that each have
  /// at least shower_start_min_hits hits (not in the paper; a MIP fires about 1.7 pads).
  int shower_start_min_hits = 4;
  int shower_start_layers = 3;
};

/// Hits and summed pad positions per layer of one event (a caller-owned, reused buffer).
struct LayerProfile {
  std::vector<int> hits;        ///< hits in layer k
  std::vector<double> sum_x_cm; ///< Σ x of the pad centres in layer k
  std::vector<double> sum_y_cm;
};

/// Fills *profile from the event's hits (n_layers entries), summing them in the order
/// `order` lists their indices (OrderHitsByLayer's, reco/hits_by_layer.h, so that the sums do
/// not depend on the order a file lists the hits in), or in input order when it is null.
void BuildLayerProfile(const Event& event, const int* order, const Geometry& geometry,
                       LayerProfile* profile);

/// Direction of the incoming hadron: dx/dz and dy/dz (ok = false, slopes 0, when fewer than
/// 2 layers fired).
struct IncomingDirection {
  double dx_dz = 0;
  double dy_dz = 0;
  bool ok = false;
};

/// Unweighted straight-line fit of the per-layer hit barycentres of the first
/// `fit_layers` fired layers (paper §4).
IncomingDirection FitIncomingDirection(const LayerProfile& profile, const Geometry& geometry,
                                       int fit_layers);

/// The shower start layer (0-based), or −1 when no layer qualifies (e.g. a muon).
int ShowerStart(const LayerProfile& profile, const ObservablesConfig& config);

/// Angle (radians, 0 … π/2) between the line directions (sx1, sy1, 1) and (sx2, sy2, 1).
double AngleBetweenSlopes(double sx1, double sy1, double sx2, double sy2);

/// Sets the track's n_clusters, n_hits, first/last layer, length (cm and λ_I), ψ and the
/// incoming tag from its clusters `ids` (ascending) and its fit. λ_I counts the steel only:
/// length · (absorber / layer pitch) / λ_I, so a track crossing the 48 layers along the
/// beam has 47 × 0.119 λ_I.
void ComputeTrackObservables(const Clusters& clusters, std::span<const int> ids,
                             const IncomingDirection& incoming, const Geometry& geometry,
                             const ObservablesConfig& config, Track* track);

}  // namespace sdhcal
