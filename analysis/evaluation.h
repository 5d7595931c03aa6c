// `sdhcal evaluate` as a library call: reconstructs hit files that carry the per-hit segment
// truth, matches their tracks with the truth segments (truth_matching.h) and sums the
// figures of each sample: findable-segment efficiency, purity, fake rate, events with
// tracks, direction residuals.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/loss_breakdown.h"
#include "analysis/truth_matching.h"
#include "core/geometry.h"
#include "reco/reco_config.h"
#include "reco/reco_pipeline.h"

namespace sdhcal::analysis {

/// Mean, RMS and median of a set of values (all 0 when empty).
struct ValueSummary {
  double mean = 0, rms = 0, median = 0;
  size_t n = 0;
};
ValueSummary Summarise(std::vector<double> values);

/// The evaluation of one hit file against its truth file.
struct SampleEvaluation {
  std::string input, truth;  ///< the two paths
  std::string particle;      ///< from the hit file's run metadata
  double energy_gev = 0;
  bool out_of_geometry_drop = false;  ///< hits outside the geometry were dropped (not an error)
  uint64_t out_of_geometry_dropped = 0;
  uint64_t events = 0, with_tracks = 0, with_one_track = 0, tracks = 0;
  uint64_t findable = 0, findable_matched = 0, findable_chain_matched = 0;
  uint64_t matched_tracks = 0, fake_tracks = 0;
  std::vector<uint64_t> by_length, by_length_matched;  ///< per length class
  double purity_sum = 0, chain_purity_sum = 0;         ///< over matched tracks
  std::vector<double> angles_deg, dslope_x, dslope_y;  ///< per matched track
  LossBreakdown breakdown;  ///< summed when EvaluationConfig::breakdown

  /// Adds one event.
  void Add(const EventTruth& event);
};

struct EvaluationResult {
  EvaluationConfig config;
  bool grow = false;  ///< the reconstruction grew its tracks (RecoConfig::growth.enabled)
  std::vector<SampleEvaluation> samples;
};

/// Evaluates inputs[i] against truths[i]. `on_file_done` (optional) runs after each hit file
/// (e.g. to report dropped hits), `on_event_done` after each event, in event order on one
/// thread (e.g. to show progress). Throws std::invalid_argument when the lists differ in
/// length, the config is invalid or a hit file has no segment column, and std::runtime_error
/// for unreadable files or truth segment ids not 0, 1, 2, … per event.
EvaluationResult EvaluateTruth(const std::vector<std::string>& inputs,
                               const std::vector<std::string>& truths, const Geometry& geometry,
                               const RecoConfig& reco, const RecoPipelineOptions& options,
                               const EvaluationConfig& config,
                               const std::function<void(const HitReader&)>& on_file_done = {},
                               const std::function<void()>& on_event_done = {});

/// The evaluation JSON document (definitions, grow, one object per sample).
nlohmann::json EvaluationJson(const EvaluationResult& result);

/// The terminal table: a header line and one line per sample (and each sample's loss
/// breakdown when the evaluation made one).
std::string FormatEvaluationTable(const EvaluationResult& result);

}  // namespace sdhcal::analysis
