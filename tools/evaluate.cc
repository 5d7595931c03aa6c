// `sdhcal evaluate`: compares the Hough-transform tracks with the simulation truth (issue 4):
// findable-segment efficiency, purity, fake rate, events with tracks, direction residuals.
#include <gflags/gflags.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <bitset>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

#include "reco/io/atomic_file.h"
#include "reco/observables.h"
#include "reco/parallel.h"
#include "reco/reco_pipeline.h"
#include "sim/truth_csv.h"
#include "tools/command.h"
#include "tools/common_flags.h"
#include "tools/reco_flags.h"

DEFINE_int32(eval_min_layers, 7,
             "Findable segment: a charged hadron/muon leaving isolated clusters in >= N layers");
DEFINE_double(eval_match_fraction, 0.5,
              "A track matches a segment when at least this fraction of its hits come from it");
DEFINE_double(eval_kink_deg, 10.0,
              "Diagnostic only: hadron/muon segments where one starts at the end of another "
              "and turns by at most this angle (degrees) form one chain for the chain_* figures");

namespace sdhcal::tools {
namespace {

// EM pseudo-segments (π0 photons, electron showers, sparse neutron crossings) are not tracks.
bool IsTrackLike(int pdg) { return pdg != 22 && std::abs(pdg) != 11; }

struct TrackTruth {
  bool matched = false;       // ≥ match fraction of its hits from one hadron/muon segment
  double purity = 0;          // fraction of its hits from its majority segment
  double chain_purity = 0;    // fraction of its hits from the matched segment's chain
  double angle_deg = NAN;     // 3D angle to the matched segment's direction
  double dslope_x = NAN, dslope_y = NAN;
};

// Findable segments by the number of layers with isolated clusters: 7–9, 10–12, 13–19, ≥ 20.
constexpr int kLengthClasses = 4;
int LengthClass(int layers) { return layers < 10 ? 0 : layers < 13 ? 1 : layers < 20 ? 2 : 3; }
const char* kLengthNames[kLengthClasses] = {"7-9", "10-12", "13-19", ">=20"};

struct EventTruth {
  int n_tracks = 0;
  int findable = 0;
  int findable_matched = 0;
  int findable_chain_matched = 0;  // the segment or one of its chain matched
  int by_length[kLengthClasses] = {}, by_length_matched[kLengthClasses] = {};
  std::vector<TrackTruth> tracks;
};

struct Summary {
  double mean = 0, rms = 0, median = 0;
  size_t n = 0;
};

Summary Summarise(std::vector<double> v) {
  Summary s;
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

nlohmann::json ToJson(const Summary& s) {
  return {{"n", s.n}, {"mean", s.mean}, {"rms", s.rms}, {"median", s.median}};
}

// Truth of one event from its segments and reconstruction.
// Chain id of each segment: hadron/muon segments are linked when one starts where another
// ends (within 10 µm) and the direction turns by at most kink_rad (an inelastic interaction
// whose leading secondary goes on nearly straight: the simulation starts a new segment).
std::vector<int> Chains(const std::vector<TruthSegment>& segs, double kink_rad) {
  const int n = static_cast<int>(segs.size());
  std::vector<int> chain(n);
  for (int s = 0; s < n; ++s) chain[s] = s;
  auto root = [&](int s) {
    while (chain[s] != s) s = chain[s] = chain[chain[s]];
    return s;
  };
  auto direction = [](const TruthSegment& t, double d[3]) {
    d[0] = t.x1_cm - t.x0_cm;
    d[1] = t.y1_cm - t.y0_cm;
    d[2] = t.z1_cm - t.z0_cm;
    return std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  };
  const double cos_kink = std::cos(kink_rad);
  for (int a = 0; a < n; ++a) {
    double da[3];
    const double la = direction(segs[a], da);
    if (!IsTrackLike(segs[a].pdg) || la <= 0) continue;
    for (int b = 0; b < n; ++b) {
      const TruthSegment& sa = segs[a];
      const TruthSegment& sb = segs[b];
      if (b == a || !IsTrackLike(sb.pdg)) continue;
      if (std::abs(sb.x0_cm - sa.x1_cm) + std::abs(sb.y0_cm - sa.y1_cm) +
              std::abs(sb.z0_cm - sa.z1_cm) > 1e-3) {
        continue;
      }
      double db[3];
      const double lb = direction(sb, db);
      if (lb <= 0 || (da[0] * db[0] + da[1] * db[1] + da[2] * db[2]) < cos_kink * la * lb) continue;
      chain[root(a)] = root(b);
    }
  }
  for (int s = 0; s < n; ++s) chain[s] = root(s);
  return chain;
}

void Analyse(const Event& event, const EventReco& reco, const std::vector<TruthSegment>* segs,
             int min_layers, double match_fraction, double kink_rad, EventTruth* out) {
  out->n_tracks = static_cast<int>(reco.tracks.size());
  out->findable = out->findable_matched = out->findable_chain_matched = 0;
  std::fill(std::begin(out->by_length), std::end(out->by_length), 0);
  std::fill(std::begin(out->by_length_matched), std::end(out->by_length_matched), 0);
  out->tracks.assign(reco.tracks.size(), TrackTruth());
  const int n_seg = segs ? static_cast<int>(segs->size()) : 0;
  auto segment_of_hit = [&](int hit) {
    const int s = event.hits[hit].segment;
    return (s >= 0 && s < n_seg) ? s : -1;
  };
  // Findable: layers with an isolated cluster whose hits are mostly from the segment.
  std::vector<std::bitset<256>> layers(n_seg);
  std::vector<int> count(n_seg + 1);
  auto majority = [&](const Cluster& c, int* best_hits) {
    std::fill(count.begin(), count.end(), 0);
    for (int h = c.hit_begin; h < c.hit_end; ++h) ++count[segment_of_hit(reco.clusters.hit_index[h]) + 1];
    int best = -1, most = count[0];
    for (int s = 0; s < n_seg; ++s) {
      if (count[s + 1] > most) {
        most = count[s + 1];
        best = s;
      }
    }
    *best_hits = most;
    return best;
  };
  for (const int c : reco.candidates) {
    int hits = 0;
    const int s = majority(reco.clusters[c], &hits);
    if (s >= 0) layers[s].set(reco.clusters[c].layer & 255);
  }
  const std::vector<int> chain = segs ? Chains(*segs, kink_rad) : std::vector<int>();
  std::vector<char> findable(n_seg, 0), matched(n_seg, 0), chain_matched(n_seg, 0);
  for (int s = 0; s < n_seg; ++s) {
    findable[s] = IsTrackLike((*segs)[s].pdg) && static_cast<int>(layers[s].count()) >= min_layers;
    out->findable += findable[s];
  }
  for (size_t t = 0; t < reco.tracks.size(); ++t) {
    std::fill(count.begin(), count.end(), 0);
    int hits = 0;
    for (const int c : reco.TrackClusters(static_cast<int>(t))) {
      const Cluster& cl = reco.clusters[c];
      for (int h = cl.hit_begin; h < cl.hit_end; ++h) {
        ++count[segment_of_hit(reco.clusters.hit_index[h]) + 1];
        ++hits;
      }
    }
    int best = -1, most = count[0];
    for (int s = 0; s < n_seg; ++s) {
      if (count[s + 1] > most) {
        most = count[s + 1];
        best = s;
      }
    }
    TrackTruth& tt = out->tracks[t];
    tt.purity = hits ? static_cast<double>(most) / hits : 0;
    if (best < 0 || !IsTrackLike((*segs)[best].pdg) || tt.purity < match_fraction) continue;
    tt.matched = true;
    matched[best] = 1;
    chain_matched[chain[best]] = 1;
    int in_chain = 0;
    for (int s = 0; s < n_seg; ++s) in_chain += chain[s] == chain[best] ? count[s + 1] : 0;
    tt.chain_purity = static_cast<double>(in_chain) / hits;
    const TruthSegment& seg = (*segs)[best];
    const double dx = seg.x1_cm - seg.x0_cm, dy = seg.y1_cm - seg.y0_cm, dz = seg.z1_cm - seg.z0_cm;
    const Track& track = reco.tracks[t];
    const double norm_t = std::sqrt(track.fit.x.slope * track.fit.x.slope +
                                    track.fit.y.slope * track.fit.y.slope + 1);
    const double norm_s = std::sqrt(dx * dx + dy * dy + dz * dz);
    if (norm_s > 0) {
      const double cosine =
          std::abs(track.fit.x.slope * dx + track.fit.y.slope * dy + dz) / (norm_t * norm_s);
      tt.angle_deg = std::acos(std::min(1.0, cosine)) * 180 / std::numbers::pi;
    }
    if (std::abs(dz) > 1e-6) {
      tt.dslope_x = track.fit.x.slope - dx / dz;
      tt.dslope_y = track.fit.y.slope - dy / dz;
    }
  }
  for (int s = 0; s < n_seg; ++s) {
    if (!findable[s]) continue;
    out->findable_matched += matched[s];
    out->findable_chain_matched += chain_matched[chain[s]];
    const int length = LengthClass(static_cast<int>(layers[s].count()));
    ++out->by_length[length];
    out->by_length_matched[length] += matched[s];
  }
}

nlohmann::json EvaluateSample(const std::string& hits_path, const std::string& truth_path,
                              const Geometry& geometry, const RecoConfig& config,
                              const RecoPipelineOptions& options) {
  std::unordered_map<uint64_t, std::vector<TruthSegment>> truth;
  ReadTruth(truth_path, [&](const TruthSegment& s) {
    std::vector<TruthSegment>& v = truth[s.event];
    if (s.segment != static_cast<int32_t>(v.size())) {
      throw std::runtime_error(truth_path + ": event " + std::to_string(s.event) +
                               ": segment ids must be 0, 1, 2, ... in order");
    }
    v.push_back(s);
  });
  std::vector<EventTruth> slots(options.batch_events);
  std::string particle;
  double energy = 0;
  uint64_t events = 0, with_tracks = 0, with_one = 0, n_tracks = 0, findable = 0,
           findable_matched = 0, findable_chain_matched = 0, matched_tracks = 0, fake_tracks = 0;
  uint64_t by_length[kLengthClasses] = {}, by_length_matched[kLengthClasses] = {};
  double purity_sum = 0, chain_purity_sum = 0;
  std::vector<double> angles, dsx, dsy;
  RecoPipelineCallbacks cb;
  cb.on_file = [&](const HitReader& r) {
    if (!r.has_segment()) {
      throw std::invalid_argument(hits_path + ": no per-hit 'segment' truth column");
    }
    particle = r.metadata().particle();
    energy = r.metadata().energy_gev();
  };
  uint64_t dropped = 0;
  cb.on_file_done = [&](const HitReader& r) {
    dropped = r.dropped_out_of_geometry();
    ReportOutOfGeometry("evaluate", r);
  };
  cb.analyse = [&](size_t slot, const Event& event, const EventReco& reco) {
    const auto it = truth.find(event.event);
    Analyse(event, reco, it == truth.end() ? nullptr : &it->second, FLAGS_eval_min_layers,
            FLAGS_eval_match_fraction, FLAGS_eval_kink_deg * std::numbers::pi / 180, &slots[slot]);
  };
  cb.commit = [&](size_t slot, const Event&) {
    const EventTruth& e = slots[slot];
    ++events;
    with_tracks += e.n_tracks > 0;
    with_one += e.n_tracks == 1;
    n_tracks += e.n_tracks;
    findable += e.findable;
    findable_matched += e.findable_matched;
    findable_chain_matched += e.findable_chain_matched;
    for (int l = 0; l < kLengthClasses; ++l) {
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
      if (!std::isnan(t.angle_deg)) angles.push_back(t.angle_deg);
      if (!std::isnan(t.dslope_x)) {
        dsx.push_back(t.dslope_x);
        dsy.push_back(t.dslope_y);
      }
    }
  };
  RunRecoPipeline({hits_path}, geometry, config, options, cb);
  auto fraction = [](double a, double b) { return b > 0 ? a / b : 0.0; };
  auto binomial = [](double k, double n) {
    return n > 0 ? std::sqrt(std::max(0.0, k / n * (1 - k / n) / n)) : 0.0;
  };
  nlohmann::json j;
  j["input"] = hits_path;
  j["truth"] = truth_path;
  j["particle"] = particle;
  j["energy_gev"] = energy;
  j["events"] = events;
  if (options.reader.out_of_geometry == OutOfGeometry::kDrop) {
    j["out_of_geometry_dropped"] = dropped;
  }
  j["tracks"] = n_tracks;
  j["tracks_per_event"] = fraction(n_tracks, events);
  j["events_with_tracks_fraction"] = fraction(with_tracks, events);
  j["events_with_tracks_error"] = binomial(with_tracks, events);
  j["events_with_one_track_fraction"] = fraction(with_one, events);
  j["events_with_one_track_error"] = binomial(with_one, events);
  j["findable_segments"] = findable;
  j["findable_segments_matched"] = findable_matched;
  j["efficiency"] = fraction(findable_matched, findable);
  j["efficiency_error"] = binomial(findable_matched, findable);
  j["matched_tracks"] = matched_tracks;
  j["fake_tracks"] = fake_tracks;
  j["fake_rate"] = fraction(fake_tracks, n_tracks);
  j["purity"] = fraction(purity_sum, matched_tracks);
  nlohmann::json by_layers = nlohmann::json::object();
  for (int l = 0; l < kLengthClasses; ++l) {
    by_layers[kLengthNames[l]] = {{"findable", by_length[l]},
                                  {"efficiency", fraction(by_length_matched[l], by_length[l])}};
  }
  j["efficiency_by_layers"] = by_layers;
  j["chain_efficiency"] = fraction(findable_chain_matched, findable);
  j["chain_purity"] = fraction(chain_purity_sum, matched_tracks);
  j["angle_residual_deg"] = ToJson(Summarise(angles));
  j["slope_x_residual"] = ToJson(Summarise(dsx));
  j["slope_y_residual"] = ToJson(Summarise(dsy));
  return j;
}

int RunEvaluate() {
  RequireFlag("input", FLAGS_input);
  RequireFlag("truth", FLAGS_truth);
  RequireFlag("output", FLAGS_output);
  const std::vector<std::string> inputs = SplitList(FLAGS_input), truths = SplitList(FLAGS_truth);
  if (inputs.size() != truths.size()) {
    throw std::invalid_argument("--input and --truth must list the same number of files (one "
                                "truth file per hit file)");
  }
  if (FLAGS_eval_min_layers < 1) throw std::invalid_argument("--eval_min_layers must be >= 1");
  if (!(FLAGS_eval_kink_deg >= 0 && FLAGS_eval_kink_deg <= 180)) {
    throw std::invalid_argument("--eval_kink_deg must be in [0, 180]");
  }
  if (!(FLAGS_eval_match_fraction > 0 && FLAGS_eval_match_fraction <= 1)) {
    throw std::invalid_argument("--eval_match_fraction must be in (0, 1]");
  }
  const Geometry geometry = GeometryFromFlags();
  const RecoConfig config = RecoConfigFromFlags();
  ValidateRecoConfig(config, geometry);
  RecoPipelineOptions options;
  options.threads = ResolveThreads(FLAGS_threads);
  options.batch_events = static_cast<size_t>(std::max(1, FLAGS_batch_events));
  options.reader = HitReaderOptionsFromFlags();
  nlohmann::json out;
  out["definitions"] = {
      {"findable", "charged hadron or muon segment (pdg not 22/11) with isolated clusters "
                   "(majority of hits) in >= " + std::to_string(FLAGS_eval_min_layers) + " layers"},
      {"match", "a track matches the segment giving >= " +
                    FormatDouble(FLAGS_eval_match_fraction) + " of its hits"},
      {"efficiency", "matched findable segments / findable segments"},
      {"purity", "mean over matched tracks of the fraction of hits from the matched segment"},
      {"fake_rate", "tracks matched to no hadron/muon segment / tracks"},
      {"chain_efficiency", "diagnostic, not the target figure: a findable segment counts as "
                           "found when a track matches it or a segment of its chain (segments "
                           "continuing one another within " + FormatDouble(FLAGS_eval_kink_deg) +
                           " degrees)"},
      {"chain_purity", "diagnostic: mean fraction of a matched track's hits from the matched "
                       "segment's chain"}};
  out["grow"] = config.growth.enabled;
  out["samples"] = nlohmann::json::array();
  std::printf("%-10s %7s %8s %7s %7s %7s %7s %7s %7s %7s %7s\n", "sample", "events", "trk/ev",
              ">=1trk", "=1trk", "eff", "purity", "fake", "dang", "ch.eff", "ch.pur");
  for (size_t s = 0; s < inputs.size(); ++s) {
    nlohmann::json j = EvaluateSample(inputs[s], truths[s], geometry, config, options);
    char label[64];
    std::snprintf(label, sizeof label, "%s %g", j["particle"].get<std::string>().c_str(),
                  j["energy_gev"].get<double>());
    std::printf("%-10s %7llu %8.3f %7.4f %7.4f %7.4f %7.4f %7.4f %7.3f %7.4f %7.4f\n", label,
                static_cast<unsigned long long>(j["events"].get<uint64_t>()),
                j["tracks_per_event"].get<double>(), j["events_with_tracks_fraction"].get<double>(),
                j["events_with_one_track_fraction"].get<double>(), j["efficiency"].get<double>(),
                j["purity"].get<double>(), j["fake_rate"].get<double>(),
                j["angle_residual_deg"]["median"].get<double>(), j["chain_efficiency"].get<double>(),
                j["chain_purity"].get<double>());
    out["samples"].push_back(std::move(j));
  }
  WriteFileAtomically(FLAGS_output, out.dump(2) + "\n");
  return 0;
}

}  // namespace

SDHCAL_REGISTER_COMMAND(Command{
    .name = "evaluate",
    .summary = "compare Hough-transform tracks with the simulation truth (JSON)",
    .usage = "sdhcal evaluate --input=HITS[,HITS...] --truth=SEGMENTS.csv[,...] --output=EVAL.json",
    .flags = Flags({{"input", "truth", "output", "eval_min_layers", "eval_match_fraction", "eval_kink_deg",
                     "batch_events", "threads"},
                    kHitReaderFlags, kGeometryFlags, RecoFlagNames()}),
    .run = RunEvaluate,
    .order = 35,
});

}  // namespace sdhcal::tools
