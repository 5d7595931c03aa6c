// Truth matching of the Hough-transform tracks (issue 4, `sdhcal evaluate`): which charged
// hadron and muon segments of the simulation truth are findable, which track matches which
// segment, and the direction residuals of the matched tracks. Per event; evaluation.h sums
// the events of a sample.
#pragma once

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/event.h"
#include "core/truth.h"
#include "reco/isolation.h"
#include "reco/reconstruct_event.h"

namespace sdhcal::analysis {

/// The definitions behind the evaluation's figures.
struct EvaluationConfig {
  /// A segment is findable when it is a charged hadron or muon (pdg not 22, not ±11) that
  /// leaves isolated clusters (MIP candidates, SPEC §3.2) holding mostly its hits in at least
  /// this many layers: the 7 clusters a track needs to survive cleaning (SPEC §3.6). ≥ 1.
  int min_layers = 7;
  /// The isolation that decides findability: the paper's (§2.2), whatever the reconstruction
  /// under test uses, so that a finder's settings cannot move the denominator.
  IsolationConfig findable_isolation;
  /// A track matches the segment that gave most of its hits when that segment gave at least
  /// this fraction of them. In (0, 1].
  double match_fraction = 0.5;
  /// Diagnostic chains: hadron/muon segments where one starts at the end of another and turns
  /// by at most this angle (degrees) form one chain (an inelastic interaction whose leading
  /// secondary goes on nearly straight). In [0, 180].
  double kink_deg = 10.0;
  /// Findable segments are counted by their number of layers in classes
  /// [min_layers, e0), [e0, e1), …, [e_last, ∞): 7–9, 10–12, 13–19 and ≥ 20 layers.
  /// Ascending, each above min_layers.
  std::vector<int> length_class_edges = {10, 13, 20};
  /// Also break the losses down by stage (loss_breakdown.h; reconstructs each event a second
  /// time with the peak traces on).
  bool breakdown = false;

  /// Throws std::invalid_argument naming the flag of the first bad field.
  void Validate() const;
  /// The number of length classes (length_class_edges.size() + 1).
  int LengthClasses() const { return static_cast<int>(length_class_edges.size()) + 1; }
  /// The class of a findable segment with `layers` layers (0 … LengthClasses() − 1).
  int LengthClass(int layers) const;
  /// The class's name: "7-9", …, ">=20".
  std::string LengthClassName(int length_class) const;
};

/// A track against the truth.
struct TrackTruth {
  bool matched = false;      ///< ≥ match_fraction of its hits from one hadron/muon segment
  double purity = 0;         ///< fraction of its hits from its majority segment
  double chain_purity = 0;   ///< fraction of its hits from the matched segment's chain
  double angle_deg = NAN;    ///< 3D angle to the matched segment's direction (NaN: none)
  double dslope_x = NAN, dslope_y = NAN;  ///< track − segment slopes dx/dz, dy/dz
};

/// An event against the truth.
struct EventTruth {
  int n_tracks = 0;
  int findable = 0;                ///< findable segments
  int findable_matched = 0;        ///< … matched by a track
  int findable_chain_matched = 0;  ///< … whose chain has a matched segment
  std::vector<int> by_length, by_length_matched;  ///< per length class
  std::vector<TrackTruth> tracks;                 ///< one per reconstructed track
};

/// Charged hadrons and muons: not a photon or an electron (EM pseudo-segments — π0 photons,
/// electron showers, sparse neutron crossings — are not tracks).
bool IsTrackLike(int pdg);

/// Hits per truth segment of a set of clusters of one event: count[s + 1] for segment s,
/// count[0] for hits of no (or an unknown) segment.
struct SegmentCounter {
  const Event& event;
  const EventReco& reco;
  int n_seg;
  std::vector<int> count;

  SegmentCounter(const Event& e, const EventReco& r, int segments)
      : event(e), reco(r), n_seg(segments), count(segments + 1) {}
  void Clear() { std::fill(count.begin(), count.end(), 0); }
  /// Adds the hits of cluster c; returns how many.
  int AddCluster(int c);
  /// The segment with most counted hits (−1: none beats the unassigned hits), and that count.
  int Majority(int* most_hits) const;
};

/// The chain id of each segment (the id of one member): hadron/muon segments are linked when
/// one starts where another ends (within 10 µm) and the direction turns by at most kink_rad.
/// EM segments are chains of their own.
std::vector<int> SegmentChains(const std::vector<TruthSegment>& segments, double kink_rad);

/// Matches the tracks of `reco` (of `event`, whose hits carry their segment id) with the
/// segments of the event. `segments` null: the event has no truth (every track is a fake).
/// `out` is overwritten (its vectors are reused).
void MatchEventTruth(const Event& event, const EventReco& reco,
                     const std::vector<TruthSegment>* segments, const EvaluationConfig& config,
                     EventTruth* out);

}  // namespace sdhcal::analysis
