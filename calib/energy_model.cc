#include "calib/energy_model.h"

#include <stdexcept>

namespace sdhcal::calib {

std::string ModelName(EnergyModel model) {
  return model == EnergyModel::kStandard ? "standard" : "ht";
}

EnergyModel ParseModelName(const std::string& name) {
  if (name == "standard") return EnergyModel::kStandard;
  if (name == "ht") return EnergyModel::kHtWeighted;
  throw std::invalid_argument("unknown energy model '" + name + "' (expected standard or ht)");
}

int NumParameters(EnergyModel model) { return model == EnergyModel::kStandard ? 9 : 10; }

std::vector<std::string> ParameterNames(EnergyModel model) {
  std::vector<std::string> names;
  for (const char* w : {"alpha", "beta", "gamma"}) {
    for (int p = 0; p < 3; ++p) names.push_back(std::string(w) + std::to_string(p));
  }
  if (model == EnergyModel::kHtWeighted) names.push_back("c");
  return names;
}

std::string ModelFormula(EnergyModel model) {
  if (model == EnergyModel::kStandard) {
    return "E = alpha(N) N1 + beta(N) N2 + gamma(N) N3, N = nhit, "
           "alpha(N) = alpha0 + alpha1 x + alpha2 x^2, x = N * n_scale (same for beta, gamma)";
  }
  return "E = alpha(N) N'1 + beta(N) N'2 + gamma(N) N'3 + c N_HT, N'_t = n_t - nht_t, "
         "N = N'1 + N'2 + N'3 + N_HT, alpha(N) = alpha0 + alpha1 x + alpha2 x^2, "
         "x = N * n_scale (same for beta, gamma)";
}

double ModelN(EnergyModel model, const EventFeatures& f) {
  if (model == EnergyModel::kStandard) return f.nhit;
  return static_cast<double>(f.n1_prime()) + f.n2_prime() + f.n3_prime() + f.nht;
}

void ModelBasis(EnergyModel model, const EventFeatures& f, double n_scale, double* basis) {
  const double x = ModelN(model, f) * n_scale;
  const double x2 = x * x;
  double counts[3];
  if (model == EnergyModel::kStandard) {
    counts[0] = f.n1;
    counts[1] = f.n2;
    counts[2] = f.n3;
  } else {
    counts[0] = f.n1_prime();
    counts[1] = f.n2_prime();
    counts[2] = f.n3_prime();
    basis[9] = f.nht;
  }
  for (int t = 0; t < 3; ++t) {
    basis[3 * t] = counts[t];
    basis[3 * t + 1] = counts[t] * x;
    basis[3 * t + 2] = counts[t] * x2;
  }
}

double EvaluateEnergy(EnergyModel model, std::span<const double> params, double n_scale,
                      const EventFeatures& f) {
  double basis[10];
  ModelBasis(model, f, n_scale, basis);
  double e = 0;
  const int n = NumParameters(model);
  for (int k = 0; k < n; ++k) e += params[k] * basis[k];
  return e;
}

ThresholdWeights WeightsAt(EnergyModel model, std::span<const double> params, double n_scale,
                           double n) {
  const double x = n * n_scale;
  auto quad = [&](int t) { return params[3 * t] + params[3 * t + 1] * x + params[3 * t + 2] * x * x; };
  ThresholdWeights w;
  w.alpha = quad(0);
  w.beta = quad(1);
  w.gamma = quad(2);
  if (model == EnergyModel::kHtWeighted) w.c = params[9];
  return w;
}

}  // namespace sdhcal::calib
