#include "analysis/evaluation.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <unordered_map>

#include "core/event.h"
#include "io/input_error.h"
#include "io/provenance_json.h"
#include "io/truth_csv.h"

namespace sdhcal::analysis {
namespace {

double Fraction(double a, double b) { return b > 0 ? a / b : 0.0; }

double Binomial(double k, double n) {
  return n > 0 ? std::sqrt(std::max(0.0, k / n * (1 - k / n) / n)) : 0.0;
}

nlohmann::json ToJson(const ValueSummary& s) {
  return {{"n", s.n}, {"mean", s.mean}, {"rms", s.rms}, {"median", s.median}};
}

// The truth segments of every event of a truth file, checked to be numbered 0, 1, 2, ….
std::unordered_map<uint64_t, std::vector<TruthSegment>> ReadSegments(const std::string& path) {
  std::unordered_map<uint64_t, std::vector<TruthSegment>> truth;
  ReadTruth(path, [&](const TruthSegment& s) {
    std::vector<TruthSegment>& v = truth[s.event];
    if (s.segment != static_cast<int32_t>(v.size())) {
      throw std::runtime_error(path + ": event " + std::to_string(s.event) +
                               ": segment ids must be 0, 1, 2, ... in order");
    }
    v.push_back(s);
  });
  return truth;
}

// Why `segments` (the truth file's segments of the event, null if it has none) cannot be the
// truth of `event`, or "": a run the truth does not hold, or a hit of a segment beyond the
// event's segments. Either happens only when the truth file is of another sample (another
// seed, energy or run): matching against it would give a wrong efficiency, not an error.
std::string TruthMismatch(const Event& event, const std::vector<TruthSegment>* segments) {
  const int32_t n = segments ? static_cast<int32_t>(segments->size()) : 0;
  if (segments && segments->front().run != event.run) {
    return "run " + std::to_string(event.run) + ", but the truth of this event number is of run " +
           std::to_string(segments->front().run);
  }
  int32_t highest = -1;
  for (const Hit& h : event.hits) highest = std::max(highest, h.segment);
  if (highest >= n) {
    return "a hit of truth segment " + std::to_string(highest) + ", but the truth holds " +
           std::to_string(n) + " segment" + (n == 1 ? "" : "s") + " for this event";
  }
  return "";
}

SampleEvaluation EvaluateSample(const std::string& hits_path, const std::string& truth_path,
                                const Geometry& geometry, const RecoConfig& reco,
                                const RecoPipelineOptions& options, const EvaluationConfig& config,
                                const std::function<void(const HitReader&)>& on_file_done,
                                const std::function<void()>& on_event_done) {
  const auto truth = ReadSegments(truth_path);
  // Every event of a simulated run has at least its primary: a truth file without segments
  // would give an efficiency of nothing against nothing.
  if (truth.empty()) {
    throw std::runtime_error(truth_path + ": holds no truth segment (header only): nothing to "
                             "evaluate " + hits_path + " against");
  }
  SampleEvaluation out;
  out.input = hits_path;
  out.truth = truth_path;
  out.out_of_geometry_drop = options.reader.out_of_geometry == OutOfGeometry::kDrop;
  out.by_length.assign(config.LengthClasses(), 0);
  out.by_length_matched.assign(config.LengthClasses(), 0);
  std::vector<EventTruth> slots(options.batch_events);
  std::vector<LossBreakdown> breakdowns(config.breakdown ? options.batch_events : 0);
  out.breakdown.Resize(config.LengthClasses());
  RecoPipelineCallbacks cb;
  cb.on_file = [&](const HitReader& r) {
    if (!r.has_segment()) {
      throw std::invalid_argument(hits_path + ": no per-hit 'segment' truth column");
    }
    out.particle = r.metadata().particle();
    out.energy_gev = r.metadata().energy_gev();
  };
  cb.on_file_done = [&](const HitReader& r) {
    out.out_of_geometry_dropped = r.dropped_out_of_geometry();
    if (on_file_done) on_file_done(r);
  };
  cb.analyse = [&](size_t slot, const Event& event, const EventReco& event_reco) {
    const auto it = truth.find(event.event);
    const std::vector<TruthSegment>* segments = it == truth.end() ? nullptr : &it->second;
    MatchEventTruth(event, event_reco, segments, config, &slots[slot]);
    if (config.breakdown) {
      // The same reconstruction again, with its peak traces (deterministic: the same tracks).
      thread_local RecoScratch scratch;
      thread_local EventReco traced;
      thread_local RecoDiagnostics diagnostics;
      ReconstructEvent(event, geometry, reco, &scratch, &traced, &diagnostics);
      BreakDownEvent(event, traced, diagnostics, segments, reco, config, &breakdowns[slot]);
    }
  };
  cb.commit = [&](size_t slot, const Event& event) {
    const auto it = truth.find(event.event);
    const std::string mismatch = TruthMismatch(event, it == truth.end() ? nullptr : &it->second);
    if (!mismatch.empty()) {
      throw InputError(hits_path + ": event " + std::to_string(event.event) + ": " + mismatch +
                       ": " + truth_path + " is not the truth of this sample");
    }
    out.Add(slots[slot]);
    if (config.breakdown) out.breakdown.Add(breakdowns[slot]);
    if (on_event_done) on_event_done();
  };
  RunRecoPipeline({hits_path}, geometry, reco, options, cb);
  return out;
}

}  // namespace

ValueSummary Summarise(std::vector<double> v) {
  ValueSummary s;
  s.n = v.size();
  if (v.empty()) return s;
  double sum = 0, sum2 = 0;
  for (const double x : v) {
    sum += x;
    sum2 += x * x;
  }
  s.mean = sum / v.size();
  s.rms = std::sqrt(std::max(0.0, sum2 / v.size() - s.mean * s.mean));
  std::sort(v.begin(), v.end());
  s.median = v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
  return s;
}

void SampleEvaluation::Add(const EventTruth& e) {
  ++events;
  with_tracks += e.n_tracks > 0;
  with_one_track += e.n_tracks == 1;
  tracks += e.n_tracks;
  findable += e.findable;
  findable_matched += e.findable_matched;
  findable_chain_matched += e.findable_chain_matched;
  for (size_t l = 0; l < by_length.size() && l < e.by_length.size(); ++l) {
    by_length[l] += e.by_length[l];
    by_length_matched[l] += e.by_length_matched[l];
  }
  for (const TrackTruth& t : e.tracks) {
    if (!t.matched) {
      ++fake_tracks;
      continue;
    }
    ++matched_tracks;
    purity_sum += t.purity;
    chain_purity_sum += t.chain_purity;
    if (!std::isnan(t.angle_deg)) angles_deg.push_back(t.angle_deg);
    if (!std::isnan(t.dslope_x)) {
      dslope_x.push_back(t.dslope_x);
      dslope_y.push_back(t.dslope_y);
    }
  }
}

EvaluationResult EvaluateTruth(const std::vector<std::string>& inputs,
                               const std::vector<std::string>& truths, const Geometry& geometry,
                               const RecoConfig& reco, const RecoPipelineOptions& options,
                               const EvaluationConfig& config,
                               const std::function<void(const HitReader&)>& on_file_done,
                               const std::function<void()>& on_event_done) {
  if (inputs.size() != truths.size()) {
    throw std::invalid_argument("--input and --truth must list the same number of files (one "
                                "truth file per hit file)");
  }
  config.Validate();
  EvaluationResult result;
  result.config = config;
  result.grow = reco.growth.enabled;
  for (size_t s = 0; s < inputs.size(); ++s) {
    result.samples.push_back(
        EvaluateSample(inputs[s], truths[s], geometry, reco, options, config, on_file_done,
                       on_event_done));
  }
  return result;
}

namespace {

nlohmann::json BreakdownJson(const LossBreakdown& b, const EvaluationConfig& config) {
  nlohmann::json j;
  nlohmann::json classes = nlohmann::json::object();
  for (size_t l = 0; l < b.by_length.size(); ++l) {
    nlohmann::json row = nlohmann::json::object();
    for (int s = 0; s < kLossStages; ++s) {
      row[LossStageName(static_cast<LossStage>(s))] = b.by_length[l][s];
    }
    classes[config.LengthClassName(static_cast<int>(l))] = row;
  }
  j["visible_by_layers_with_hits"] = classes;
  j["events"] = b.events;
  j["events_with_visible"] = b.events_with_visible;
  j["events_with_findable"] = b.events_with_findable;
  j["events_with_found"] = b.events_with_found;
  j["ceiling"] = Fraction(b.events_with_findable, b.events);
  nlohmann::json fakes = nlohmann::json::object(), grown = nlohmann::json::object();
  for (int r = 0; r < kFakeReasons; ++r) {
    fakes[FakeReasonName(static_cast<FakeReason>(r))] = b.fakes[r];
    grown[FakeReasonName(static_cast<FakeReason>(r))] = b.fakes_made_by_growth[r];
  }
  j["fakes"] = fakes;
  j["fakes_matched_before_growth"] = grown;
  j["matched_track_hits"] = b.matched_hits;
  j["foreign_hits_at_peak"] = b.foreign_hits_at_peak;
  j["foreign_hits_from_growth"] = b.foreign_hits_from_growth;
  j["foreign_hits_in_own_clusters"] = b.foreign_in_own_clusters;
  j["foreign_hits_in_chain_clusters"] = b.foreign_in_chain_clusters;
  j["foreign_hits_in_other_clusters"] = b.foreign_in_other;
  return j;
}

nlohmann::json SampleJson(const SampleEvaluation& e, const EvaluationConfig& config) {
  nlohmann::json j;
  j["input"] = e.input;
  j["truth"] = e.truth;
  j["particle"] = e.particle;
  j["energy_gev"] = e.energy_gev;
  j["events"] = e.events;
  if (e.out_of_geometry_drop) j["out_of_geometry_dropped"] = e.out_of_geometry_dropped;
  j["tracks"] = e.tracks;
  j["tracks_per_event"] = Fraction(e.tracks, e.events);
  j["events_with_tracks_fraction"] = Fraction(e.with_tracks, e.events);
  j["events_with_tracks_error"] = Binomial(e.with_tracks, e.events);
  j["events_with_one_track_fraction"] = Fraction(e.with_one_track, e.events);
  j["events_with_one_track_error"] = Binomial(e.with_one_track, e.events);
  j["findable_segments"] = e.findable;
  j["findable_segments_matched"] = e.findable_matched;
  j["efficiency"] = Fraction(e.findable_matched, e.findable);
  j["efficiency_error"] = Binomial(e.findable_matched, e.findable);
  j["matched_tracks"] = e.matched_tracks;
  j["fake_tracks"] = e.fake_tracks;
  j["fake_rate"] = Fraction(e.fake_tracks, e.tracks);
  j["purity"] = Fraction(e.purity_sum, e.matched_tracks);
  nlohmann::json by_layers = nlohmann::json::object();
  for (size_t l = 0; l < e.by_length.size(); ++l) {
    by_layers[config.LengthClassName(static_cast<int>(l))] = {
        {"findable", e.by_length[l]},
        {"efficiency", Fraction(e.by_length_matched[l], e.by_length[l])}};
  }
  j["efficiency_by_layers"] = by_layers;
  j["chain_efficiency"] = Fraction(e.findable_chain_matched, e.findable);
  j["chain_purity"] = Fraction(e.chain_purity_sum, e.matched_tracks);
  j["angle_residual_deg"] = ToJson(Summarise(e.angles_deg));
  j["slope_x_residual"] = ToJson(Summarise(e.dslope_x));
  j["slope_y_residual"] = ToJson(Summarise(e.dslope_y));
  if (config.breakdown) j["breakdown"] = BreakdownJson(e.breakdown, config);
  return j;
}

nlohmann::json Definitions(const EvaluationConfig& c) {
  return {
      {"findable", "charged hadron or muon segment (pdg not 22/11) with isolated clusters "
                   "(majority of hits; the paper's isolation, whatever the reconstruction's) "
                   "in >= " + std::to_string(c.min_layers) + " layers"},
      {"match", "a track matches the segment giving >= " + FormatDouble(c.match_fraction) +
                    " of its hits"},
      {"efficiency", "matched findable segments / findable segments"},
      {"purity", "mean over matched tracks of the fraction of hits from the matched segment"},
      {"fake_rate", "tracks matched to no hadron/muon segment / tracks"},
      {"chain_efficiency", "diagnostic, not the target figure: a findable segment counts as "
                           "found when a track matches it or a segment of its chain (segments "
                           "continuing one another within " + FormatDouble(c.kink_deg) +
                           " degrees)"},
      {"chain_purity", "diagnostic: mean fraction of a matched track's hits from the matched "
                       "segment's chain"}};
}

}  // namespace

nlohmann::json EvaluationJson(const EvaluationResult& result) {
  nlohmann::json out;
  out["definitions"] = Definitions(result.config);
  out["grow"] = result.grow;
  out["samples"] = nlohmann::json::array();
  for (const SampleEvaluation& s : result.samples) {
    out["samples"].push_back(SampleJson(s, result.config));
  }
  AddProvenanceJson(out);
  return out;
}

std::string FormatEvaluationTable(const EvaluationResult& result) {
  char line[256];
  std::snprintf(line, sizeof line, "%-10s %7s %8s %7s %7s %7s %7s %7s %7s %7s %7s\n", "sample",
                "events", "trk/ev", ">=1trk", "=1trk", "eff", "purity", "fake", "dang", "ch.eff",
                "ch.pur");
  std::string out = line;
  for (const SampleEvaluation& e : result.samples) {
    char label[64];
    std::snprintf(label, sizeof label, "%s %g", e.particle.c_str(), e.energy_gev);
    std::snprintf(line, sizeof line,
                  "%-10s %7llu %8.3f %7.4f %7.4f %7.4f %7.4f %7.4f %7.3f %7.4f %7.4f\n", label,
                  static_cast<unsigned long long>(e.events), Fraction(e.tracks, e.events),
                  Fraction(e.with_tracks, e.events), Fraction(e.with_one_track, e.events),
                  Fraction(e.findable_matched, e.findable),
                  Fraction(e.purity_sum, e.matched_tracks),
                  Fraction(e.fake_tracks, e.tracks), Summarise(e.angles_deg).median,
                  Fraction(e.findable_chain_matched, e.findable),
                  Fraction(e.chain_purity_sum, e.matched_tracks));
    out += line;
  }
  if (result.config.breakdown) {
    for (const SampleEvaluation& e : result.samples) {
      char label[64];
      std::snprintf(label, sizeof label, "%s %g", e.particle.c_str(), e.energy_gev);
      out += '\n';
      out += FormatBreakdown(label, e.breakdown, result.config);
    }
  }
  return out;
}

}  // namespace sdhcal::analysis
