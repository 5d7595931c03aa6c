#include "calib/time_correction.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "calib/json_read.h"
#include "core/config_check.h"
#include "core/event.h"
#include "io/atomic_file.h"
#include "io/input_error.h"
#include "io/provenance_json.h"

namespace sdhcal::calib {
namespace {

using json_read::Json;

constexpr const char* kFormat = "sdhcal-time-correction";
constexpr int kVersion = 1;
constexpr size_t kMaxBytes = 64 << 20;  // a few kB per run

int CountOf(const EventFeatures& f, int threshold) {
  return threshold == 1 ? f.n1 : threshold == 2 ? f.n2 : f.n3;
}

// The slope of a straight line through `points` and its error (0, 0 when it cannot be fitted).
void Slope(const std::vector<fit::ProfilePoint>& points, double* slope, double* error) {
  const fit::PolynomialFit line = fit::FitPolynomial(points, 1);
  *slope = line.ok ? line.coefficients[1] : 0.0;
  *error = line.ok ? std::sqrt(std::max(0.0, line.covariance[3])) : 0.0;
}

Json CurveJson(const fit::PolynomialFit& f) {
  return {{"coefficients", f.coefficients},
          {"covariance", f.covariance},
          {"chi2", f.chi2},
          {"ndf", f.ndf}};
}

Json ProfileJson(const std::vector<fit::ProfilePoint>& points) {
  Json out = Json::array();
  for (const fit::ProfilePoint& p : points) {
    out.push_back({{"t_s", p.x}, {"mean", p.y}, {"error", p.error}, {"events", p.entries}});
  }
  return out;
}

}  // namespace

void TimeCorrectionConfig::Validate() const {
  const RangeCheck r("time-correction settings");
  r.Int(degree, 0, 6, "degree (--time_degree)");
  r.Int(bins, 2, 10000, "bins (--time_bins)");
  r.Closed(fit_min_s, 0, 1e4, "fit_min_s (--time_fit_range)");
  r.Closed(fit_max_s, 0, 1e4, "fit_max_s (--time_fit_range)");
  if (fit_max_s != 0 && !(fit_max_s > fit_min_s)) {
    r.Fail("fit_max_s (--time_fit_range) must be 0 (the run's last time) or above fit_min_s");
  }
}

std::string TimeCorrectionFormName(TimeCorrectionForm form) {
  return form == TimeCorrectionForm::kRatio ? "ratio" : "difference";
}

TimeCorrectionForm ParseTimeCorrectionForm(const std::string& name) {
  if (name == "difference") return TimeCorrectionForm::kDifference;
  if (name == "ratio") return TimeCorrectionForm::kRatio;
  throw std::invalid_argument("--time_form must be difference or ratio, got '" + name + "'");
}

double RunTimeCurves::Corrected(int threshold, double count, double t) const {
  const fit::PolynomialFit& f = curves[threshold - 1];
  if (form == TimeCorrectionForm::kDifference) return count + f.Eval(0.0) - f.Eval(t);
  const double at = f.Eval(t);
  return at > 0 ? count * f.Eval(0.0) / at : count;
}

const RunTimeCurves* TimeCorrection::Find(int64_t run, double energy_gev) const {
  for (const RunTimeCurves& r : runs) {
    if (r.run == run && r.energy_gev == energy_gev) return &r;
  }
  return nullptr;
}

size_t TimeInSpillColumn(const FeatureTable& table) {
  const auto& cols = table.extra_columns;
  const auto it = std::find(cols.begin(), cols.end(), "time_in_spill_s");
  if (it == cols.end()) {
    throw InputError((table.files.empty() ? std::string("features") : table.files.front()) +
                     ": no time_in_spill_s column (reco writes it for hits with event times; "
                     "docs/FORMAT.md, \"Event time\")");
  }
  return static_cast<size_t>(it - cols.begin());
}

TimeCorrection FitTimeCorrection(const FeatureTable& table, const TimeCorrectionConfig& config) {
  config.Validate();
  const size_t column = TimeInSpillColumn(table);
  TimeCorrection out;
  out.config = config;
  out.measured_on = table.files;
  // The rows of each run, in order of first appearance.
  std::vector<std::vector<size_t>> members;
  for (size_t i = 0; i < table.rows.size(); ++i) {
    const EventFeatures& f = table.rows[i];
    size_t r = 0;
    while (r < out.runs.size() &&
           !(out.runs[r].run == f.run && out.runs[r].energy_gev == f.energy_gev)) {
      ++r;
    }
    if (r == out.runs.size()) {
      RunTimeCurves c;
      c.run = f.run;
      c.energy_gev = f.energy_gev;
      c.particle = f.particle;
      c.form = config.form;
      out.runs.push_back(c);
      members.emplace_back();
    }
    members[r].push_back(i);
  }
  for (size_t r = 0; r < out.runs.size(); ++r) {
    RunTimeCurves& c = out.runs[r];
    const std::vector<size_t>& rows = members[r];
    c.events = static_cast<int64_t>(rows.size());
    std::vector<double> t(rows.size()), n(rows.size());
    double last = 0;
    for (size_t e = 0; e < rows.size(); ++e) {
      t[e] = table.rows[rows[e]].extra[column];
      last = std::max(last, t[e]);
    }
    c.fit_min_s = config.fit_min_s;
    c.fit_max_s = config.fit_max_s > 0 ? config.fit_max_s : last;
    const std::string name = "run " + std::to_string(c.run) + " at " +
                             FormatDouble(c.energy_gev) + " GeV";
    if (!(c.fit_max_s > c.fit_min_s)) {
      throw InputError(table.files.front() + ": " + name + ": no time in spill above " +
                       FormatDouble(c.fit_min_s) + " s to fit");
    }
    for (int threshold = 1; threshold <= 3; ++threshold) {
      for (size_t e = 0; e < rows.size(); ++e) n[e] = CountOf(table.rows[rows[e]], threshold);
      c.curves[threshold - 1] = fit::FitPolynomial(
          fit::Profile(t, n, config.bins, c.fit_min_s, c.fit_max_s), config.degree);
      if (!c.curves[threshold - 1].ok) {
        throw InputError(table.files.front() + ": " + name + ": the N" +
                         std::to_string(threshold) + " profile has too few filled bins for a "
                         "degree-" + std::to_string(config.degree) + " polynomial");
      }
    }
    std::vector<double> corrected(rows.size());
    for (size_t e = 0; e < rows.size(); ++e) {
      const EventFeatures& f = table.rows[rows[e]];
      n[e] = f.nhit;
      corrected[e] = c.Corrected(1, f.n1, t[e]) + c.Corrected(2, f.n2, t[e]) +
                     c.Corrected(3, f.n3, t[e]);
    }
    c.nhit_before = fit::Profile(t, n, config.bins, c.fit_min_s, c.fit_max_s);
    c.nhit_after = fit::Profile(t, corrected, config.bins, c.fit_min_s, c.fit_max_s);
    Slope(c.nhit_before, &c.slope_before, &c.slope_before_error);
    Slope(c.nhit_after, &c.slope_after, &c.slope_after_error);
    const fit::PolynomialFit flat = fit::FitPolynomial(c.nhit_after, 0);
    c.flat_chi2 = flat.chi2;
    c.flat_ndf = flat.ndf;
  }
  return out;
}

void ApplyTimeCorrection(const TimeCorrection& correction, FeatureTable& table) {
  const size_t column = TimeInSpillColumn(table);
  for (EventFeatures& f : table.rows) {
    const RunTimeCurves* c = correction.Find(f.run, f.energy_gev);
    if (!c) {
      throw InputError((table.files.empty() ? std::string("features") : table.files.front()) +
                       ": run " + std::to_string(f.run) + " at " + FormatDouble(f.energy_gev) +
                       " GeV has no time-correction curves (fit them with sdhcal timecorrect "
                       "on this run's features)");
    }
    const double t = f.extra[column];
    if (!std::isfinite(t)) {
      throw InputError((table.files.empty() ? std::string("features") : table.files.front()) +
                       ": run " + std::to_string(f.run) + " event " + std::to_string(f.event) +
                       ": time_in_spill_s is not a finite number");
    }
    const auto corrected = [&](int count, int threshold, int floor) {
      const double v = std::round(c->Corrected(threshold, count, t));
      return static_cast<int>(std::max<double>(floor, v));
    };
    f.n1 = corrected(f.n1, 1, f.nht1);
    f.n2 = corrected(f.n2, 2, f.nht2);
    f.n3 = corrected(f.n3, 3, f.nht3);
    f.nhit = f.n1 + f.n2 + f.n3;
  }
}

std::string TimeCorrectionToJsonText(const TimeCorrection& tc) {
  Json j;
  j["format"] = kFormat;
  j["version"] = kVersion;
  j["recipe"] =
      "per run: profile N1, N2, N3 against time_in_spill_s, fit a polynomial f_t, correct "
      "N_t -> N_t + f_t(0) - f_t(t) (form difference) or N_t * f_t(0) / f_t(t) (form ratio), "
      "rounded; coefficients in hits per s^k";
  j["form"] = TimeCorrectionFormName(tc.config.form);
  j["degree"] = tc.config.degree;
  j["bins"] = tc.config.bins;
  j["fit_range_s"] = {tc.config.fit_min_s, tc.config.fit_max_s};
  j["measured_on"] = tc.measured_on;
  Json runs = Json::array();
  for (const RunTimeCurves& r : tc.runs) {
    runs.push_back({{"run", r.run},
                    {"energy_gev", r.energy_gev},
                    {"particle", r.particle},
                    {"events", r.events},
                    {"fit_range_s", {r.fit_min_s, r.fit_max_s}},
                    {"n1", CurveJson(r.curves[0])},
                    {"n2", CurveJson(r.curves[1])},
                    {"n3", CurveJson(r.curves[2])},
                    {"closure",
                     {{"nhit_slope_before_per_s", r.slope_before},
                      {"nhit_slope_before_error", r.slope_before_error},
                      {"nhit_slope_after_per_s", r.slope_after},
                      {"nhit_slope_after_error", r.slope_after_error},
                      {"flat_chi2", r.flat_chi2},
                      {"flat_ndf", r.flat_ndf}}},
                    {"nhit_profile_before", ProfileJson(r.nhit_before)},
                    {"nhit_profile_after", ProfileJson(r.nhit_after)}});
  }
  j["runs"] = runs;
  AddProvenanceJson(j);
  return j.dump(2) + "\n";
}

void WriteTimeCorrectionJson(const std::string& path, const TimeCorrection& tc) {
  WriteFileAtomically(path, TimeCorrectionToJsonText(tc));
}

TimeCorrection ReadTimeCorrectionJson(const std::string& path) {
  using json_read::Fail;
  using json_read::Field;
  using json_read::Integer;
  using json_read::Number;
  const Json j = json_read::ParseJsonText(json_read::ReadJsonFile(path, "time-correction", kMaxBytes),
                                          path);
  if (json_read::Text(j, "", "format", path) != kFormat) {
    Fail(path, "/format", std::string("expected \"") + kFormat + "\"");
  }
  if (Integer(j, "", "version", path) != kVersion) {
    Fail(path, "/version", "unsupported version (expected " + std::to_string(kVersion) + ")");
  }
  TimeCorrection tc;
  try {
    tc.config.form = ParseTimeCorrectionForm(json_read::Text(j, "", "form", path));
  } catch (const std::invalid_argument&) {
    Fail(path, "/form", "must be \"difference\" or \"ratio\"");
  }
  tc.config.degree = static_cast<int>(Integer(j, "", "degree", path));
  tc.config.bins = static_cast<int>(Integer(j, "", "bins", path));
  const auto range = [&](const Json& parent, const std::string& pointer, double* lo, double* hi) {
    const Json& v = Field(parent, pointer, "fit_range_s", path);
    if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number()) {
      Fail(path, pointer + "/fit_range_s", "expected [min, max] in s");
    }
    *lo = v[0].get<double>();
    *hi = v[1].get<double>();
  };
  range(j, "", &tc.config.fit_min_s, &tc.config.fit_max_s);
  try {
    tc.config.Validate();
  } catch (const std::invalid_argument& e) {
    Fail(path, "/", e.what());
  }
  const Json& measured = Field(j, "", "measured_on", path);
  if (!measured.is_array()) Fail(path, "/measured_on", "expected an array of file names");
  for (const Json& m : measured) {
    if (!m.is_string()) Fail(path, "/measured_on", "expected an array of file names");
    tc.measured_on.push_back(m.get<std::string>());
  }
  const Json& runs = Field(j, "", "runs", path);
  if (!runs.is_array()) Fail(path, "/runs", "expected an array");
  for (size_t r = 0; r < runs.size(); ++r) {
    const std::string at = "/runs/" + std::to_string(r);
    const Json& o = runs[r];
    RunTimeCurves c;
    c.form = tc.config.form;
    c.run = Integer(o, at, "run", path);
    c.energy_gev = Number(o, at, "energy_gev", path);
    c.particle = json_read::Text(o, at, "particle", path);
    c.events = Integer(o, at, "events", path);
    range(o, at, &c.fit_min_s, &c.fit_max_s);
    const char* names[3] = {"n1", "n2", "n3"};
    for (int t = 0; t < 3; ++t) {
      const std::string cp = at + "/" + names[t];
      const Json& coefficients = Field(Field(o, at, names[t], path), cp, "coefficients", path);
      if (!coefficients.is_array() ||
          coefficients.size() != static_cast<size_t>(tc.config.degree) + 1) {
        Fail(path, cp + "/coefficients",
             "expected " + std::to_string(tc.config.degree + 1) + " numbers (degree " +
                 std::to_string(tc.config.degree) + ")");
      }
      fit::PolynomialFit& f = c.curves[t];
      for (const Json& v : coefficients) {
        if (!v.is_number() || !std::isfinite(v.get<double>()) ||
            std::fabs(v.get<double>()) > json_read::kMaxMagnitude) {
          Fail(path, cp + "/coefficients", "expected finite numbers within ±1e30");
        }
        f.coefficients.push_back(v.get<double>());
      }
      f.ok = true;
    }
    if (tc.Find(c.run, c.energy_gev)) {
      Fail(path, at, "run " + std::to_string(c.run) + " at " + FormatDouble(c.energy_gev) +
                         " GeV appears twice");
    }
    tc.runs.push_back(std::move(c));
  }
  return tc;
}

}  // namespace sdhcal::calib
