#include "calib/constants.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "io/atomic_file.h"
#include "io/input_error.h"
#include "io/output_transaction.h"
#include "io/provenance_json.h"
#include "calib/json_read.h"

namespace sdhcal::calib {

using Json = nlohmann::ordered_json;

double CalibrationConstants::Value(const std::string& name) const {
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end()) throw std::out_of_range("no parameter '" + name + "'");
  return values[it - names.begin()];
}

namespace {

constexpr const char* kFormat = "sdhcal-calibration";
constexpr int kVersion = 1;
constexpr size_t kMaxConstantsBytes = 16 << 20;  // a constants file is a few kB

using json_read::kMaxMagnitude;
using json_read::kTooLarge;
using json_read::Fail;
using json_read::Field;
using json_read::Integer;
using json_read::Number;
using json_read::Text;

}  // namespace

std::string ConstantsToJsonText(const CalibrationConstants& c) {
  Json j;
  j["format"] = kFormat;
  j["version"] = kVersion;
  j["model"] = ModelName(c.model);
  j["formula"] = ModelFormula(c.model);
  j["n_scale"] = c.n_scale;
  j["units"] = "parameters in GeV per hit; chi2 in GeV";
  Json params = Json::object();
  for (size_t k = 0; k < c.names.size(); ++k) {
    params[c.names[k]] = {{"value", c.values[k]}, {"error", c.errors[k]}};
  }
  j["parameters"] = params;
  Json cov = Json::array();
  const size_t n = c.names.size();
  for (size_t r = 0; r < n; ++r) {
    Json row = Json::array();
    for (size_t col = 0; col < n; ++col) row.push_back(c.covariance[r * n + col]);
    cov.push_back(row);
  }
  j["covariance"] = cov;
  j["covariance_scaled_by_chi2_ndf"] = c.covariance_scaled;
  j["chi2"] = c.chi2;
  j["ndf"] = c.ndf;
  j["chi2_ndf"] = c.ndf > 0 ? c.chi2 / c.ndf : 0.0;
  j["events"] = {
      {"read", c.events_read}, {"selected", c.events_selected}, {"training", c.events_training}};
  j["training"] = SplitName(c.train);
  j["selection"] = SelectionToJson(c.selection, c.fiducial_applied);
  j["energies_gev"] = c.energies_gev;
  j["fit"] = {{"objective", ObjectiveName(c.objective)},
              {"loss", LossName(c.loss)},
              {"loss_scale", c.loss_scale},
              {"solver", c.solver},
              {"termination", c.termination},
              {"iterations", c.iterations}};
  if (c.objective == FitObjective::kInverseResponse) {
    const InverseResponseRecord& r = c.inverse_response;
    j["fit"]["inverse_response"] = {{"regulariser_weight", r.regulariser_weight},
                                    {"iterations", r.iterations},
                                    {"converged", r.converged},
                                    {"max_peak_deviation", r.max_peak_deviation}};
  }
  if (c.linearity.enabled()) {
    const LinearityCorrection& l = c.linearity;
    Json points = Json::array();
    for (const LinearityPoint& p : l.points) {
      points.push_back({{"energy_gev", p.energy_gev},
                        {"peak_gev", p.peak_gev},
                        {"peak_error_gev", p.peak_error_gev},
                        {"events", p.events}});
    }
    j["linearity_correction"] = {
        {"formula", "E = E_model * k(x), x = ln(E_model / e_ref_gev); k(x) = sum_i "
                    "coefficients[i] * x^i inside x_range; outside it k follows its tangent at "
                    "the nearer end for at most 0.5 in x, then stays constant"},
        {"degree", l.degree},
        {"e_ref_gev", l.e_ref_gev},
        {"x_range", {l.x_min, l.x_max}},
        {"coefficients", l.coefficients},
        {"training_peaks", points}};
  } else {
    j["linearity_correction"] = nullptr;
  }
  AddProvenanceJson(j);
  return j.dump(2) + "\n";
}

