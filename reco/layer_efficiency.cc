#include "reco/layer_efficiency.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "core/config_check.h"
#include "reco/track_fit.h"

namespace sdhcal {

void EfficiencyConfig::Validate(const Geometry& geometry) const {
  const auto require = [](bool ok, const std::string& what) {
    if (!ok) throw std::invalid_argument("efficiency settings: " + what);
  };
  const RangeCheck r("efficiency settings");
  r.AboveUpTo(search_radius_cm, 0, 1000, "search_radius_cm (--eff_radius_cm)");
  r.Closed(edge_margin_cm, 0, 1000, "edge_margin_cm (--eff_edge_margin_cm)");
  r.Closed(busy_radius_cm, 0, 1000, "busy_radius_cm (--eff_busy_radius_cm)");
  r.Int(busy_max_hits, 0, 100000, "busy_max_hits (--eff_busy_max_hits)");
  r.Int(min_layers_each_side, 1, geometry.n_layers,
        "min_layers_each_side (--eff_min_layers_each_side)");
  r.Int(min_tracks, 1, 1000000000, "min_tracks (--eff_min_tracks)");
  for (const int k : dead_layers) {
    require(k >= 0 && k < geometry.n_layers,
            "dead_layers (--dead_layers): bad layer '" + std::to_string(k) + "' (layers 0 … " +
                std::to_string(geometry.n_layers - 1) + ")");
  }
  for (const auto& [k, a] : dead_asics) {
    require(k >= 0 && k < geometry.n_layers && a >= 0 && a < geometry.AsicsPerLayer(),
            "dead_asics (--dead_asics): " + std::to_string(k) + ":" + std::to_string(a) +
                " is outside the detector (layers 0 … " + std::to_string(geometry.n_layers - 1) +
                ", ASICs 0 … " + std::to_string(geometry.AsicsPerLayer() - 1) + ")");
  }
}

double EfficiencyCell::Efficiency() const {
  return tracks > 0 ? static_cast<double>(efficient) / tracks
                    : std::numeric_limits<double>::quiet_NaN();
}

double EfficiencyCell::EfficiencyError() const {
  if (tracks == 0) return std::numeric_limits<double>::quiet_NaN();
  const double e = Efficiency();
  return std::sqrt(e * (1 - e) / tracks);
}

double EfficiencyCell::Multiplicity() const {
  return efficient > 0 ? sum_mult / efficient : std::numeric_limits<double>::quiet_NaN();
}

double EfficiencyCell::MultiplicityError() const {
  if (efficient < 2) return std::numeric_limits<double>::quiet_NaN();
  const double m = Multiplicity();
  const double var = std::max(0.0, (sum_mult2 - efficient * m * m) / (efficient - 1));
  return std::sqrt(var / efficient);
}

void EfficiencyCell::Merge(const EfficiencyCell& o) {
  tracks += o.tracks;
  efficient += o.efficient;
  sum_mult += o.sum_mult;
  sum_mult2 += o.sum_mult2;
  dead_crossings += o.dead_crossings;
}

void EfficiencyTotals::Merge(const EfficiencyTotals& o) {
  tracks_found += o.tracks_found;
  tracks_used += o.tracks_used;
  vetoed_busy += o.vetoed_busy;
  vetoed_edge += o.vetoed_edge;
  vetoed_dead += o.vetoed_dead;
  vetoed_short += o.vetoed_short;
}

EfficiencyMap::EfficiencyMap(const Geometry& geometry, EfficiencyConfig config)
    : geometry_(geometry),
      config_(std::move(config)),
      asics_per_layer_(geometry.AsicsPerLayer()),
      layers_(geometry.n_layers),
      asics_(static_cast<size_t>(geometry.n_layers) * asics_per_layer_),
      dead_layer_(geometry.n_layers, 0),
      dead_asic_(asics_.size(), 0) {
  for (int k : config_.dead_layers) {
    if (k >= 0 && k < geometry.n_layers) dead_layer_[k] = 1;
  }
  for (auto [k, a] : config_.dead_asics) {
    if (k >= 0 && k < geometry.n_layers && a >= 0 && a < asics_per_layer_) {
      dead_asic_[k * asics_per_layer_ + a] = 1;
    }
  }
}

bool EfficiencyMap::IsDeadLayer(int k) const { return dead_layer_[k] != 0; }
bool EfficiencyMap::IsDeadAsic(int k, int a) const {
  return dead_asic_[k * asics_per_layer_ + a] != 0;
}

void EfficiencyMap::Measure(const EventReco& reco, std::vector<int>* ids,
                            std::vector<LayerCrossing>* out) const {
  out->clear();
  const Clusters& clusters = reco.clusters;
  const double pitch = geometry_.pad_pitch_cm;
  const double r2 = config_.search_radius_cm * config_.search_radius_cm;
  const double busy2 = config_.busy_radius_cm * config_.busy_radius_cm;
  for (int t = 0; t < static_cast<int>(reco.tracks.size()); ++t) {
    const Track& track = reco.tracks[t];
    // A marker crossing with layer -1 records a track (asic 1: a high-quality one, used).
    out->push_back(LayerCrossing{-1, static_cast<int16_t>(track.quality ? 1 : 0),
                                 LayerCrossing::kCounted, false, 0});
    if (!track.quality) continue;
    const auto track_ids = reco.TrackClusters(t);
    for (int layer = track.first_layer + 1; layer < track.last_layer; ++layer) {
      // Refit without the clusters of this layer: an interpolation between both sides.
      ids->clear();
      int before = 0, after = 0, last_seen = -1;
      for (int c : track_ids) {
        const int k = clusters[c].layer;
        if (k == layer) continue;
        ids->push_back(c);
        if (k != last_seen) (k < layer ? before : after) += 1;  // ids ascend by layer
        last_seen = k;
      }
      // Near the front and back faces, all the layers that exist on that side are enough.
      const int need_before = std::min(config_.min_layers_each_side, layer);
      const int need_after = std::min(config_.min_layers_each_side, geometry_.n_layers - 1 - layer);
      LayerCrossing crossing;
      crossing.layer = static_cast<int16_t>(layer);
      crossing.asic = -1;
      const TrackFit fit = before < need_before || after < need_after
                               ? TrackFit{}
                               : FitTrack(clusters, *ids, pitch);
      if (!fit.ok()) {
        crossing.status = LayerCrossing::kShort;
        out->push_back(crossing);
        continue;
      }
      const double z = geometry_.Z(layer);
      const double x = fit.x.At(z), y = fit.y.At(z);
      const double m = config_.edge_margin_cm;
      if (x < m || y < m || x > geometry_.WidthX() - m || y > geometry_.WidthY() - m) {
        crossing.status = LayerCrossing::kEdge;
        out->push_back(crossing);
        continue;
      }
      const int pad_i = std::clamp(static_cast<int>(x / pitch), 0, geometry_.n_pads_x - 1);
      const int pad_j = std::clamp(static_cast<int>(y / pitch), 0, geometry_.n_pads_y - 1);
      // The ASIC that holds the intercept gets the crossing, wherever it lies in the ASIC: a
      // margin would drop most crossings of a beam aimed at an ASIC corner (issue 34).
      crossing.asic = static_cast<int16_t>(geometry_.Asic(pad_i, pad_j));
      if (IsDeadLayer(layer) || IsDeadAsic(layer, crossing.asic)) {
        crossing.status = LayerCrossing::kDead;
        out->push_back(crossing);
        continue;
      }
      // Closest cluster of this layer within the search radius, and the busy count.
      int best = -1;
      double best_d2 = r2;
      int busy_hits = 0;
      for (int c = clusters.LayerBegin(layer); c < clusters.LayerBegin(layer + 1); ++c) {
        const double dx = clusters[c].x_cm - x, dy = clusters[c].y_cm - y;
        const double d2 = dx * dx + dy * dy;
        if (d2 <= best_d2) {
          best_d2 = d2;
          best = c;
        }
        if (reco.owner[c] != t && d2 < busy2) busy_hits += clusters[c].n_hits;
      }
      if (config_.busy_max_hits >= 0 && busy_hits > config_.busy_max_hits) {
        crossing.status = LayerCrossing::kBusy;
      } else if (best >= 0) {
        crossing.efficient = true;
        crossing.multiplicity = clusters[best].n_hits;
      }
      out->push_back(crossing);
    }
  }
}

void EfficiencyMap::Add(const std::vector<LayerCrossing>& crossings) {
  for (const LayerCrossing& c : crossings) {
    if (c.layer < 0) {
      ++totals_.tracks_found;
      if (c.asic == 1) ++totals_.tracks_used;
      continue;
    }
    EfficiencyCell* const asic =
        c.asic >= 0 ? &asics_[c.layer * asics_per_layer_ + c.asic] : nullptr;
    switch (c.status) {
      case LayerCrossing::kBusy:
        ++totals_.vetoed_busy;
        continue;
      case LayerCrossing::kEdge:
        ++totals_.vetoed_edge;
        continue;
      case LayerCrossing::kShort:
        ++totals_.vetoed_short;
        continue;
      case LayerCrossing::kDead:
        ++totals_.vetoed_dead;
        ++layers_[c.layer].dead_crossings;
        if (asic) ++asic->dead_crossings;
        continue;
      case LayerCrossing::kCounted:
        break;
    }
    for (EfficiencyCell* cell : {&layers_[c.layer], asic}) {
      ++cell->tracks;
      if (c.efficient) {
        ++cell->efficient;
        cell->sum_mult += c.multiplicity;
        cell->sum_mult2 += static_cast<double>(c.multiplicity) * c.multiplicity;
      }
    }
  }
}

void EfficiencyMap::AddEvent(const EventReco& reco, std::vector<int>* scratch_ids) {
  std::vector<LayerCrossing> crossings;
  Measure(reco, scratch_ids, &crossings);
  Add(crossings);
}

void EfficiencyMap::Merge(const EfficiencyMap& other) {
  for (size_t k = 0; k < layers_.size(); ++k) layers_[k].Merge(other.layers_[k]);
  for (size_t a = 0; a < asics_.size(); ++a) asics_[a].Merge(other.asics_[a]);
  totals_.Merge(other.totals_);
}

void EfficiencyMap::SetCell(int k, int asic, const EfficiencyCell& cell) {
  (asic < 0 ? layers_[k] : asics_[k * asics_per_layer_ + asic]) = cell;
}

EfficiencySummary Summarize(const EfficiencyMap& map) {
  EfficiencySummary s;
  std::vector<double> eff, mult;
  for (int k = 0; k < map.geometry().n_layers; ++k) {
    const EfficiencyCell& c = map.layer(k);
    if (map.IsDeadLayer(k) || c.tracks == 0 || map.IsMasked(c)) continue;
    eff.push_back(c.Efficiency());
    if (c.efficient > 0) mult.push_back(c.Multiplicity());
  }
  auto mean_rms = [](const std::vector<double>& v, double* mean, double* rms) {
    if (v.empty()) {
      *mean = *rms = std::numeric_limits<double>::quiet_NaN();
      return;
    }
    double s1 = 0, s2 = 0;
    for (double x : v) s1 += x;
    *mean = s1 / v.size();
    for (double x : v) s2 += (x - *mean) * (x - *mean);
    *rms = std::sqrt(s2 / v.size());
  };
  s.layers = static_cast<int>(eff.size());
  mean_rms(eff, &s.mean_efficiency, &s.rms_efficiency);
  mean_rms(mult, &s.mean_multiplicity, &s.rms_multiplicity);
  return s;
}

}  // namespace sdhcal
