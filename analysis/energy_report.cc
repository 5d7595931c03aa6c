#include "analysis/energy_report.h"

#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>

#include "analysis/systematics.h"
#include "calib/selection.h"
#include "core/config_check.h"
#include "core/event.h"
#include "core/random.h"
#include "core/parallel.h"

namespace sdhcal::report {
namespace {

double Relative(double a, double b) { return b != 0 ? (a - b) / b : 0.0; }

// Bootstrap errors of ΔE/E, ΔR/R and Δ(R/E)/(R/E): resample events (the pair e_std, e_ht
// together) and refit both methods.
void Bootstrap(std::span<const double> e_std, std::span<const double> e_ht,
               const ReportConfig& config, EnergyPoint& p) {
  const double energy = p.energy_gev;
  const size_t n = e_std.size();
  if (config.bootstrap <= 1 || n < 10) return;
  Rng rng = Rng::FromState(config.seed ^ (static_cast<uint64_t>(std::llround(energy * 1000)) *
                                           0x9E3779B97F4A7C15ull));
  std::vector<double> bs(n), bh(n);
  std::vector<double> replicas[3];
  for (int b = 0; b < config.bootstrap; ++b) {
    for (size_t i = 0; i < n; ++i) {
      const size_t k = rng.Below(n);
      bs[i] = e_std[k];
      bh[i] = e_ht[k];
    }
    const fit::TwoStepResult rs = fit::FitTwoStepGaussian(bs, config.two_step);
    const fit::TwoStepResult rh = fit::FitTwoStepGaussian(bh, config.two_step);
    if (!rs.ok || !rh.ok) continue;
    replicas[0].push_back(Relative(rh.mean, rs.mean));
    replicas[1].push_back(Relative(rh.sigma, rs.sigma));
    replicas[2].push_back(Relative(rh.relative, rs.relative));
  }
  const int used = static_cast<int>(replicas[0].size());
  p.bootstrap_used = used;
  if (used < 2) return;
  // Robust spread: half the 15.87 %–84.13 % quantile range (the σ of a Gaussian), so that a
  // rare replica whose fit lands on a side solution does not dominate.
  double err[3];
  for (int q = 0; q < 3; ++q) {
    err[q] = 0.5 * (fit::Quantile(replicas[q], 0.8413) - fit::Quantile(replicas[q], 0.1587));
  }
  p.delta_e_err = err[0];
  p.delta_r_err = err[1];
  p.delta_rres_err = err[2];
}

std::vector<fit::ResolutionPoint> CurvePoints(const std::vector<EnergyPoint>& points, bool ht,
                                              bool with_syst) {
  const int q = ht ? quantity::kRresHt : quantity::kRresStd;
  std::vector<fit::ResolutionPoint> out;
  for (const auto& p : points) {
    const fit::TwoStepResult& r = ht ? p.ht : p.standard;
    const double error = with_syst ? p.TotalErrors()[q] : r.relative_error;
    if (r.ok && error > 0) out.push_back({p.energy_gev, r.relative, error});
  }
  return out;
}

HtGainSignificance HtGain(const std::vector<EnergyPoint>& points) {
  HtGainSignificance g;
  double sw = 0, swx = 0;
  for (const auto& p : points) {
    const double err = p.TotalErrors()[quantity::kDeltaR];
    if (!std::isfinite(p.delta_r) || !(err > 0)) continue;
    g.energy_gev.push_back(p.energy_gev);
    g.delta_r.push_back(p.delta_r);
    g.total_error.push_back(err);
    g.significance.push_back(p.delta_r / err);
    if (std::abs(p.delta_r) > 2 * err) ++g.energies_beyond_2sigma;
    sw += 1 / (err * err);
    swx += p.delta_r / (err * err);
  }
  if (sw > 0) {
    g.mean = swx / sw;
    g.mean_error = 1 / std::sqrt(sw);
    g.mean_significance = g.mean / g.mean_error;
  }
  return g;
}

}  // namespace

EnergyPoint FitEnergyPoint(double energy, std::span<const double> e_std,
                           std::span<const double> e_ht, const fit::TwoStepConfig& two_step) {
  EnergyPoint p;
  p.energy_gev = energy;
  p.events = static_cast<int64_t>(e_std.size());
  p.standard = fit::FitTwoStepGaussian(e_std, two_step);
  p.ht = fit::FitTwoStepGaussian(e_ht, two_step);
  p.linearity_std = Relative(p.standard.mean, energy);
  p.linearity_std_err = p.standard.mean_error / energy;
  p.linearity_ht = Relative(p.ht.mean, energy);
  p.linearity_ht_err = p.ht.mean_error / energy;
  p.delta_e = Relative(p.ht.mean, p.standard.mean);
  p.delta_r = Relative(p.ht.sigma, p.standard.sigma);
  p.delta_rres = Relative(p.ht.relative, p.standard.relative);
  // A failed recipe (too few events, no convergence) leaves its derived numbers undefined:
  // NaN in the tables ("nan" in CSV, null in JSON), skipped by the figures and curve fits.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (!p.standard.ok) p.linearity_std = p.linearity_std_err = nan;
  if (!p.ht.ok) p.linearity_ht = p.linearity_ht_err = nan;
  if (!p.standard.ok || !p.ht.ok) {
    p.delta_e = p.delta_e_err = p.delta_r = p.delta_r_err = p.delta_rres = p.delta_rres_err = nan;
  }
  return p;
}

PointQuantityArray EnergyPoint::Values() const {
  return {standard.mean, standard.sigma, standard.relative, linearity_std,
          ht.mean,       ht.sigma,       ht.relative,       linearity_ht,
          delta_e,       delta_r,        delta_rres};
}

PointQuantityArray EnergyPoint::StatErrors() const {
  return {standard.mean_error, standard.sigma_error, standard.relative_error, linearity_std_err,
          ht.mean_error,       ht.sigma_error,       ht.relative_error,       linearity_ht_err,
          delta_e_err,         delta_r_err,          delta_rres_err};
}

PointQuantityArray EnergyPoint::TotalErrors() const {
  PointQuantityArray t = StatErrors();
  for (int q = 0; q < kPointQuantities; ++q) {
    if (std::isfinite(syst[q])) t[q] = std::hypot(t[q], syst[q]);
  }
  return t;
}

void ReportConfig::Validate() const {
  const RangeCheck r("report settings");
  r.AboveUpTo(two_step.window_sigmas, 0, 10, "two_step.window_sigmas (--fit_window_sigmas)");
  if (!(two_step.first_fit_tail >= 0 && two_step.first_fit_tail < 0.25)) {
    r.Fail("two_step.first_fit_tail must be in [0, 0.25), got " +
           FormatDouble(two_step.first_fit_tail));
  }
  r.Int(bootstrap, 0, 100000, "bootstrap (--bootstrap)");
  r.Closed(evolution_nhit_max, 0, 1e9, "evolution_nhit_max");
  systematics.Validate();
}

EnergyReport ComputeEnergyReport(const calib::FeatureTable& table,
                                 const calib::CalibrationConstants& standard,
                                 const calib::CalibrationConstants& ht,
                                 const ReportConfig& config) {
  config.Validate();
  if (standard.model != calib::EnergyModel::kStandard) {
    throw std::invalid_argument("the --standard constants are for the '" +
                                calib::ModelName(standard.model) + "' model");
  }
  if (ht.model != calib::EnergyModel::kHtWeighted) {
    throw std::invalid_argument("the --ht constants are for the '" +
                                calib::ModelName(ht.model) + "' model");
  }
  if (standard.train != ht.train) {
    throw std::invalid_argument("the two constants files were trained on different halves (" +
                                calib::SplitName(standard.train) + " vs " +
                                calib::SplitName(ht.train) + ")");
  }
  if (calib::SelectionToJson(standard.selection, false) !=
      calib::SelectionToJson(ht.selection, false)) {
    throw std::invalid_argument("the two constants files used different event selections");
  }
  const calib::CalibrationConstants* both[] = {&standard, &ht};
  const AppliedEnergies applied = ApplyConstants(table, both, standard.selection, config.evaluate);
  EnergyReport report;
  report.evaluation_half = applied.evaluated;
  report.fiducial_applied = applied.fiducial_applied;
  report.events_read = applied.events_read;
  report.events_selected = applied.events_selected;
  report.events_evaluated = static_cast<int64_t>(applied.rows.size());
  for (size_t i = 0; i < applied.rows.size(); ++i) {
    const AppliedEnergies::Row& r = applied.rows[i];
    report.energies.push_back(
        EventEnergy{r.run, r.event, r.energy_gev, applied.energies[0][i], applied.energies[1][i]});
  }
  const EnergySamples samples = GroupByBeamEnergy(applied);
  if (samples.empty()) {
    throw std::invalid_argument("no event of the features passes the selection in the " +
                                report.evaluation_half + " half");
  }
  std::vector<std::pair<double, const std::vector<std::vector<double>>*>> work;
  for (const auto& [e, s] : samples) work.emplace_back(e, &s);
  report.points.resize(work.size());
  ParallelFor(work.size(), ResolveThreads(config.threads), [&](size_t i, int) {
    const auto& s = *work[i].second;
    report.points[i] = FitEnergyPoint(work[i].first, s[0], s[1], config.two_step);
    if (report.points[i].standard.ok && report.points[i].ht.ok) {
      Bootstrap(s[0], s[1], config, report.points[i]);
    }
  });
  if (config.systematics.enabled) AddSystematics(table, standard, ht, config, samples, report);
  report.curve_std = fit::FitResolutionCurve(CurvePoints(report.points, false, true));
  report.curve_ht = fit::FitResolutionCurve(CurvePoints(report.points, true, true));
  report.curve_std_stat = fit::FitResolutionCurve(CurvePoints(report.points, false, false));
  report.curve_ht_stat = fit::FitResolutionCurve(CurvePoints(report.points, true, false));
  report.ht_gain = HtGain(report.points);
  return report;
}

}  // namespace sdhcal::report
