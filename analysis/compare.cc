#include "analysis/compare.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

#include "fit/histogram.h"
#include "io/features_csv.h"
#include "io/input_error.h"

namespace sdhcal::report {
namespace {

// The settings of the axes with their flags, as the messages name them.
const char* const kLengthMax = "length_max_lambda (--compare_length_max)";
const char* const kLengthBin = "length_bin_lambda (--compare_length_bin)";
const char* const kAngleMax = "angle_max_deg";
const char* const kAngleBin = "angle_bin_deg (--compare_angle_bin_deg)";

std::string Trim(const std::string& s) {
  const size_t a = s.find_first_not_of(" \t");
  if (a == std::string::npos) return "";
  const size_t b = s.find_last_not_of(" \t");
  return s.substr(a, b - a + 1);
}

// The observables of one track, as the tracks CSV gives them (compact: all tracks of a
// file are held while its features are streamed).
struct TrackValues {
  int64_t run;
  uint64_t event;
  double length_lambda;
  double angle_deg;
};

}  // namespace

std::invalid_argument BadSampleItem(const std::string& item, const std::string& why,
                                    const std::string& expected) {
  return std::invalid_argument("--samples: bad item '" + item + "' (" + why + "; expected " +
                               expected + ")");
}

std::vector<LabelledItem> SplitSampleList(const std::string& text, const std::string& expected) {
  std::vector<LabelledItem> out;
  size_t start = 0;
  while (start <= text.size()) {
    size_t end = text.find(',', start);
    if (end == std::string::npos) end = text.size();
    const std::string item = Trim(text.substr(start, end - start));
    start = end + 1;
    if (item.empty()) continue;
    const size_t eq = item.find('=');
    if (eq == std::string::npos) throw BadSampleItem(item, "no '='", expected);
    LabelledItem in{item, Trim(item.substr(0, eq)), Trim(item.substr(eq + 1))};
    if (in.label.empty()) throw BadSampleItem(item, "empty label", expected);
    out.push_back(in);
  }
  if (out.empty()) throw std::invalid_argument("--samples lists no sample");
  return out;
}

std::vector<CompareInput> ParseCompareInputs(const std::string& text) {
  constexpr const char* kExpected = "LABEL=FEATURES.csv:TRACKS.csv";
  std::vector<CompareInput> out;
  for (const LabelledItem& it : SplitSampleList(text, kExpected)) {
    const size_t colon = it.value.find(':');
    if (colon == std::string::npos) {
      throw BadSampleItem(it.item, "no ':' between the two files", kExpected);
    }
    if (it.value.find(':', colon + 1) != std::string::npos) {
      throw BadSampleItem(it.item, "more than one ':'", kExpected);
    }
    CompareInput in{it.label, Trim(it.value.substr(0, colon)), Trim(it.value.substr(colon + 1))};
    if (in.features.empty() || in.tracks.empty()) {
      throw BadSampleItem(it.item, "empty file name", kExpected);
    }
    out.push_back(in);
  }
  return out;
}

const SampleEnergy* CompareResult::Find(size_t s, double energy_gev) const {
  if (s >= samples.size()) return nullptr;
  const auto it = samples[s].find(energy_gev);
  return it == samples[s].end() ? nullptr : &it->second;
}

SampleEnergy CompareAccumulator::NewCell(double energy_gev) const {
  SampleEnergy cell;
  cell.energy_gev = energy_gev;
  const int length_bins = fit::AxisBins(config_.length_max_lambda, config_.length_bin_lambda,
                                        kLengthMax, kLengthBin);
  const int angle_bins =
      fit::AxisBins(config_.angle_max_deg, config_.angle_bin_deg, kAngleMax, kAngleBin);
  // Track counts: integer n in the bin [n − ½, n + ½).
  cell.obs[0].hist = BinnedCounts(-0.5, config_.max_tracks + 0.5, config_.max_tracks + 1);
  cell.obs[1].hist = BinnedCounts(0, length_bins * config_.length_bin_lambda, length_bins);
  cell.obs[2].hist = BinnedCounts(0, angle_bins * config_.angle_bin_deg, angle_bins);
  return cell;
}

void CompareAccumulator::Add(const std::string& label, const EventFeatures& event,
                             std::span<const TrackRecord> tracks) {
  if (!config_.particle.empty() && event.particle != config_.particle) return;
  if (event.nhit <= config_.nhit_above) return;
  const auto it = std::find(result_.labels.begin(), result_.labels.end(), label);
  const size_t s = static_cast<size_t>(it - result_.labels.begin());
  if (it == result_.labels.end()) {
    result_.labels.push_back(label);
    result_.samples.emplace_back();
  }
  auto& by_energy = result_.samples[s];
  auto cell_it = by_energy.find(event.energy_gev);
  if (cell_it == by_energy.end()) {
    cell_it = by_energy.emplace(event.energy_gev, NewCell(event.energy_gev)).first;
  }
  SampleEnergy& cell = cell_it->second;
  ++cell.events;
  cell.tracks += static_cast<int64_t>(tracks.size());
  const double n = static_cast<double>(tracks.size());
  cell.obs[0].hist.Fill(n);
  cell.obs[0].mean.Add(n);
  for (const TrackRecord& t : tracks) {
    cell.obs[1].hist.Fill(t.length_lambda);
    cell.obs[1].mean.Add(t.length_lambda);
    cell.obs[2].hist.Fill(t.angle_deg);
    cell.obs[2].mean.Add(t.angle_deg);
  }
}

CompareResult CompareAccumulator::Result() const {
  CompareResult r = result_;
  std::set<double> energies;
  for (const auto& sample : r.samples) {
    for (const auto& [e, cell] : sample) energies.insert(e);
  }
  r.energies.assign(energies.begin(), energies.end());
  return r;
}

CompareResult ReadCompareSamples(const std::vector<CompareInput>& inputs,
                                 const CompareConfig& config) {
  // Every axis under the one rule of fit::AxisBins, checked before any file is read.
  if (config.max_tracks < 1 || config.max_tracks >= fit::kMaxHistogramBins) {
    throw std::invalid_argument("max_tracks (--compare_max_tracks) must be in 1 … " +
                                std::to_string(fit::kMaxHistogramBins - 1) + ", got " +
                                std::to_string(config.max_tracks));
  }
  fit::AxisBins(config.length_max_lambda, config.length_bin_lambda, kLengthMax, kLengthBin);
  fit::AxisBins(config.angle_max_deg, config.angle_bin_deg, kAngleMax, kAngleBin);
  CompareAccumulator acc(config);
  std::vector<TrackValues> values;
  std::vector<TrackRecord> event_tracks;
  for (const CompareInput& in : inputs) {
    values.clear();
    ReadTracks(in.tracks, [&](const TrackRecord& t) {
      values.push_back({t.run, t.event, t.length_lambda, t.angle_deg});
    });
    size_t cursor = 0;
    ReadFeatures(in.features, [&](const EventFeatures& f) {
      event_tracks.clear();
      while (cursor < values.size() && values[cursor].run == f.run &&
             values[cursor].event == f.event) {
        TrackRecord r;
        r.run = f.run;
        r.event = f.event;
        r.length_lambda = values[cursor].length_lambda;
        r.angle_deg = values[cursor].angle_deg;
        event_tracks.push_back(r);
        ++cursor;
      }
      if (static_cast<int>(event_tracks.size()) != f.ntracks) {
        throw InputError(in.tracks + ": run " + std::to_string(f.run) + " event " +
                         std::to_string(f.event) + " has " +
                         std::to_string(event_tracks.size()) + " tracks in file order, but " +
                         in.features + " says " + std::to_string(f.ntracks) +
                         " (the two files must come from the same sdhcal reco run)");
      }
      acc.Add(in.label, f, event_tracks);
    });
    if (cursor != values.size()) {
      throw InputError(in.tracks + ": " + std::to_string(values.size() - cursor) +
                       " track rows (from run " + std::to_string(values[cursor].run) +
                       " event " + std::to_string(values[cursor].event) +
                       ") match no event of " + in.features);
    }
  }
  return acc.Result();
}

DistributionSeries NormalisedWithRatio(const BinnedCounts& h, const BinnedCounts* reference) {
  if (reference && (reference->bins() != h.bins() || reference->lo != h.lo ||
                    reference->hi != h.hi)) {
    throw std::invalid_argument("NormalisedWithRatio: the two histograms have different bins");
  }
  DistributionSeries s;
  for (int b = 0; b < h.bins(); ++b) {
    s.lo.push_back(h.BinLo(b));
    s.hi.push_back(h.BinHi(b));
    s.counts.push_back(h.counts[b]);
    const Fraction f = BinomialFraction(h.counts[b], h.entries);
    const Measured m{f.value, f.error};
    s.fraction.push_back(m);
    if (reference && h.counts[b] > 0 && reference->counts[b] > 0) {
      const Fraction fr = BinomialFraction(reference->counts[b], reference->entries);
      s.ratio.push_back(Ratio(m, {fr.value, fr.error}));
    } else {
      s.ratio.push_back({});  // an empty bin has no binomial error: no ratio
    }
  }
  return s;
}

}  // namespace sdhcal::report
