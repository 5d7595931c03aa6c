// In-situ layer efficiency and pad multiplicity from high-quality Hough-transform tracks
// (paper §3.1, SPEC §4). For a track and a layer L strictly inside its extent, the track is
// refitted without L's clusters and the layer is efficient when a cluster's barycentre lies
// within search_radius_cm of the intercept; the multiplicity is the hit count of the closest
// such cluster.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "core/geometry.h"
#include "reco/reconstruct_event.h"

namespace sdhcal {

/// Settings of the estimator. Paper values: 2 cm, χ²/ndf < 1 (the latter is Track::quality).
struct EfficiencyConfig {
  double search_radius_cm = 2.0;  ///< paper §3.1: clusters looked for within a 2 cm radius
  /// Intercepts closer than this to the edge of the active area are not counted: a particle
  /// there may have left the detector (not in the paper).
  double edge_margin_cm = 2.0;
  /// Busy-region veto (not in the paper): a layer crossing is not counted when the layer has
  /// more than busy_max_hits hits within busy_radius_cm of the intercept, excluding the hits
  /// of the track's own clusters. There a missing cluster cannot be told from a cluster of
  /// another particle that happens to be close, so "not counted" is preferred over either
  /// verdict. Set busy_max_hits < 0 to disable.
  double busy_radius_cm = 5.0;
  int busy_max_hits = 4;
  /// Unbiasing cut (not in the paper): the track must have clusters in at least this many
  /// layers on each side of L (or in every layer that exists on that side, near the faces).
  /// Track finding needs ≥ 7 aligned clusters, so a short track is found more often when L
  /// has its cluster; requiring the track to stand without L on both sides removes most of
  /// that selection bias (docs/EFFICIENCY.md). 1 = plain interpolation.
  int min_layers_each_side = 5;
  /// A layer or (layer, ASIC) cell with fewer counted crossings than this is masked: its
  /// ratio is still written, flagged, but drawn hatched and left out of the fig. 4 averages
  /// (a handful of tracks gives ε = 0 or 1 by chance). Not in the paper.
  int min_tracks = 10;
  std::vector<int> dead_layers;                   ///< 0-based layers excluded entirely
  std::vector<std::pair<int, int>> dead_asics;    ///< (layer, asic) pairs excluded

  /// Throws std::invalid_argument naming the field (and its --eff_* / --dead_* flag) and
  /// the valid range: radii and margins >= 0 (the search radius > 0), at least one layer
  /// each side, min_tracks >= 1, dead layers and ASICs inside `geometry`.
  void Validate(const Geometry& geometry) const;
};

/// Counts for one layer or one (layer, ASIC) cell.
struct EfficiencyCell {
  int64_t tracks = 0;     ///< counted crossings
  int64_t efficient = 0;  ///< crossings with a cluster within the search radius
  double sum_mult = 0;    ///< Σ hits of the closest cluster, over efficient crossings
  double sum_mult2 = 0;   ///< Σ of its square
  /// Crossings not counted because the layer or the ASIC holding the intercept is dead
  /// (config): with `tracks`, every crossing that passed the other cuts is accounted for.
  int64_t dead_crossings = 0;

