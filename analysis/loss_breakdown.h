// Where the Hough-transform finder loses true segments and why its fakes pass (issue 32,
// `sdhcal evaluate --breakdown`). Per event, from the reconstruction's peak traces
// (RecoDiagnostics::peak_traces) and the per-hit segment truth; evaluation.h sums the events.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "analysis/truth_matching.h"
#include "core/event.h"
#include "core/truth.h"
#include "reco/reco_config.h"
#include "reco/reconstruct_event.h"

namespace sdhcal::analysis {

/// The first stage that lost a charged hadron or muon segment with hits in at least
/// EvaluationConfig::min_layers layers (a "visible" segment), in the order the finder runs.
/// The first two make a visible segment not findable; the others lose a findable one.
enum class LossStage : uint8_t {
  kClustering,    ///< its hits are the majority of clusters in too few layers (merged)
  kIsolation,     ///< enough clusters, but too few of them pass isolation (not findable)
  kVotes,         ///< its own isolated clusters give no (z, x) bin min_votes entries
  kTaken,         ///< an earlier track took so many of its clusters that too few were left
  kNoPeak,        ///< enough votes, but no peak tried had it as the majority of its clusters
  kFewPoints,     ///< its peak collected fewer than min_votes unused clusters
  kNotConfirmed,  ///< its peak had no (z, y) confirmation
  kCleaning,      ///< cleaning left too few clusters
  kFit,           ///< the fit or the optional trimming failed
  kMixed,         ///< accepted, but already below the match fraction after cleaning
  kGrown,         ///< accepted and matched after cleaning; growth diluted it below the fraction
  kFound,         ///< matched by a track
  kCount,
};
inline constexpr int kLossStages = static_cast<int>(LossStage::kCount);
/// Short names for tables and JSON keys ("clustering", …, "found").
const char* LossStageName(LossStage stage);

/// Why a track matched to no hadron or muon segment passed.
enum class FakeReason : uint8_t {
  kChain,    ///< its hits are mostly of one chain (a segment and the secondary continuing it)
  kEm,       ///< mostly hits of a photon or electron
  kNoTruth,  ///< mostly hits of no segment (noise)
  kMixed,    ///< hits of several hadron/muon segments, none reaching the match fraction
  kCount,
};
inline constexpr int kFakeReasons = static_cast<int>(FakeReason::kCount);
const char* FakeReasonName(FakeReason reason);

/// One event's (or a sum of events') breakdown.
struct LossBreakdown {
  /// Visible segments per length class (by layers with hits) and first stage lost.
  std::vector<std::array<uint64_t, kLossStages>> by_length;
  std::array<uint64_t, kFakeReasons> fakes{};
  std::array<uint64_t, kFakeReasons> fakes_made_by_growth{};  ///< matched before growth
  uint64_t events = 0;
  uint64_t events_with_visible = 0, events_with_findable = 0, events_with_found = 0;
  /// Hits of matched tracks not from the matched segment, split by where they came in
  /// (with the peak's cleaned clusters, or added by growth) …
  uint64_t matched_hits = 0, foreign_hits_at_peak = 0, foreign_hits_from_growth = 0;
  /// … and by the cluster holding them: one mostly of the matched segment (a pad shared
  /// with another particle), one mostly of a segment of its chain (the track runs on past an
  /// interaction), any other cluster.
  uint64_t foreign_in_own_clusters = 0, foreign_in_chain_clusters = 0, foreign_in_other = 0;

  void Resize(int length_classes);
  void Add(const LossBreakdown& other);
  uint64_t Total(LossStage stage) const;
  uint64_t Visible() const;
};

/// Classifies the segments and tracks of one event. `reco` and `traces` must come from one
/// ReconstructEvent call with diagnostics on `event` (whose hits carry their segment ids);
/// `segments` null means an event without truth. Length classes as config's, counted in
/// layers with the segment's hits. *out is overwritten.
void BreakDownEvent(const Event& event, const EventReco& reco, const RecoDiagnostics& diagnostics,
                    const std::vector<TruthSegment>* segments, const RecoConfig& reco_config,
                    const EvaluationConfig& config, LossBreakdown* out);

/// The table printed by `sdhcal evaluate --breakdown`: per length class, the fraction of
/// visible segments lost at each stage; the ceiling; the fakes by reason.
std::string FormatBreakdown(const std::string& label, const LossBreakdown& b,
                            const EvaluationConfig& config);

}  // namespace sdhcal::analysis
