#include "analysis/separation_roc.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <stdexcept>
#include <utility>

namespace sdhcal::report {
namespace {

// An event without a shower start (a pion crossing as a MIP) is as hadron-like as the
// deepest start: it counts as one layer past the calorimeter's 48.
constexpr double kNoShowerStart = 48;
constexpr int kLastShowerStartCut = 48;

using Events = std::vector<const EventFeatures*>;

std::string CutText(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

// `fraction_cuts` quantiles of the variable over the pooled events, distinct, ascending.
std::vector<double> QuantileCuts(const Events& pooled, RocVariable v, int n) {
  std::vector<double> values;
  values.reserve(pooled.size());
  for (const EventFeatures* f : pooled) values.push_back(RocVariableValue(v, *f));
  std::sort(values.begin(), values.end());
  std::vector<double> cuts;
  if (values.empty()) return cuts;
  for (int i = 0; i < n; ++i) {
    const size_t at = std::min(values.size() - 1,
                               static_cast<size_t>((i + 0.5) * values.size() / n));
    if (cuts.empty() || values[at] != cuts.back()) cuts.push_back(values[at]);
  }
  return cuts;
}

RocSelection Make(const std::string& family, int k, std::vector<RocCondition> c) {
  RocSelection s;
  s.family = family;
  s.min_tracks = k;
  s.conditions = std::move(c);
  return s;
}

// Events per (particle, energy), in input order.
std::map<std::pair<std::string, double>, Events> Split(const std::vector<EventFeatures>& all) {
  std::map<std::pair<std::string, double>, Events> by;
  for (const EventFeatures& f : all) by[{f.particle, f.energy_gev}].push_back(&f);
  return by;
}

}  // namespace

std::string RocVariableName(RocVariable v) {
  return v == RocVariable::kShowerStart ? "shower_start" : "n3_fraction";
}

double RocVariableValue(RocVariable v, const EventFeatures& f) {
  if (v == RocVariable::kShowerStart) {
    return f.shower_start < 0 ? kNoShowerStart : static_cast<double>(f.shower_start);
  }
  return f.nhit > 0 ? static_cast<double>(f.n3) / f.nhit : 0.0;
}

bool RocCondition::Passes(const EventFeatures& f) const {
  const double x = RocVariableValue(variable, f);
  return variable == RocVariable::kShowerStart ? x >= cut : x <= cut;
}

bool RocSelection::Tags(const EventFeatures& f) const {
  if (min_tracks >= 1 && f.ntracks >= min_tracks) return true;
  for (const RocCondition& c : conditions) {
    if (c.Passes(f)) return true;
  }
  return false;
}

std::string RocSelection::Describe() const {
  std::string s;
  if (min_tracks >= 1) s = "ntracks>=" + std::to_string(min_tracks);
  for (const RocCondition& c : conditions) {
    if (!s.empty()) s += " | ";
    s += RocVariableName(c.variable) +
         (c.variable == RocVariable::kShowerStart ? ">=" : "<=") + CutText(c.cut);
  }
  return s.empty() ? "none" : s;
}

void RocConfig::Validate() const {
  if (max_tracks < 1 || max_tracks > kMaxSeparationTracks) {
    throw std::invalid_argument("roc: max_tracks must be in 1 … " +
                                std::to_string(kMaxSeparationTracks) + ", got " +
                                std::to_string(max_tracks));
  }
  if (fraction_cuts < 2 || fraction_cuts > 1000) {
    throw std::invalid_argument("roc: fraction_cuts must be in 2 … 1000, got " +
                                std::to_string(fraction_cuts));
  }
  for (double t : rejection_targets) {
    if (!(t > 0 && t < 1)) {
      throw std::invalid_argument("roc: a rejection target must be in (0, 1), got " +
                                  CutText(t));
    }
  }
}

std::vector<RocSelection> RocSelections(const Events& pooled, const RocConfig& config) {
  std::vector<RocCondition> starts, fractions;
  for (int c = 1; c <= kLastShowerStartCut; ++c) {
    starts.push_back({RocVariable::kShowerStart, static_cast<double>(c)});
  }
  for (double c : QuantileCuts(pooled, RocVariable::kThreshold3Fraction, config.fraction_cuts)) {
    fractions.push_back({RocVariable::kThreshold3Fraction, c});
  }
  std::vector<RocSelection> out;
  for (int k = 1; k <= config.max_tracks; ++k) out.push_back(Make("tracks", k, {}));
  for (const RocCondition& c : starts) out.push_back(Make("shower_start", 0, {c}));
  for (const RocCondition& c : fractions) out.push_back(Make("n3_fraction", 0, {c}));
  for (int k = 1; k <= config.max_tracks; ++k) {
    for (const RocCondition& c : starts) out.push_back(Make("tracks|shower_start", k, {c}));
    for (const RocCondition& c : fractions) out.push_back(Make("tracks|n3_fraction", k, {c}));
  }
  // The three-way OR only with k = 1: a second track adds little once the other two tag the
  // trackless pions, and the pair scan is already |starts| × |fractions|.
  for (const RocCondition& s : starts) {
    for (const RocCondition& f : fractions) {
      out.push_back(Make("tracks|shower_start|n3_fraction", 1, {s, f}));
    }
  }
  return out;
}

RocPoint EvaluateRocSelection(const RocSelection& selection, const Events& electrons,
                              const Events& hadrons) {
  int64_t e_tagged = 0, h_tagged = 0;
  for (const EventFeatures* f : electrons) e_tagged += selection.Tags(*f);
  for (const EventFeatures* f : hadrons) h_tagged += selection.Tags(*f);
  RocPoint p;
  p.selection = selection;
  const int64_t ne = static_cast<int64_t>(electrons.size());
  p.electron_rejection = BinomialFraction(ne - e_tagged, ne);
  p.hadron_efficiency = BinomialFraction(h_tagged, static_cast<int64_t>(hadrons.size()));
  return p;
}

const RocPoint* BestRocPoint(const std::vector<RocPoint>& points, double rejection_target) {
  const RocPoint* best = nullptr;
  for (const RocPoint& p : points) {
    if (!(p.electron_rejection.value >= rejection_target)) continue;
    if (!best) {
      best = &p;
      continue;
    }
    const double de = p.hadron_efficiency.value - best->hadron_efficiency.value;
    const double dr = p.electron_rejection.value - best->electron_rejection.value;
    const size_t np = p.selection.conditions.size(), nb = best->selection.conditions.size();
    if (de > 0 || (de == 0 && (dr > 0 || (dr == 0 && np < nb)))) best = &p;
  }
  return best;
}

RocResult ComputeRoc(const std::vector<EventFeatures>& measured,
                     const std::vector<EventFeatures>& tuning,
                     const SeparationConfig& separation, const RocConfig& config) {
  config.Validate();
  RocResult r;
  r.independent_tuning = !tuning.empty();
  const auto m = Split(measured);
  const auto t = Split(tuning);
  const auto& choose_on = r.independent_tuning ? t : m;
  for (const auto& [key, electrons] : m) {
    if (key.first != separation.electron) continue;
    const auto h = m.find({separation.hadron, key.second});
    if (h == m.end()) continue;
    const Events& hadrons = h->second;
    RocEnergy e;
    e.energy_gev = key.second;
    e.electrons = static_cast<int64_t>(electrons.size());
    e.hadrons = static_cast<int64_t>(hadrons.size());
    Events pooled = electrons;
    pooled.insert(pooled.end(), hadrons.begin(), hadrons.end());
    for (const RocSelection& s : RocSelections(pooled, config)) {
      e.points.push_back(EvaluateRocSelection(s, electrons, hadrons));
    }
    // The choice: on the tuning sample's own scan at this energy (its own quantile cuts).
    const auto ce = choose_on.find({separation.electron, key.second});
    const auto ch = choose_on.find({separation.hadron, key.second});
    std::vector<RocPoint> tuning_points;
    if (r.independent_tuning && ce != choose_on.end() && ch != choose_on.end()) {
      Events tpooled = ce->second;
      tpooled.insert(tpooled.end(), ch->second.begin(), ch->second.end());
      for (const RocSelection& s : RocSelections(tpooled, config)) {
        tuning_points.push_back(EvaluateRocSelection(s, ce->second, ch->second));
      }
    }
    for (double target : config.rejection_targets) {
      RocBest b;
      b.energy_gev = e.energy_gev;
      b.rejection_target = target;
      const std::vector<RocPoint>& scan = r.independent_tuning ? tuning_points : e.points;
      if (const RocPoint* p = BestRocPoint(scan, target)) {
        b.found = true;
        b.chosen = *p;
        b.measured = r.independent_tuning
                         ? EvaluateRocSelection(p->selection, electrons, hadrons)
                         : *p;
      }
      r.best.push_back(b);
    }
    r.energies.push_back(std::move(e));
  }
  return r;
}

}  // namespace sdhcal::report
