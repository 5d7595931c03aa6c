// Binning and vote thresholds of the two Hough transforms (paper §2.2, SPEC §3.3–3.5).
#pragma once

namespace sdhcal {

/// Shared by the (z, x) and the (z, y) transforms: the paper uses the same binning for both.
/// ρ = z cos θ + u sin θ with u = x or y, z and u in cm, θ in radians.
struct HoughConfig {
  /// θ samples θ_i = i·π/N, i = 0 … N−1 (§2.2: 100 bins over 0 < θ < π). Sample N/2 is π/2,
  /// the direction of a track parallel to the beam.
  int n_theta = 100;
  /// ρ bin width, cm (§2.2: 150 bins over 150 cm).
  double rho_bin_cm = 1.0;
  /// ρ axis [rho_min_cm, rho_max_cm). The paper's [0, 150) loses lines at large angles
  /// (ρ < 0 for θ > π/2 near the front face) and through the far corner (ρ up to 158 cm), so
  /// the axis is widened to [−150, 170). ValidateRecoConfig checks that it covers the detector.
  double rho_min_cm = -150.0;
  double rho_max_cm = 170.0;
  /// A bin is a candidate with at least this many entries (§2.2: "more than 6 entries").
  /// The paper's is 7 (configs/hough_paper.flags); the default 6 (issue 32) finds the short
  /// segments whose votes spread over two ρ bins, the trimming and (z, y) confirmation
  /// keeping the fakes down (docs/RECO.md, "The finder").
  int min_votes = 6;
  /// Clusters of a peak are those within ±collect_rho_bins ρ bins of it at the peak's θ
  /// (SPEC §3.4; barycentres scatter by half a pad).
  int collect_rho_bins = 1;
  /// Reject θ samples whose lines stay inside too few layers (SPEC §3.4, "in-layer veto"):
  /// θ_i is vetoed when a line at θ_i cannot cross min_votes distinct layers within the
  /// detector's transverse width W, i.e. W·|tan θ_i| < (min_votes − 1)·layer pitch. Such a
  /// line can only gather min_votes clusters by taking several from one layer. With the
  /// 2012 geometry this vetoes θ < 8.9° and θ > 171.1°.
  bool in_layer_veto = true;
};

}  // namespace sdhcal
