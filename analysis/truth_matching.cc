#include "analysis/truth_matching.h"

#include <algorithm>
#include <bitset>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace sdhcal::analysis {
namespace {

// EM pseudo-segments (π0 photons, electron showers, sparse neutron crossings) are not tracks.
// Residuals of a track against the direction of its matched segment.
void DirectionResiduals(const Track& track, const TruthSegment& seg, TrackTruth& tt) {
  const double dx = seg.x1_cm - seg.x0_cm, dy = seg.y1_cm - seg.y0_cm, dz = seg.z1_cm - seg.z0_cm;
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

}  // namespace

bool IsTrackLike(int pdg) { return pdg != 22 && std::abs(pdg) != 11; }

int SegmentCounter::AddCluster(int c) {
  const Cluster& cl = reco.clusters[c];
  for (int h = cl.hit_begin; h < cl.hit_end; ++h) {
    const int s = event.hits[reco.clusters.hit_index[h]].segment;
    ++count[(s >= 0 && s < n_seg ? s : -1) + 1];
  }
  return cl.hit_end - cl.hit_begin;
}

int SegmentCounter::Majority(int* most_hits) const {
  int best = -1, most = count[0];
  for (int s = 0; s < n_seg; ++s) {
    if (count[s + 1] > most) {
      most = count[s + 1];
      best = s;
    }
  }
  *most_hits = most;
  return best;
}

void EvaluationConfig::Validate() const {
  if (min_layers < 1) throw std::invalid_argument("--eval_min_layers must be >= 1");
  if (!(kink_deg >= 0 && kink_deg <= 180)) {
    throw std::invalid_argument("--eval_kink_deg must be in [0, 180]");
  }
  if (!(match_fraction > 0 && match_fraction <= 1)) {
    throw std::invalid_argument("--eval_match_fraction must be in (0, 1]");
  }
  int previous = min_layers;
  for (const int edge : length_class_edges) {
    if (edge <= previous) {
      throw std::invalid_argument(
          "the evaluation's length-class edges must ascend above --eval_min_layers");
    }
    previous = edge;
  }
}

int EvaluationConfig::LengthClass(int layers) const {
  int c = 0;
  while (c < static_cast<int>(length_class_edges.size()) && layers >= length_class_edges[c]) ++c;
  return c;
}

std::string EvaluationConfig::LengthClassName(int length_class) const {
  const int n = static_cast<int>(length_class_edges.size());
  if (length_class >= n) return ">=" + std::to_string(n ? length_class_edges.back() : min_layers);
  const int lo = length_class == 0 ? min_layers : length_class_edges[length_class - 1];
  return std::to_string(lo) + "-" + std::to_string(length_class_edges[length_class] - 1);
}

std::vector<int> SegmentChains(const std::vector<TruthSegment>& segs, double kink_rad) {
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

void MatchEventTruth(const Event& event, const EventReco& reco,
                     const std::vector<TruthSegment>* segs, const EvaluationConfig& config,
                     EventTruth* out) {
  out->n_tracks = static_cast<int>(reco.tracks.size());
  out->findable = out->findable_matched = out->findable_chain_matched = 0;
  out->by_length.assign(config.LengthClasses(), 0);
  out->by_length_matched.assign(config.LengthClasses(), 0);
  out->tracks.assign(reco.tracks.size(), TrackTruth());
  const int n_seg = segs ? static_cast<int>(segs->size()) : 0;
  SegmentCounter counter(event, reco, n_seg);
  // Findable: layers with an isolated cluster (by the paper's isolation) whose hits are mostly
  // from the segment.
  std::vector<std::bitset<256>> layers(n_seg);
  thread_local std::vector<int> isolated;
  SelectIsolated(reco.clusters, config.findable_isolation, &isolated);
  for (const int c : isolated) {
    counter.Clear();
    counter.AddCluster(c);
    int hits = 0;
    const int s = counter.Majority(&hits);
    if (s >= 0) layers[s].set(reco.clusters[c].layer & 255);
  }
  const double kink_rad = config.kink_deg * std::numbers::pi / 180;
  const std::vector<int> chain = segs ? SegmentChains(*segs, kink_rad) : std::vector<int>();
  std::vector<char> findable(n_seg, 0), matched(n_seg, 0), chain_matched(n_seg, 0);
  for (int s = 0; s < n_seg; ++s) {
    findable[s] = IsTrackLike((*segs)[s].pdg) &&
                  static_cast<int>(layers[s].count()) >= config.min_layers;
    out->findable += findable[s];
  }
  for (size_t t = 0; t < reco.tracks.size(); ++t) {
    counter.Clear();
    int hits = 0;
    for (const int c : reco.TrackClusters(static_cast<int>(t))) hits += counter.AddCluster(c);
    int most = 0;
    const int best = counter.Majority(&most);
    TrackTruth& tt = out->tracks[t];
    tt.purity = hits ? static_cast<double>(most) / hits : 0;
    if (best < 0 || !IsTrackLike((*segs)[best].pdg) || tt.purity < config.match_fraction) continue;
    tt.matched = true;
    matched[best] = 1;
    chain_matched[chain[best]] = 1;
    int in_chain = 0;
    for (int s = 0; s < n_seg; ++s) in_chain += chain[s] == chain[best] ? counter.count[s + 1] : 0;
    tt.chain_purity = static_cast<double>(in_chain) / hits;
    DirectionResiduals(reco.tracks[t], (*segs)[best], tt);
  }
  for (int s = 0; s < n_seg; ++s) {
    if (!findable[s]) continue;
    out->findable_matched += matched[s];
    out->findable_chain_matched += chain_matched[chain[s]];
    const int length = config.LengthClass(static_cast<int>(layers[s].count()));
    ++out->by_length[length];
    out->by_length_matched[length] += matched[s];
  }
}

}  // namespace sdhcal::analysis