void WriteConstantsJson(const std::string& path, const CalibrationConstants& c) {
  WriteFileAtomically(path, ConstantsToJsonText(c));
}
namespace {

// format, version, model, n_scale and the parameter names.
void ReadModel(const Json& j, const std::string& path, CalibrationConstants* out) {
  CalibrationConstants& c = *out;
  if (Text(j, "", "format", path) != kFormat) {
    Fail(path, "/format", std::string("expected \"") + kFormat + "\"");
  }
  if (Integer(j, "", "version", path) != kVersion) {
    Fail(path, "/version", "unsupported version (expected " + std::to_string(kVersion) + ")");
  }
  try {
    c.model = ParseModelName(Text(j, "", "model", path));
  } catch (const std::invalid_argument& e) {
    Fail(path, "/model", e.what());
  }
  c.n_scale = Number(j, "", "n_scale", path);
  if (!(c.n_scale > 0)) Fail(path, "/n_scale", "must be > 0");
  c.names = ParameterNames(c.model);
}

// The parameter values, their errors and the covariance matrix.
void ReadParameters(const Json& j, const std::string& path, CalibrationConstants* out) {
  CalibrationConstants& c = *out;
  const size_t n = c.names.size();
  const Json& params = Field(j, "", "parameters", path);
  if (!params.is_object()) Fail(path, "/parameters", "expected an object");
  for (auto it = params.begin(); it != params.end(); ++it) {
    bool known = false;
    for (const auto& name : c.names) known |= name == it.key();
    if (!known) Fail(path, "/parameters/" + it.key(), "unknown parameter for this model");
  }
  for (const auto& name : c.names) {
    const std::string ptr = "/parameters/" + name;
    const Json& p = Field(params, "/parameters", name.c_str(), path);
    c.values.push_back(Number(p, ptr, "value", path));
    c.errors.push_back(Number(p, ptr, "error", path));
    if (c.errors.back() < 0) Fail(path, ptr + "/error", "must be >= 0");
  }
  const Json& cov = Field(j, "", "covariance", path);
  if (!cov.is_array() || cov.size() != n) {
    Fail(path, "/covariance", "expected " + std::to_string(n) + " rows");
  }
  for (size_t r = 0; r < n; ++r) {
    const std::string ptr = "/covariance/" + std::to_string(r);
    if (!cov[r].is_array() || cov[r].size() != n) {
      Fail(path, ptr, "expected " + std::to_string(n) + " numbers");
    }
    for (size_t col = 0; col < n; ++col) {
      const std::string cell = ptr + "/" + std::to_string(col);
      if (!cov[r][col].is_number()) Fail(path, cell, "expected a number");
      const double v = cov[r][col].get<double>();
      if (!(std::fabs(v) <= 1e60)) Fail(path, cell, "must be within ±1e60");
      c.covariance.push_back(v);
    }
  }
}

// χ², ndf, the event counts, the training half, the selection, the energies and the fit.
void ReadFitRecord(const Json& j, const std::string& path, CalibrationConstants* out) {
  CalibrationConstants& c = *out;
  const Json& scaled = Field(j, "", "covariance_scaled_by_chi2_ndf", path);
  if (!scaled.is_boolean()) Fail(path, "/covariance_scaled_by_chi2_ndf", "expected true/false");
  c.covariance_scaled = scaled.get<bool>();
  c.chi2 = Number(j, "", "chi2", path);
  c.ndf = Integer(j, "", "ndf", path);
  const Json& events = Field(j, "", "events", path);
  c.events_read = Integer(events, "/events", "read", path);
  c.events_selected = Integer(events, "/events", "selected", path);
  c.events_training = Integer(events, "/events", "training", path);
  try {
    c.train = ParseSplit(Text(j, "", "training", path));
  } catch (const std::invalid_argument& e) {
    Fail(path, "/training", e.what());
  }
  const Json& sel = Field(j, "", "selection", path);
  try {
    c.selection = SelectionFromJson(sel);
  } catch (const std::runtime_error& e) {
    Fail(path, "/selection", e.what());
  }
  const Json& applied = Field(sel, "/selection", "fiducial_applied", path);
  if (!applied.is_boolean()) Fail(path, "/selection/fiducial_applied", "expected true/false");
  c.fiducial_applied = applied.get<bool>();
  const Json& energies = Field(j, "", "energies_gev", path);
  if (!energies.is_array()) Fail(path, "/energies_gev", "expected an array");
  for (size_t e = 0; e < energies.size(); ++e) {
    if (!energies[e].is_number()) {
      Fail(path, "/energies_gev/" + std::to_string(e), "expected a number");
    }
    const double energy = energies[e].get<double>();
    if (!std::isfinite(energy) || energy < 0) {
      Fail(path, "/energies_gev/" + std::to_string(e), "must be a finite energy >= 0");
    }
    c.energies_gev.push_back(energy);
  }
  const Json& fit = Field(j, "", "fit", path);
  try {
    c.loss = ParseLoss(Text(fit, "/fit", "loss", path));
  } catch (const std::invalid_argument& e) {
    Fail(path, "/fit/loss", e.what());
  }
  try {  // files written before the objective existed were all regressions
    if (fit.contains("objective")) {
      c.objective = ParseObjective(Text(fit, "/fit", "objective", path));
    }
  } catch (const std::invalid_argument& e) {
    Fail(path, "/fit/objective", e.what());
  }
  c.loss_scale = Number(fit, "/fit", "loss_scale", path);
  c.solver = Text(fit, "/fit", "solver", path);
  c.termination = Text(fit, "/fit", "termination", path);
  c.iterations = static_cast<int>(Integer(fit, "/fit", "iterations", path));
  if (c.objective != FitObjective::kInverseResponse) return;
  const std::string ptr = "/fit/inverse_response";
  const Json& ir = Field(fit, "/fit", "inverse_response", path);
  InverseResponseRecord& r = c.inverse_response;
  r.regulariser_weight = Number(ir, ptr, "regulariser_weight", path);
  r.iterations = static_cast<int>(Integer(ir, ptr, "iterations", path));
  const Json& converged = Field(ir, ptr, "converged", path);
  if (!converged.is_boolean()) Fail(path, ptr + "/converged", "expected true/false");
  r.converged = converged.get<bool>();
  r.max_peak_deviation = Number(ir, ptr, "max_peak_deviation", path);
}

// The optional linearity correction.
void ReadLinearity(const Json& j, const std::string& path, CalibrationConstants* out) {
  CalibrationConstants& c = *out;
  // Optional: files written before the correction existed have no such key.
  if (auto it = j.find("linearity_correction"); it != j.end() && !it->is_null()) {
    const std::string ptr = "/linearity_correction";
    LinearityCorrection& l = c.linearity;
    l.degree = static_cast<int>(Integer(*it, ptr, "degree", path));
    if (l.degree < 1 || l.degree > 16) Fail(path, ptr + "/degree", "must be 1..16");
    l.e_ref_gev = Number(*it, ptr, "e_ref_gev", path);
    if (!(l.e_ref_gev > 0)) Fail(path, ptr + "/e_ref_gev", "must be > 0");
    const Json& range = Field(*it, ptr, "x_range", path);
    if (!range.is_array() || range.size() != 2 || !range[0].is_number() ||
        !range[1].is_number()) {
      Fail(path, ptr + "/x_range", "expected two numbers");
    }
    l.x_min = range[0].get<double>();
    l.x_max = range[1].get<double>();
    if (!std::isfinite(l.x_min) || !std::isfinite(l.x_max) || l.x_min > l.x_max) {
      Fail(path, ptr + "/x_range", "expected finite min <= max");
    }
    const Json& coeffs = Field(*it, ptr, "coefficients", path);
    if (!coeffs.is_array() || coeffs.size() != static_cast<size_t>(l.degree) + 1) {
      Fail(path, ptr + "/coefficients", "expected degree + 1 numbers");
    }
    for (size_t k = 0; k < coeffs.size(); ++k) {
      const double v = coeffs[k].is_number() ? coeffs[k].get<double>() : NAN;
      if (!std::isfinite(v) || std::fabs(v) > kMaxMagnitude) {
        Fail(path, ptr + "/coefficients/" + std::to_string(k),
             std::isfinite(v) ? kTooLarge : "expected a finite number");
      }
      l.coefficients.push_back(v);
    }
    const Json& points = Field(*it, ptr, "training_peaks", path);
    if (!points.is_array()) Fail(path, ptr + "/training_peaks", "expected an array");
    for (size_t k = 0; k < points.size(); ++k) {
      const std::string pp = ptr + "/training_peaks/" + std::to_string(k);
      l.points.push_back({Number(points[k], pp, "energy_gev", path),
                          Number(points[k], pp, "peak_gev", path),
                          Number(points[k], pp, "peak_error_gev", path),
                          Integer(points[k], pp, "events", path)});
    }
  }
}

}  // namespace

CalibrationConstants ConstantsFromJsonText(const std::string& text, const std::string& path) {
  const Json j = json_read::ParseJsonText(text, path);
  CalibrationConstants c;
  ReadModel(j, path, &c);
  ReadParameters(j, path, &c);
  ReadFitRecord(j, path, &c);
  ReadLinearity(j, path, &c);
  return c;
}

CalibrationConstants ReadConstantsJson(const std::string& path) {
  return ConstantsFromJsonText(json_read::ReadJsonFile(path, "constants", kMaxConstantsBytes),
                               path);
}

}  // namespace sdhcal::calib
