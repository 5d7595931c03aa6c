#include "analysis/separation.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <utility>

namespace sdhcal::report {

int64_t TrackCountSample::AtLeast(int n) const {
  int64_t k = 0;
  for (size_t c = static_cast<size_t>(std::max(n, 0)); c < counts.size(); ++c) k += counts[c];
  return k;
}

Measured TrackCountSample::MeanTracks() const {
  // Sums over count values (integers: exact and independent of the event order).
  double sum = 0, sum2 = 0;
  for (size_t c = 0; c < counts.size(); ++c) {
    sum += static_cast<double>(c) * counts[c];
    sum2 += static_cast<double>(c) * c * counts[c];
  }
  if (events == 0) return {};
  const double n = static_cast<double>(events);
  const double mean = sum / n;
  if (events < 2) return {mean, kNaN};
  const double var = std::max(0.0, (sum2 - n * mean * mean) / (n - 1));
  return {mean, std::sqrt(var / n)};
}

const TrackCountSample* SeparationResult::Find(const std::string& particle,
                                               double energy_gev) const {
  for (const TrackCountSample& s : samples) {
    if (s.particle == particle && s.energy_gev == energy_gev) return &s;
  }
  return nullptr;
}

Fraction FractionWithTracks(const TrackCountSample& sample, int n) {
  return BinomialFraction(sample.AtLeast(n), sample.events);
}

namespace {

std::vector<SeparationPoint> Evaluate(const SeparationResult& r, const SeparationConfig& config,
                                      int min_tracks) {
  std::vector<SeparationPoint> points;
  for (const TrackCountSample& e : r.samples) {
    if (e.particle != config.electron) continue;
    const TrackCountSample* h = r.Find(config.hadron, e.energy_gev);
    if (!h) continue;
    SeparationPoint p;
    p.energy_gev = e.energy_gev;
    p.electron_rejection = BinomialFraction(e.events - e.AtLeast(min_tracks), e.events);
    p.hadron_efficiency = FractionWithTracks(*h, min_tracks);
    points.push_back(p);
  }
  std::sort(points.begin(), points.end(),
            [](const SeparationPoint& a, const SeparationPoint& b) {
              return a.energy_gev < b.energy_gev;
            });
  return points;
}

}  // namespace

std::string SeparationRowProblem(const EventFeatures& f) {
  if (f.ntracks >= 0 && f.ntracks <= kMaxSeparationTracks) return "";
  return "event " + std::to_string(f.event) + " of run " + std::to_string(f.run) + " has " +
         std::to_string(f.ntracks) + " HT tracks, outside 0 … " +
         std::to_string(kMaxSeparationTracks) + " (a corrupt features row?)";
}

SeparationResult ComputeSeparation(const std::vector<EventFeatures>& features,
                                   const SeparationConfig& config) {
  if (config.min_tracks < 1) {
    throw std::invalid_argument("separation: min_tracks must be >= 1, got " +
                                std::to_string(config.min_tracks));
  }
  std::map<std::pair<std::string, double>, TrackCountSample> by_key;
  for (const EventFeatures& f : features) {
    const std::string problem = SeparationRowProblem(f);
    if (!problem.empty()) throw std::invalid_argument("separation: " + problem);
    TrackCountSample& s = by_key[{f.particle, f.energy_gev}];
    s.particle = f.particle;
    s.energy_gev = f.energy_gev;
    ++s.events;
    if (s.counts.size() <= static_cast<size_t>(f.ntracks)) s.counts.resize(f.ntracks + 1, 0);
    ++s.counts[f.ntracks];
  }
  SeparationResult r;
  r.min_tracks = config.min_tracks;
  for (auto& [key, sample] : by_key) r.samples.push_back(std::move(sample));
  r.points = Evaluate(r, config, config.min_tracks);
  for (int n = 1; n <= config.scan_max_tracks; ++n) r.scan.push_back(Evaluate(r, config, n));
  return r;
}

const SeparationReference* PaperReference(const SeparationConfig& config, int min_tracks,
                                          double energy_gev) {
  if (min_tracks != 1) return nullptr;
  for (const SeparationReference& r : config.paper) {
    if (r.energy_gev == energy_gev) return &r;
  }
  return nullptr;
}

}  // namespace sdhcal::report
