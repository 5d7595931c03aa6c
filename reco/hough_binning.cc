#include "reco/hough_binning.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace sdhcal {

HoughBinning::HoughBinning(const HoughConfig& config, double transverse_width_cm,
                           double layer_pitch_cm)
    : n_theta_(config.n_theta),
      rho_min_(config.rho_min_cm),
      rho_bin_(config.rho_bin_cm),
      inv_rho_bin_(1.0 / config.rho_bin_cm) {
  if (config.n_theta < 1 || !(config.rho_bin_cm > 0) || !(config.rho_max_cm > config.rho_min_cm)) {
    throw std::invalid_argument("Hough binning: need n_theta >= 1, rho_bin > 0, rho_max > rho_min");
  }
  n_rho_ = static_cast<int>(std::ceil((config.rho_max_cm - config.rho_min_cm) / rho_bin_ - 1e-9));
  if (n_rho_ > kMaxRhoBins) throw std::invalid_argument("Hough binning: too many rho bins");
  cos_.resize(n_theta_);
  sin_.resize(n_theta_);
  for (int i = 0; i < n_theta_; ++i) {
    cos_[i] = std::cos(Theta(i));
    sin_[i] = std::sin(Theta(i));
  }
  first_theta_ = 0;
  end_theta_ = n_theta_;
  if (config.in_layer_veto) {
    // Vetoed: W |sin θ| < (m − 1) · pitch · |cos θ|. |tan θ| grows towards π/2, so the
    // surviving samples are contiguous around π/2.
    const double span = std::max(1, config.min_votes - 1) * layer_pitch_cm;
    auto vetoed = [&](int i) {
      return transverse_width_cm * std::abs(sin_[i]) < span * std::abs(cos_[i]);
    };
    while (first_theta_ < n_theta_ && vetoed(first_theta_)) ++first_theta_;
    while (end_theta_ > first_theta_ && vetoed(end_theta_ - 1)) --end_theta_;
  }
}

double HoughBinning::Theta(int i) const { return i * std::numbers::pi / n_theta_; }

}  // namespace sdhcal
