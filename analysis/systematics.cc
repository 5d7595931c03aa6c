#include "analysis/systematics.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <stdexcept>

#include "core/event.h"
#include "core/parallel.h"

namespace sdhcal::report {
namespace {

std::string Num(double v) { return FormatDouble(v); }

void AddSelectionVariations(const SystematicsConfig& c, const calib::EventSelection& nominal,
                            bool fiducial_applied, const fit::TwoStepConfig& recipe,
                            std::vector<Variation>& out) {
  const auto add = [&](const std::string& source, const std::string& name, auto change) {
    Variation v{source, name, recipe, nominal, true, std::nullopt};
    change(v.selection);
    out.push_back(std::move(v));
  };
  for (int sign : {-1, +1}) {
    const int m = nominal.min_tracks + sign * c.min_tracks_step;
    if (c.min_tracks_step > 0 && m >= 0) {
      add("selection_min_tracks", "min_tracks " + std::to_string(m),
          [m](calib::EventSelection& s) { s.min_tracks = m; });
    }
  }
  if (nominal.max_track_hit_fraction < 1 && c.track_fraction_step > 0) {
    for (int sign : {-1, +1}) {
      const double f = std::min(1.0, nominal.max_track_hit_fraction + sign * c.track_fraction_step);
      add("selection_track_fraction", "max_track_fraction " + Num(f),
          [f](calib::EventSelection& s) { s.max_track_hit_fraction = f; });
    }
  }
  if (fiducial_applied && c.fiducial_step_cm > 0) {
    for (int sign : {+1, -1}) {  // tighter, then looser
      const double lo = nominal.fiducial_min_cm + sign * c.fiducial_step_cm;
      const double hi = nominal.fiducial_max_cm - sign * c.fiducial_step_cm;
      if (!(hi > lo)) continue;
      add("selection_fiducial", "fiducial " + Num(lo) + ".." + Num(hi) + " cm",
          [lo, hi](calib::EventSelection& s) {
            s.fiducial_min_cm = lo;
            s.fiducial_max_cm = hi;
          });
    }
  }
  if (nominal.max_shower_start >= 0 && c.shower_start_step > 0) {
    for (int sign : {-1, +1}) {
      const int l = nominal.max_shower_start + sign * c.shower_start_step;
      if (l < 0) continue;
      add("selection_shower_start", "max_shower_start " + std::to_string(l),
          [l](calib::EventSelection& s) { s.max_shower_start = l; });
    }
  }
}

}  // namespace

void SystematicsConfig::Validate() const {
  const auto require = [](bool ok, const std::string& what) {
    if (!ok) throw std::invalid_argument("systematics settings: " + what);
  };
  for (double f : bin_width_factors) {
    require(std::isfinite(f) && f >= 0.1 && f <= 10, "bin_width_factors must be in [0.1, 10]");
  }
  require(fixed_bins >= 0 && fixed_bins <= 1000, "fixed_bins must be in 0 … 1000");
  require(std::isfinite(window_step_sigmas) && window_step_sigmas >= 0,
          "window_step_sigmas must be >= 0");
  for (double q : first_fit_tails) {
    require(q > 0 && q < 0.25, "first_fit_tails must be in (0, 0.25)");
  }
  require(min_tracks_step >= 0 && min_tracks_step <= 100, "min_tracks_step must be in 0 … 100");
  require(std::isfinite(track_fraction_step) && track_fraction_step >= 0 &&
              track_fraction_step <= 1,
          "track_fraction_step must be in [0, 1]");
  require(std::isfinite(fiducial_step_cm) && fiducial_step_cm >= 0 && fiducial_step_cm <= 100,
          "fiducial_step_cm must be in [0, 100]");
  require(shower_start_step >= 0 && shower_start_step <= 1000,
          "shower_start_step must be in 0 … 1000");
  require(time_degree_step >= 0 && time_degree_step <= 6, "time_degree_step must be in 0 … 6");
  require(std::isfinite(time_range_trim) && time_range_trim >= 0 && time_range_trim < 0.5,
          "time_range_trim must be in [0, 0.5)");
}

std::vector<Variation> BuildVariations(const SystematicsConfig& c,
                                       const fit::TwoStepConfig& nominal,
                                       const calib::EventSelection& selection,
                                       bool fiducial_applied) {
  std::vector<Variation> out;
  const auto recipe = [&](const std::string& source, const std::string& name, auto change) {
    Variation v{source, name, nominal, selection, false, std::nullopt};
    change(v.two_step);
    out.push_back(std::move(v));
  };
  for (double f : c.bin_width_factors) {
    recipe("binning", "width x" + Num(f), [f](fit::TwoStepConfig& t) {
      t.binning.width_factor *= f;
      t.binning.max_bins = std::max(t.binning.max_bins, static_cast<int>(t.binning.max_bins / f));
    });
  }
  if (c.fixed_bins > 0) {
    const int n = c.fixed_bins;
    recipe("binning", std::to_string(n) + " fixed bins",
           [n](fit::TwoStepConfig& t) { t.binning.fixed_bins = n; });
  }
  if (c.window_step_sigmas > 0) {
    for (int sign : {-1, +1}) {
      const double w = nominal.window_sigmas + sign * c.window_step_sigmas;
      if (!(w > 0)) continue;
      recipe("fit_window", "window " + Num(w) + " sigma",
             [w](fit::TwoStepConfig& t) { t.window_sigmas = w; });
    }
  }
  for (double q : c.first_fit_tails) {
    recipe("first_fit_range", "first fit without " + Num(100 * q) + "% tails",
           [q](fit::TwoStepConfig& t) { t.first_fit_tail = q; });
  }
  AddSelectionVariations(c, selection, fiducial_applied, nominal, out);
  return out;
}

std::vector<Variation> BuildTimeCorrectionVariations(const SystematicsConfig& c,
                                                     const calib::TimeCorrectionConfig& nominal,
                                                     const fit::TwoStepConfig& recipe,
                                                     const calib::EventSelection& selection) {
  std::vector<Variation> out;
  const auto add = [&](const std::string& name, const calib::TimeCorrectionConfig& t) {
    Variation v{"time_correction", name, recipe, selection, true, t};
    out.push_back(std::move(v));
  };
  for (int sign : {-1, +1}) {
    const int d = nominal.degree + sign * c.time_degree_step;
    if (c.time_degree_step == 0 || d < 1 || d > 6) continue;
    calib::TimeCorrectionConfig t = nominal;
    t.degree = d;
    add("pol" + std::to_string(d), t);
  }
  const double span = nominal.fit_max_s - nominal.fit_min_s;
  if (c.time_range_trim > 0 && span > 0) {
    calib::TimeCorrectionConfig late = nominal, early = nominal;
    late.fit_min_s = nominal.fit_min_s + c.time_range_trim * span;
    early.fit_max_s = nominal.fit_max_s - 2 * c.time_range_trim * span;
    const auto range = [](double lo, double hi) {
      char text[64];
      std::snprintf(text, sizeof text, "fit %.2f..%.2f s", lo, hi);
      return std::string(text);
    };
    add(range(late.fit_min_s, late.fit_max_s), late);
    add(range(early.fit_min_s, early.fit_max_s), early);
  }
  return out;
}

PointQuantityArray CombineShifts(const std::vector<const VariationRow*>& rows) {
  std::map<std::string, PointQuantityArray> largest;
  for (const VariationRow* r : rows) {
    auto [it, fresh] = largest.try_emplace(r->source);
    if (fresh) it->second.fill(0.0);
    if (!r->ok) continue;
    for (int q = 0; q < kPointQuantities; ++q) {
      if (std::isfinite(r->shift[q])) it->second[q] = std::max(it->second[q], std::abs(r->shift[q]));
    }
  }
  PointQuantityArray total{};
  for (const auto& [source, shift] : largest) {
    for (int q = 0; q < kPointQuantities; ++q) total[q] += shift[q] * shift[q];
  }
  for (double& t : total) t = std::sqrt(t);
  return total;
}

void AddSystematics(const calib::FeatureTable& table, const calib::CalibrationConstants& standard,
                    const calib::CalibrationConstants& ht, const ReportConfig& config,
                    const EnergySamples& nominal, EnergyReport& report) {
  config.systematics.Validate();
  std::vector<Variation> variations = BuildVariations(
      config.systematics, config.two_step, standard.selection, report.fiducial_applied);
  if (config.time_correction) {
    if (!config.time_uncorrected) {
      throw std::invalid_argument("report: time_correction set without time_uncorrected rows");
    }
    for (Variation& v : BuildTimeCorrectionVariations(config.systematics, *config.time_correction,
                                                      config.two_step, standard.selection)) {
      variations.push_back(std::move(v));
    }
  }
  // Reselected samples: the same constants on the events that pass the moved cut.
  const calib::CalibrationConstants* both[] = {&standard, &ht};
  std::vector<EnergySamples> reselected(variations.size());
  for (size_t v = 0; v < variations.size(); ++v) {
    if (!variations[v].reselect) continue;
    if (variations[v].time_correction) {  // the rows as read, corrected with refitted curves
      calib::FeatureTable corrected = *config.time_uncorrected;
      calib::ApplyTimeCorrection(
          calib::FitTimeCorrection(corrected, *variations[v].time_correction), corrected);
      reselected[v] = GroupByBeamEnergy(
          ApplyConstants(corrected, both, variations[v].selection, config.evaluate));
      continue;
    }
    reselected[v] = GroupByBeamEnergy(
        ApplyConstants(table, both, variations[v].selection, config.evaluate));
  }
  const size_t n_points = report.points.size();
  std::vector<VariationRow> rows(variations.size() * n_points);
  ParallelFor(rows.size(), ResolveThreads(config.threads), [&](size_t task, int) {
    const size_t v = task / n_points, i = task % n_points;
    const Variation& var = variations[v];
    const EnergyPoint& base = report.points[i];
    VariationRow& row = rows[task];
    row.source = var.source;
    row.variation = var.name;
    row.energy_gev = base.energy_gev;
    const EnergySamples& samples = var.reselect ? reselected[v] : nominal;
    const auto it = samples.find(base.energy_gev);
    row.value.fill(std::nan(""));
    row.shift.fill(std::nan(""));
    if (it == samples.end()) return;
    const EnergyPoint p = FitEnergyPoint(base.energy_gev, it->second[0], it->second[1], var.two_step);
    row.events = p.events;
    row.ok = p.standard.ok && p.ht.ok && base.standard.ok && base.ht.ok;
    row.value = p.Values();
    const PointQuantityArray b = base.Values();
    for (int q = 0; q < kPointQuantities; ++q) row.shift[q] = row.value[q] - b[q];
  });
  for (size_t i = 0; i < n_points; ++i) {
    std::vector<const VariationRow*> at_energy;
    for (size_t v = 0; v < variations.size(); ++v) at_energy.push_back(&rows[v * n_points + i]);
    report.points[i].syst = CombineShifts(at_energy);
  }
  report.systematic_sources.clear();
  for (const Variation& v : variations) {
    if (std::find(report.systematic_sources.begin(), report.systematic_sources.end(), v.source) ==
        report.systematic_sources.end()) {
      report.systematic_sources.push_back(v.source);
    }
  }
  report.systematics = std::move(rows);
}

}  // namespace sdhcal::report
