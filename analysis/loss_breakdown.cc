#include "analysis/loss_breakdown.h"

#include <algorithm>
#include <bitset>
#include <cstdio>
#include <numbers>

#include "reco/hough_accumulator.h"

namespace sdhcal::analysis {
namespace {

// The segment giving most hits to `clusters` and the fraction it gives (−1, 0 for none).
struct Composition {
  int segment = -1;
  double fraction = 0;
  int hits = 0, most = 0;
};
Composition Compose(SegmentCounter& counter, const std::vector<int>& clusters) {
  counter.Clear();
  Composition c;
  for (const int cl : clusters) c.hits += counter.AddCluster(cl);
  c.segment = counter.Majority(&c.most);
  c.fraction = c.hits ? static_cast<double>(c.most) / c.hits : 0;
  return c;
}

// The most entries of one (z, x) bin when only `clusters` vote.
int OwnVotes(const std::vector<int>& clusters, const EventReco& reco, const HoughBinning& binning) {
  std::vector<double> z, x;
  for (const int c : clusters) {
    z.push_back(reco.clusters[c].z_cm);
    x.push_back(reco.clusters[c].x_cm);
  }
  HoughAccumulator acc;
  FillAccumulator(binning, z, x, &acc);
  int most = 0;
  for (const uint16_t n : acc.counts) most = std::max<int>(most, n);
  return most;
}

int Rank(PeakOutcome o) { return static_cast<int>(o); }

}  // namespace

const char* LossStageName(LossStage stage) {
  static const char* const kNames[kLossStages] = {"clustering", "isolation",  "votes", "taken",
                                                  "no_peak",    "few_points", "zy",    "cleaning",
                                                  "fit",        "mixed",      "grown", "found"};
  return kNames[static_cast<int>(stage)];
}

const char* FakeReasonName(FakeReason reason) {
  static const char* const kNames[kFakeReasons] = {"chain", "em", "no_truth", "mixed"};
  return kNames[static_cast<int>(reason)];
}

void LossBreakdown::Resize(int length_classes) {
  by_length.assign(length_classes, std::array<uint64_t, kLossStages>{});
}

void LossBreakdown::Add(const LossBreakdown& o) {
  if (by_length.size() < o.by_length.size()) by_length.resize(o.by_length.size());
  for (size_t l = 0; l < o.by_length.size(); ++l) {
    for (int s = 0; s < kLossStages; ++s) by_length[l][s] += o.by_length[l][s];
  }
  for (int r = 0; r < kFakeReasons; ++r) {
    fakes[r] += o.fakes[r];
    fakes_made_by_growth[r] += o.fakes_made_by_growth[r];
  }
  events += o.events;
  events_with_visible += o.events_with_visible;
  events_with_findable += o.events_with_findable;
  events_with_found += o.events_with_found;
  matched_hits += o.matched_hits;
  foreign_hits_at_peak += o.foreign_hits_at_peak;
  foreign_hits_from_growth += o.foreign_hits_from_growth;
  foreign_in_own_clusters += o.foreign_in_own_clusters;
  foreign_in_chain_clusters += o.foreign_in_chain_clusters;
  foreign_in_other += o.foreign_in_other;
}

uint64_t LossBreakdown::Total(LossStage stage) const {
  uint64_t n = 0;
  for (const auto& row : by_length) n += row[static_cast<int>(stage)];
  return n;
}

uint64_t LossBreakdown::Visible() const {
  uint64_t n = 0;
  for (int s = 0; s < kLossStages; ++s) n += Total(static_cast<LossStage>(s));
  return n;
}

void BreakDownEvent(const Event& event, const EventReco& reco, const RecoDiagnostics& diag,
                    const std::vector<TruthSegment>* segs, const RecoConfig& reco_config,
                    const EvaluationConfig& config, LossBreakdown* out) {
  out->Resize(config.LengthClasses());
  out->fakes = {};
  out->fakes_made_by_growth = {};
  out->events = 1;
  out->events_with_visible = out->events_with_findable = out->events_with_found = 0;
  out->matched_hits = out->foreign_hits_at_peak = out->foreign_hits_from_growth = 0;
  out->foreign_in_own_clusters = out->foreign_in_chain_clusters = out->foreign_in_other = 0;
  const int n_seg = segs ? static_cast<int>(segs->size()) : 0;
  SegmentCounter counter(event, reco, n_seg);
  const int min_votes = reco_config.hough.min_votes;

  // Per segment: layers with hits, with a majority cluster, with an isolated majority cluster,
  // and its isolated clusters.
  std::vector<std::bitset<256>> hit_layers(n_seg), cluster_layers(n_seg), iso_layers(n_seg);
  for (const Hit& h : event.hits) {
    if (h.segment >= 0 && h.segment < n_seg) hit_layers[h.segment].set(h.k & 255);
  }
  std::vector<int> majority(reco.clusters.size(), -1);
  for (int c = 0; c < reco.clusters.size(); ++c) {
    counter.Clear();
    counter.AddCluster(c);
    int most = 0;
    majority[c] = counter.Majority(&most);
    if (majority[c] >= 0) cluster_layers[majority[c]].set(reco.clusters[c].layer & 255);
  }
  // Findable by the paper's isolation (as the efficiency's denominator); the Hough votes come
  // from the reconstruction's own candidates.
  std::vector<int> isolated;
  SelectIsolated(reco.clusters, config.findable_isolation, &isolated);
  for (const int c : isolated) {
    if (majority[c] >= 0) iso_layers[majority[c]].set(reco.clusters[c].layer & 255);
  }
  std::vector<std::vector<int>> own(n_seg);
  for (const int c : reco.candidates) {
    if (majority[c] >= 0) own[majority[c]].push_back(c);
  }

  // The tracks: matched segment (or the fake's reason), before and after growth.
  std::vector<int> track_segment(reco.tracks.size(), -1);
  std::vector<int> cleaned_segment(reco.tracks.size(), -1);
  for (const PeakTrace& t : diag.peak_traces) {
    if (t.track < 0) continue;
    const Composition before = Compose(counter, t.cleaned);
    if (before.segment >= 0 && IsTrackLike((*segs)[before.segment].pdg) &&
        before.fraction >= config.match_fraction) {
      cleaned_segment[t.track] = before.segment;
    }
  }
  const double kink_rad = config.kink_deg * std::numbers::pi / 180;
  const std::vector<int> chain = segs ? SegmentChains(*segs, kink_rad) : std::vector<int>();
  for (size_t t = 0; t < reco.tracks.size(); ++t) {
    const auto span = reco.TrackClusters(static_cast<int>(t));
    const std::vector<int> clusters(span.begin(), span.end());
    const Composition after = Compose(counter, clusters);
    const bool matched = after.segment >= 0 && IsTrackLike((*segs)[after.segment].pdg) &&
                         after.fraction >= config.match_fraction;
    if (matched) {
      track_segment[t] = after.segment;
      out->matched_hits += after.hits;
      // Foreign hits of the clusters the peak brought in and of those growth added.
      std::vector<int> cleaned;
      for (const PeakTrace& p : diag.peak_traces) {
        if (p.track == static_cast<int>(t)) cleaned = p.cleaned;
      }
      for (const int c : clusters) {
        counter.Clear();
        const int hits = counter.AddCluster(c);
        const int foreign = hits - counter.count[after.segment + 1];
        const int holder = majority[c];
        if (holder == after.segment) {
          out->foreign_in_own_clusters += foreign;
        } else if (holder >= 0 && chain[holder] == chain[after.segment]) {
          out->foreign_in_chain_clusters += foreign;
        } else {
          out->foreign_in_other += foreign;
        }
        if (std::binary_search(cleaned.begin(), cleaned.end(), c)) {
          out->foreign_hits_at_peak += foreign;
        } else {
          out->foreign_hits_from_growth += foreign;
        }
      }
      continue;
    }
    FakeReason reason = FakeReason::kMixed;
    if (after.segment < 0) {
      reason = FakeReason::kNoTruth;
    } else if (!IsTrackLike((*segs)[after.segment].pdg)) {
      reason = FakeReason::kEm;
    } else {
      counter.Clear();
      for (const int c : clusters) counter.AddCluster(c);
      int in_chain = 0;
      for (int s = 0; s < n_seg; ++s) {
        in_chain += chain[s] == chain[after.segment] ? counter.count[s + 1] : 0;
      }
      if (after.hits && static_cast<double>(in_chain) / after.hits >= config.match_fraction) {
        reason = FakeReason::kChain;
      }
    }
    ++out->fakes[static_cast<int>(reason)];
    if (cleaned_segment[t] >= 0) ++out->fakes_made_by_growth[static_cast<int>(reason)];
  }

  // Each visible segment's first loss.
  bool any_visible = false, any_findable = false, any_found = false;
  for (int s = 0; s < n_seg; ++s) {
    if (!IsTrackLike((*segs)[s].pdg)) continue;
    const int layers = static_cast<int>(hit_layers[s].count());
    if (layers < config.min_layers) continue;
    any_visible = true;
    LossStage stage = LossStage::kFound;
    const bool findable = static_cast<int>(iso_layers[s].count()) >= config.min_layers;
    if (static_cast<int>(cluster_layers[s].count()) < config.min_layers) {
      stage = LossStage::kClustering;
    } else if (!findable) {
      stage = LossStage::kIsolation;
    } else if (std::find(track_segment.begin(), track_segment.end(), s) != track_segment.end()) {
      stage = LossStage::kFound;
    } else {
      // The furthest any peak whose clusters were mostly this segment's got.
      int furthest = -1, track = -1;
      for (const PeakTrace& t : diag.peak_traces) {
        int mine = 0;
        for (const int c : t.points) mine += majority[c] == s;
        if (2 * mine <= static_cast<int>(t.points.size()) || mine == 0) continue;
        if (Rank(t.outcome) > furthest) {
          furthest = Rank(t.outcome);
          track = t.track;
        }
      }
      if (furthest < 0) {
        int taken = 0;
        for (const int c : own[s]) taken += reco.owner[c] >= 0;
        const int left = static_cast<int>(own[s].size()) - taken;
        if (diag.zx_binning && OwnVotes(own[s], reco, *diag.zx_binning) < min_votes) {
          stage = LossStage::kVotes;
        } else if (taken > 0 && left < min_votes) {
          stage = LossStage::kTaken;
        } else {
          stage = LossStage::kNoPeak;
        }
      } else {
        switch (static_cast<PeakOutcome>(furthest)) {
          case PeakOutcome::kFewPoints:
            stage = LossStage::kFewPoints;
            break;
          case PeakOutcome::kNotConfirmed:
            stage = LossStage::kNotConfirmed;
            break;
          case PeakOutcome::kCleanedAway:
            stage = LossStage::kCleaning;
            break;
          case PeakOutcome::kFitFailed:
          case PeakOutcome::kTrimmedAway:
            stage = LossStage::kFit;
            break;
          case PeakOutcome::kAccepted:
            stage =
                track >= 0 && cleaned_segment[track] == s ? LossStage::kGrown : LossStage::kMixed;
            break;
        }
      }
    }
    any_findable |= findable;
    any_found |= stage == LossStage::kFound;
    ++out->by_length[config.LengthClass(layers)][static_cast<int>(stage)];
  }
  out->events_with_visible = any_visible;
  out->events_with_findable = any_findable;
  out->events_with_found = any_found;
}

std::string FormatBreakdown(const std::string& label, const LossBreakdown& b,
                            const EvaluationConfig& config) {
  std::string out = "breakdown " + label +
                    ": first stage losing each visible hadron/muon "
                    "segment (hits in >= " +
                    std::to_string(config.min_layers) + " layers), % of the class\n";
  char cell[64];
  std::snprintf(cell, sizeof cell, "%-8s %7s", "layers", "visible");
  out += cell;
  for (int s = 0; s < kLossStages; ++s) {
    std::snprintf(cell, sizeof cell, " %10s", LossStageName(static_cast<LossStage>(s)));
    out += cell;
  }
  out += "\n";
  auto row = [&](const std::string& name, const std::array<uint64_t, kLossStages>& counts) {
    uint64_t total = 0;
    for (const uint64_t n : counts) total += n;
    std::snprintf(cell, sizeof cell, "%-8s %7llu", name.c_str(),
                  static_cast<unsigned long long>(total));
    out += cell;
    for (const uint64_t n : counts) {
      std::snprintf(cell, sizeof cell, " %10.1f", total ? 100.0 * n / total : 0.0);
      out += cell;
    }
    out += "\n";
  };
  std::array<uint64_t, kLossStages> all{};
  for (size_t l = 0; l < b.by_length.size(); ++l) {
    row(config.LengthClassName(static_cast<int>(l)), b.by_length[l]);
    for (int s = 0; s < kLossStages; ++s) all[s] += b.by_length[l][s];
  }
  row("all", all);
  const double ev = b.events ? static_cast<double>(b.events) : 1.0;
  std::snprintf(cell, sizeof cell, "%.4f", b.events_with_visible / ev);
  out += "events with a visible segment " + std::string(cell);
  std::snprintf(cell, sizeof cell, "%.4f", b.events_with_findable / ev);
  out += ", with a findable one (the ceiling) " + std::string(cell);
  std::snprintf(cell, sizeof cell, "%.4f", b.events_with_found / ev);
  out += ", with one found " + std::string(cell) + "\n";
  uint64_t fakes = 0, grown = 0;
  for (int r = 0; r < kFakeReasons; ++r) {
    fakes += b.fakes[r];
    grown += b.fakes_made_by_growth[r];
  }
  out += "fakes " + std::to_string(fakes) + ":";
  for (int r = 0; r < kFakeReasons; ++r) {
    out += std::string(" ") + FakeReasonName(static_cast<FakeReason>(r)) + " " +
           std::to_string(b.fakes[r]);
  }
  out += " (matched after cleaning, spoilt by growth or trimming: " + std::to_string(grown) + ")\n";
  const double mh = b.matched_hits ? static_cast<double>(b.matched_hits) : 1.0;
  std::snprintf(cell, sizeof cell, "%.2f %% at the peak, %.2f %% from growth",
                100 * b.foreign_hits_at_peak / mh, 100 * b.foreign_hits_from_growth / mh);
  out += "foreign hits of matched tracks: " + std::string(cell);
  std::snprintf(cell, sizeof cell, "; %.2f / %.2f / %.2f %%", 100 * b.foreign_in_own_clusters / mh,
                100 * b.foreign_in_chain_clusters / mh, 100 * b.foreign_in_other / mh);
  out += cell;
  out += " in its own / its chain's / other clusters\n";
  return out;
}

}  // namespace sdhcal::analysis
