#include "analysis/hit_observables.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <stdexcept>

#include "core/event.h"
#include "fit/histogram.h"

namespace sdhcal::report {
namespace {

int Index(HitObservable o) { return static_cast<int>(o); }

bool IsDistribution(HitObservable o) {
  return o != HitObservable::kThreshold2VsLayer && o != HitObservable::kThreshold3VsLayer;
}

// Mean of values with sums Σv, Σv² over n entries, error σ/√n (σ with n − 1).
Measured MeanFromSums(double sum, double sum2, int64_t n) {
  if (n == 0) return {};
  const double nn = static_cast<double>(n);
  const double mean = sum / nn;
  if (n < 2) return {mean, kNaN};
  const double var = std::max(0.0, (sum2 - sum * mean) / (nn - 1));
  return {mean, std::sqrt(var / nn)};
}

bool SameGeometry(const Geometry& a, const Geometry& b) {
  return a.n_layers == b.n_layers && a.n_pads_x == b.n_pads_x && a.n_pads_y == b.n_pads_y &&
         a.pad_pitch_cm == b.pad_pitch_cm;
}

bool SameConfig(const HitObservablesConfig& a, const HitObservablesConfig& b) {
  return a.nhit_bin == b.nhit_bin && a.nhit_max == b.nhit_max &&
         a.radial_max_cm == b.radial_max_cm && a.per_fired_layer_bin == b.per_fired_layer_bin &&
         a.per_fired_layer_max == b.per_fired_layer_max;
}

void RequireCompatible(const HitObservables& a, const HitObservables& b, const char* what) {
  if (!SameGeometry(a.geometry(), b.geometry()) || !SameConfig(a.config(), b.config())) {
    throw std::invalid_argument(std::string(what) +
                                ": the samples have different geometries or binnings");
  }
}

}  // namespace

void HitObservablesConfig::Validate() const {
  // Every axis under the one rule of fit::AxisBins (at most fit::kMaxHistogramBins bins). The
  // messages start with the field, which is the flag without its --compare_hits_ prefix.
  if (nhit_bin < 1) throw std::invalid_argument("nhit_bin must be >= 1");
  if (nhit_max < nhit_bin) throw std::invalid_argument("nhit_max must be >= nhit_bin");
  if (nhit_max / nhit_bin > fit::kMaxHistogramBins) {
    throw std::invalid_argument("nhit_bin = " + std::to_string(nhit_bin) + " gives " +
                                std::to_string(nhit_max / nhit_bin) + " bins over [0, " +
                                std::to_string(nhit_max) + ") (nhit_max), more than " +
                                std::to_string(fit::kMaxHistogramBins) +
                                " (the most bins of any histogram axis)");
  }
  if (!(radial_max_cm > 0) || !std::isfinite(radial_max_cm)) {
    throw std::invalid_argument("radial_max_cm must be a finite number > 0");
  }
  fit::AxisBins(per_fired_layer_max, per_fired_layer_bin, "per_fired_layer_max",
                "per_fired_layer_bin");
  if (!(per_fired_layer_max >= per_fired_layer_bin)) {
    throw std::invalid_argument("per_fired_layer_max must be >= per_fired_layer_bin");
  }
}

std::string HitObservableName(HitObservable o) {
  static const char* const kNames[kNumHitObservables] = {
      "nhit",   "thresholds",           "layer_profile",        "fired_layers",
      "event_mean_layer", "radial", "hits_per_fired_layer", "n2_fraction_vs_layer",
      "n3_fraction_vs_layer"};
  return kNames[Index(o)];
}

HitObservables::HitObservables(const Geometry& geometry, const HitObservablesConfig& config)
    : geometry_(geometry), config_(config) {
  config_.Validate();
  const int layers = geometry_.n_layers;
  layer_threshold_hits_.assign(layers, {0, 0, 0});
  layer_fired_.assign(layers, 0);
  const int nhit_bins = config_.nhit_max / config_.nhit_bin;
  if (!(config_.radial_max_cm / geometry_.pad_pitch_cm <= fit::kMaxHistogramBins)) {
    throw std::invalid_argument(
        "radial_max_cm (--compare_hits_radial_max_cm) = " + FormatDouble(config_.radial_max_cm) +
        " gives more than " + std::to_string(fit::kMaxHistogramBins) +
        " bins of one pad pitch (the most bins of any histogram axis)");
  }
  const int radial_bins =
      std::max(1, static_cast<int>(std::ceil(config_.radial_max_cm / geometry_.pad_pitch_cm)));
  const int per_layer_bins = fit::AxisBins(config_.per_fired_layer_max,
                                           config_.per_fired_layer_bin, "per_fired_layer_max",
                                           "per_fired_layer_bin");
  hist_[Index(HitObservable::kNhit)] =
      BinnedCounts(0, static_cast<double>(nhit_bins) * config_.nhit_bin, nhit_bins);
  hist_[Index(HitObservable::kThresholds)] = BinnedCounts(0.5, 3.5, 3);
  hist_[Index(HitObservable::kLayerProfile)] = BinnedCounts(-0.5, layers - 0.5, layers);
  // Integer counts n in the bin [n − ½, n + ½), 0 … n_layers.
  hist_[Index(HitObservable::kFiredLayers)] = BinnedCounts(-0.5, layers + 0.5, layers + 1);
  hist_[Index(HitObservable::kEventMeanLayer)] = BinnedCounts(-0.5, layers - 0.5, layers);
  hist_[Index(HitObservable::kRadial)] =
      BinnedCounts(0, radial_bins * geometry_.pad_pitch_cm, radial_bins);
  hist_[Index(HitObservable::kHitsPerFiredLayer)] =
      BinnedCounts(0, per_layer_bins * config_.per_fired_layer_bin, per_layer_bins);
}

void HitObservables::Add(const Event& event) {
  ++events_;
  const size_t n = event.hits.size();
  const double nhit = static_cast<double>(n);
  hist_[Index(HitObservable::kNhit)].Fill(nhit);
  nhit_mean_.Add(nhit);
  if (n == 0) {
    hist_[Index(HitObservable::kFiredLayers)].Fill(0);
    fired_mean_.Add(0);
    return;
  }
  double sx = 0, sy = 0;
  int64_t sk = 0;
  std::fill(layer_fired_.begin(), layer_fired_.end(), 0);
  for (const Hit& h : event.hits) {
    if (!geometry_.Contains(h.i, h.j, h.k) || h.threshold < 1 || h.threshold > 3) {
      throw std::out_of_range("HitObservables::Add: event " + std::to_string(event.event) +
                              " has a hit outside the geometry or threshold 1 … 3");
    }
    sx += geometry_.X(h.i);
    sy += geometry_.Y(h.j);
    sk += h.k;
    layer_fired_[h.k] = 1;
    ++layer_threshold_hits_[h.k][h.threshold - 1];
    hist_[Index(HitObservable::kThresholds)].Fill(h.threshold);
    hist_[Index(HitObservable::kLayerProfile)].Fill(h.k);
    sum_layer2_ += static_cast<int64_t>(h.k) * h.k;
  }
  hits_ += static_cast<int64_t>(n);
  sum_layer_ += sk;
  const double xb = sx / nhit, yb = sy / nhit;
  BinnedCounts& radial = hist_[Index(HitObservable::kRadial)];
  for (const Hit& h : event.hits) {
    const double r = std::hypot(geometry_.X(h.i) - xb, geometry_.Y(h.j) - yb);
    sum_r_ += r;
    sum_r2_ += r * r;
    if (r < radial.hi) {
      radial.Fill(r);
    } else {
      ++radial_overflow_;
    }
  }
  int fired = 0;
  for (uint8_t f : layer_fired_) fired += f;
  hist_[Index(HitObservable::kFiredLayers)].Fill(fired);
  fired_mean_.Add(fired);
  const double mean_layer = static_cast<double>(sk) / nhit;
  hist_[Index(HitObservable::kEventMeanLayer)].Fill(mean_layer);
  event_layer_mean_.Add(mean_layer);
  const double per_layer = nhit / fired;
  hist_[Index(HitObservable::kHitsPerFiredLayer)].Fill(per_layer);
  per_layer_mean_.Add(per_layer);
}

void HitObservables::Merge(const HitObservables& other) {
  RequireCompatible(*this, other, "HitObservables::Merge");
  events_ += other.events_;
  hits_ += other.hits_;
  sum_layer_ += other.sum_layer_;
  sum_layer2_ += other.sum_layer2_;
  sum_r_ += other.sum_r_;
  sum_r2_ += other.sum_r2_;
  radial_overflow_ += other.radial_overflow_;
  for (size_t k = 0; k < layer_threshold_hits_.size(); ++k) {
    for (int t = 0; t < 3; ++t) layer_threshold_hits_[k][t] += other.layer_threshold_hits_[k][t];
  }
  nhit_mean_.Merge(other.nhit_mean_);
  fired_mean_.Merge(other.fired_mean_);
  event_layer_mean_.Merge(other.event_layer_mean_);
  per_layer_mean_.Merge(other.per_layer_mean_);
  for (int o = 0; o < kNumHitObservables; ++o) {
    if (IsDistribution(static_cast<HitObservable>(o))) hist_[o].Merge(other.hist_[o]);
  }
}

int64_t HitObservables::hits_at_threshold(int t) const {
  if (t < 1 || t > 3) throw std::invalid_argument("threshold level must be 1, 2 or 3");
  return hist_[Index(HitObservable::kThresholds)].counts[t - 1];
}

double HitObservables::RelativeRmsNhit() const { return RmsNhit() / MeanNhit().value; }

Measured HitObservables::RmsNhitMeasured() const {
  const double n = static_cast<double>(events_);
  return {RmsNhit(), events_ >= 2 ? RmsNhit() / std::sqrt(2 * (n - 1)) : kNaN};
}

Measured HitObservables::RelativeRmsNhitMeasured() const {
  const Measured rms = RmsNhitMeasured(), mean = MeanNhit();
  const double rel = rms.value / mean.value;
  return {rel, rel * std::hypot(rms.error / rms.value, mean.error / mean.value)};
}

Measured HitObservables::ThresholdFraction(int t) const {
  const Fraction f = BinomialFraction(hits_at_threshold(t), hits_);
  return {f.value, f.error};
}

Measured HitObservables::MeanHitLayer() const {
  return MeanFromSums(static_cast<double>(sum_layer_), static_cast<double>(sum_layer2_), hits_);
}

Measured HitObservables::MeanHitRadius() const { return MeanFromSums(sum_r_, sum_r2_, hits_); }

namespace {

// Per-event rate of each bin: N_b / n_events with error √N_b / n_events.
std::vector<Measured> PerEvent(const std::vector<int64_t>& counts, int64_t events) {
  std::vector<Measured> out(counts.size());
  if (events == 0) return out;
  const double n = static_cast<double>(events);
  for (size_t b = 0; b < counts.size(); ++b) {
    const double c = static_cast<double>(counts[b]);
    out[b] = {c / n, std::sqrt(c) / n};
  }
  return out;
}

}  // namespace

std::vector<Measured> HitObservables::LayerProfile() const {
  return PerEvent(hist_[Index(HitObservable::kLayerProfile)].counts, events_);
}

std::vector<Measured> HitObservables::RadialProfile() const {
  return PerEvent(hist_[Index(HitObservable::kRadial)].counts, events_);
}

std::vector<Measured> HitObservables::ThresholdFractionByLayer(int t) const {
  if (t < 1 || t > 3) throw std::invalid_argument("threshold level must be 1, 2 or 3");
  std::vector<Measured> out;
  out.reserve(layer_threshold_hits_.size());
  for (const auto& layer : layer_threshold_hits_) {
    const Fraction f = BinomialFraction(layer[t - 1], layer[0] + layer[1] + layer[2]);
    out.push_back({f.value, f.error});
  }
  return out;
}

const BinnedCounts& HitObservables::Histogram(HitObservable o) const {
  if (!IsDistribution(o)) {
    throw std::invalid_argument(HitObservableName(o) + " is a profile, not a distribution");
  }
  return hist_[Index(o)];
}

HitObservableComparison CompareHitObservable(const HitObservables& sample,
                                             const HitObservables& reference, HitObservable o) {
  RequireCompatible(sample, reference, "CompareHitObservable");
  if (!IsDistribution(o)) {
    const int t = o == HitObservable::kThreshold2VsLayer ? 2 : 3;
    const std::vector<Measured> a = sample.ThresholdFractionByLayer(t);
    const std::vector<Measured> r = reference.ThresholdFractionByLayer(t);
    return {PointsChi2(a, r), kNaN};
  }
  return {ShapeChi2(sample.Histogram(o), reference.Histogram(o)),
          KolmogorovDistance(sample.Histogram(o), reference.Histogram(o))};
}

HitObservables ReadHitObservables(const std::string& path, const Geometry& geometry,
                                  const HitObservablesConfig& config,
                                  const HitReaderOptions& options, int64_t max_events,
                                  uint64_t* dropped_out_of_geometry, int64_t nhit_above) {
  HitObservables obs(geometry, config);
  const std::unique_ptr<HitReader> reader = OpenHitReader(path, geometry, options);
  Event event;
  while ((max_events == 0 || obs.events() < max_events) && reader->Next(&event)) {
    if (static_cast<int64_t>(event.hits.size()) > nhit_above) obs.Add(event);
  }
  if (dropped_out_of_geometry) *dropped_out_of_geometry = reader->dropped_out_of_geometry();
  return obs;
}

std::vector<HitSummaryRow> HitSummary(const std::vector<HitSample>& samples) {
  std::vector<HitSummaryRow> rows;
  if (samples.empty()) return rows;
  const HitObservables& ref = samples[0].observables;
  for (size_t s = 0; s < samples.size(); ++s) {
    const HitObservables& a = samples[s].observables;
    const auto add = [&](const char* name, Measured (*get)(const HitObservables&),
                         std::optional<HitObservable> dist) {
      HitSummaryRow row;
      row.sample = samples[s].name;
      row.observable = name;
      row.value = get(a);
      if (s > 0) {
        row.ratio = Ratio(row.value, get(ref));
        if (dist) {
          const HitObservableComparison c = CompareHitObservable(a, ref, *dist);
          row.chi2 = c.chi2;
          row.ks = c.ks;
        }
      }
      rows.push_back(row);
    };
    using O = HitObservable;
    using H = const HitObservables&;
    add("events", [](H h) { return Measured{static_cast<double>(h.events()), 0.0}; }, {});
    add("hits", [](H h) { return Measured{static_cast<double>(h.hits()), 0.0}; }, {});
    HitSummaryRow dropped;
    dropped.sample = samples[s].name;
    dropped.observable = "dropped_out_of_geometry";
    dropped.value = {static_cast<double>(samples[s].dropped_out_of_geometry), 0.0};
    rows.push_back(dropped);
    add("mean_nhit", [](H h) { return h.MeanNhit(); }, O::kNhit);
    add("rms_nhit", [](H h) { return h.RmsNhitMeasured(); }, {});
    add("rms_over_mean_nhit", [](H h) { return h.RelativeRmsNhitMeasured(); }, {});
    add("n1_fraction", [](H h) { return h.ThresholdFraction(1); }, O::kThresholds);
    add("n2_fraction", [](H h) { return h.ThresholdFraction(2); }, {});
    add("n3_fraction", [](H h) { return h.ThresholdFraction(3); }, {});
    add("mean_fired_layers", [](H h) { return h.MeanFiredLayers(); }, O::kFiredLayers);
    add("mean_hit_layer", [](H h) { return h.MeanHitLayer(); }, O::kLayerProfile);
    add("mean_event_mean_layer", [](H h) { return h.MeanEventMeanLayer(); }, O::kEventMeanLayer);
    add("mean_hit_radius_cm", [](H h) { return h.MeanHitRadius(); }, O::kRadial);
    add("mean_hits_per_fired_layer", [](H h) { return h.MeanHitsPerFiredLayer(); },
        O::kHitsPerFiredLayer);
    add("n2_fraction_vs_layer", [](H) { return Measured{}; }, O::kThreshold2VsLayer);
    add("n3_fraction_vs_layer", [](H) { return Measured{}; }, O::kThreshold3VsLayer);
  }
  return rows;
}

}  // namespace sdhcal::report
