// The paper's two-step Gaussian recipe (§3.2): fit the whole distribution, then refit within
// mean ± 1.5 σ of the first fit. The second fit gives E_reco (mean) and R (σ).
#pragma once

#include <span>

#include "fit/gaussian_fit.h"
#include "fit/histogram.h"

namespace sdhcal::fit {

struct TwoStepConfig {
  double window_sigmas = 1.5;  ///< second-fit half-window in first-fit σ (paper §3.2)
  /// First fit's range: 0 = the whole histogram (the paper's "whole distribution"); q > 0
  /// drops the tails beyond the histogram's q and 1 − q quantiles (the report's systematics
  /// use 0.01 and 0.05). In [0, 0.25).
  double first_fit_tail = 0.0;
  BinningConfig binning;       ///< histogram rule (fit/histogram.h)
  GaussianFitConfig gaussian;
};

struct TwoStepResult {
  bool ok = false;     ///< both fits ok
  Histogram histogram;  ///< the distribution both fits used
  GaussianFit first;   ///< over the whole histogram
  GaussianFit second;  ///< within first.mean ± window_sigmas · first.sigma
  double mean = 0, mean_error = 0;    ///< second fit: E_reco (units of the sample)
  double sigma = 0, sigma_error = 0;  ///< second fit: R
  double relative = 0, relative_error = 0;  ///< R / E_reco with the (mean, σ) covariance
};

/// Runs the recipe on a sample. When the second fit fails the result carries ok = false and
/// the first fit's values.
TwoStepResult FitTwoStepGaussian(std::span<const double> values,
                                 const TwoStepConfig& config = {});

/// The same on an already filled histogram.
TwoStepResult FitTwoStepGaussian(const Histogram& histogram, const TwoStepConfig& config = {});

}  // namespace sdhcal::fit
