// Energy models of the paper's §3.2 (SPEC §5). Both are linear in their parameters, so a
// model is a basis: E = Σ_k p_k · basis_k(features). ModelBasis is THE model evaluation,
// used by the calibrator (residuals and Jacobian) and by the report (E_reco per event).
#pragma once

#include <span>
#include <string>
#include <vector>

#include "core/features.h"

namespace sdhcal::calib {

enum class EnergyModel {
  kStandard,    ///< E = α(N) N1 + β(N) N2 + γ(N) N3, N = Nhit (paper eq. 3): 9 parameters
  kHtWeighted,  ///< E = α′(N) N′1 + β′(N) N′2 + γ′(N) N′3 + c N_HT,
                ///< N = N′1 + N′2 + N′3 + N_HT (paper eq. 2): 10 parameters
};

/// Default N scale: the quadratics are in x = N · scale with scale = 1/1000 (SPEC §5), so
/// x ≈ 0.2 … 2 for 10 … 80 GeV pions and the parameters have similar magnitudes.
constexpr double kDefaultNScale = 1e-3;

/// "standard" or "ht".
std::string ModelName(EnergyModel model);
/// Parses "standard" / "ht"; throws std::invalid_argument otherwise.
EnergyModel ParseModelName(const std::string& name);
/// 9 or 10.
int NumParameters(EnergyModel model);
/// alpha0, alpha1, alpha2, beta0, …, gamma2 [, c]. α(N) = alpha0 + alpha1 x + alpha2 x², with
/// x = N · n_scale. Units: GeV per hit (c too).
std::vector<std::string> ParameterNames(EnergyModel model);
/// The formula as text, for the constants JSON and the report.
std::string ModelFormula(EnergyModel model);

/// The quadratic argument N of the model (Nhit, or N′1 + N′2 + N′3 + N_HT), in hits.
double ModelN(EnergyModel model, const EventFeatures& f);

/// Fills basis[0 … NumParameters(model)) for one event: for the standard model
/// (N1, N1 x, N1 x², N2, N2 x, N2 x², N3, N3 x, N3 x²) with x = N · n_scale; for the HT model
/// the same with N′t, then N_HT.
void ModelBasis(EnergyModel model, const EventFeatures& f, double n_scale, double* basis);

/// E_reco in GeV: Σ params[k] · basis[k]. `params` has NumParameters(model) values.
double EvaluateEnergy(EnergyModel model, std::span<const double> params, double n_scale,
                      const EventFeatures& f);

/// The threshold weights at a given N (hits), GeV per hit: α, β, γ (primed for the HT
/// model) and c (0 for the standard model). For the paper's fig. 7.
struct ThresholdWeights {
  double alpha = 0, beta = 0, gamma = 0, c = 0;
};
ThresholdWeights WeightsAt(EnergyModel model, std::span<const double> params, double n_scale,
                           double n);

}  // namespace sdhcal::calib
