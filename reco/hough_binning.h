// The (θ, ρ) grid of one Hough view, precomputed from HoughConfig and the geometry.
#pragma once

#include <vector>

#include "reco/hough_config.h"
#include "reco/kernels/kernels.h"

namespace sdhcal {

/// θ_i = i·π/n_theta (radians) and ρ bins of rho_bin_cm from rho_min_cm (cm). The θ samples
/// that survive the in-layer veto form one contiguous range [first_theta, end_theta).
class HoughBinning {
 public:
  /// `transverse_width_cm` is the detector width along u (x or y) and `layer_pitch_cm` the
  /// distance between layers; both only enter the in-layer veto.
  HoughBinning(const HoughConfig& config, double transverse_width_cm, double layer_pitch_cm);

  int n_theta() const { return n_theta_; }
  int n_rho() const { return n_rho_; }
  int first_theta() const { return first_theta_; }
  int end_theta() const { return end_theta_; }
  /// θ of sample i, radians.
  double Theta(int i) const;
  /// Centre of ρ bin b, cm.
  double RhoCentre(int b) const { return rho_min_ + (b + 0.5) * rho_bin_; }
  double rho_min() const { return rho_min_; }
  double rho_bin() const { return rho_bin_; }
  const std::vector<double>& cos_theta() const { return cos_; }
  const std::vector<double>& sin_theta() const { return sin_; }
  /// ρ bin of the point (z, u) at θ_i: floor((z cos θ_i + u sin θ_i − ρ_min)/bin). May be
  /// outside [0, n_rho) for points outside the axis range.
  int RhoBin(int i, double z, double u) const {
    return FloorToBin((z * cos_[i] + u * sin_[i] - rho_min_) * inv_rho_bin_);
  }
  double inv_rho_bin() const { return inv_rho_bin_; }
  /// The ρ axis at θ_i, for the kernels (reco/kernels/kernels.h).
  kernels::RhoAxis Axis(int i) const { return {cos_[i], sin_[i], rho_min_, inv_rho_bin_, n_rho_}; }

  /// Most ρ bins an axis may have (the bins are stored as 16-bit numbers, and kRhoOutside
  /// lies below them).
  static constexpr int kMaxRhoBins = kernels::kMaxRhoBins;

  /// floor(t) for |t| < 16384 (kernels::FloorToBin): the kernels and RhoBin share it so that
  /// they always agree.
  static int FloorToBin(double t) { return kernels::FloorToBin(t); }

 private:
  int n_theta_;
  int n_rho_;
  int first_theta_ = 0;
  int end_theta_ = 0;
  double rho_min_;
  double rho_bin_;
  double inv_rho_bin_;
  std::vector<double> cos_, sin_;
};

}  // namespace sdhcal