  double Efficiency() const;     ///< efficient / tracks (NaN without tracks)
  double EfficiencyError() const;///< binomial sqrt(ε(1−ε)/n) (NaN without tracks)
  double Multiplicity() const;   ///< mean hits (NaN without efficient crossings)
  double MultiplicityError() const;  ///< standard error of the mean
  void Merge(const EfficiencyCell& o);
};

/// The outcome of one track crossing one layer. A counted crossing is attributed to the layer
/// and to the ASIC that holds its intercept (every one of them: the per-ASIC counts of a layer
/// add up to the layer's).
struct LayerCrossing {
  /// kShort: the track does not stand on both sides of the layer (min_layers_each_side) or
  /// its refit failed; the other reasons as in EfficiencyConfig.
  enum Status : uint8_t { kCounted, kBusy, kEdge, kDead, kShort };
  int16_t layer = 0;
  int16_t asic = 0;  ///< the ASIC holding the intercept (-1 for kShort and kEdge)
  Status status = kCounted;
  bool efficient = false;
  int multiplicity = 0;  ///< hits of the closest cluster within the radius (0 if none)
};

/// What happened to the tracks and crossings of a map, for "why nothing was measured".
struct EfficiencyTotals {
  int64_t tracks_found = 0;  ///< HT tracks of the events, of any quality
  int64_t tracks_used = 0;   ///< high-quality tracks (χ²/ndf < 1 in both views)
  int64_t vetoed_busy = 0, vetoed_edge = 0, vetoed_dead = 0;  ///< crossings not counted
  int64_t vetoed_short = 0;  ///< layers inside a track that it does not stand on both sides of
  void Merge(const EfficiencyTotals& o);
};

/// Per-layer and per-(layer, ASIC) counts. Layers and ASICs are 0-based; ASIC index as in
/// Geometry::Asic.
class EfficiencyMap {
 public:
  EfficiencyMap(const Geometry& geometry, EfficiencyConfig config);

  /// Measures every layer crossing of every high-quality track of one reconstructed event
  /// into *out (cleared first), after one marker per HT track (layer -1; asic 1 for a
  /// high-quality one, 0 otherwise). Const and thread-safe; `scratch_ids` is a reusable buffer.
  void Measure(const EventReco& reco, std::vector<int>* scratch_ids,
               std::vector<LayerCrossing>* out) const;
  /// Adds measured crossings. All counts are integers, so the totals do not depend on the
  /// order in which events are added.
  void Add(const std::vector<LayerCrossing>& crossings);
  /// Measure + Add.
  void AddEvent(const EventReco& reco, std::vector<int>* scratch_ids);
  void Merge(const EfficiencyMap& other);
  /// Restores saved counts (report/efficiency_counts.h): the cell of layer k, or of its ASIC
  /// a (asic = -1: the layer's own cell), and the totals.
  void SetCell(int k, int asic, const EfficiencyCell& cell);
  void SetTotals(const EfficiencyTotals& totals) { totals_ = totals; }

  const EfficiencyCell& layer(int k) const { return layers_[k]; }
  const EfficiencyCell& asic(int k, int a) const { return asics_[k * asics_per_layer_ + a]; }
  bool IsDeadLayer(int k) const;
  bool IsDeadAsic(int k, int a) const;
  /// High-quality tracks seen, and crossings not counted for each reason.
  int64_t tracks_used() const { return totals_.tracks_used; }
  int64_t vetoed_busy() const { return totals_.vetoed_busy; }
  int64_t vetoed_edge() const { return totals_.vetoed_edge; }
  int64_t vetoed_dead() const { return totals_.vetoed_dead; }
  const EfficiencyTotals& totals() const { return totals_; }
  /// The cell has fewer counted crossings than config().min_tracks (drawn masked).
  bool IsMasked(const EfficiencyCell& cell) const { return cell.tracks < config_.min_tracks; }
  const Geometry& geometry() const { return geometry_; }
  const EfficiencyConfig& config() const { return config_; }

 private:
  Geometry geometry_;
  EfficiencyConfig config_;
  int asics_per_layer_;
  std::vector<EfficiencyCell> layers_;
  std::vector<EfficiencyCell> asics_;
  std::vector<uint8_t> dead_layer_, dead_asic_;
  EfficiencyTotals totals_;
};

/// Mean and RMS over layers of ε and μ (paper fig. 4), skipping dead layers and masked ones
/// (fewer counted crossings than config().min_tracks, none at all included).
struct EfficiencySummary {
  int layers = 0;
  double mean_efficiency = 0, rms_efficiency = 0;
  double mean_multiplicity = 0, rms_multiplicity = 0;
};
EfficiencySummary Summarize(const EfficiencyMap& map);

}  // namespace sdhcal
