// All settings of the Hough-transform reconstruction (paper §2.2, SPEC §3). The defaults are
// the paper's values except where the finder of issue 32 changed them (minimum votes and
// clusters 6, gap splitting and trimming on, growth within 0.75 cm; each field says why, docs/RECO.md
// "The finder" measures it); configs/hough_paper.flags holds the paper's recipe as flags.
#pragma once

#include "reco/cleaning.h"
#include "core/geometry.h"
#include "reco/growth.h"
#include "reco/hough_config.h"
#include "reco/isolation.h"
#include "reco/observables.h"
#include "reco/split.h"
#include "reco/trim.h"

namespace sdhcal {

/// Track quality (paper §3.1).
struct FitConfig {
  double max_chi2ndf = 1.0;  ///< high-quality tracks: χ²/ndf < 1 in both views
};

/// One struct per stage, in the order ReconstructEvent runs them.
struct RecoConfig {
  IsolationConfig isolation;
  HoughConfig hough;
  CleaningConfig cleaning;
  SplitConfig split;  ///< off in the paper
  GrowthConfig growth;
  TrimConfig trim;  ///< off by default (not in the paper)
  FitConfig fit;
  ObservablesConfig observables;

  /// The paper's recipe with the original code's growth (the finder before issue 32; the
  /// same settings as configs/hough_paper.flags): 7 votes and clusters, no gap splitting,
  /// no trimming, growth within 2 cm.
  static RecoConfig Paper();

  /// Throws std::invalid_argument naming the setting (field and --ht_* flag) and its valid
  /// range when the config is unusable with `geometry`: non-positive sizes or counts, or a
  /// ρ axis that does not contain every line through the detector (ρ of the detector's
  /// corners at every θ sample, both views).
  void Validate(const Geometry& geometry) const;
};

/// The ρ range (cm) of every line through the detector box (z ∈ [0, Z(n_layers − 1)],
/// u ∈ [0, width]) at the n_theta samples θ_i = i·π/n_theta, both views: an axis covers
/// the detector when it starts at or below `lo` and ends above `hi`.
struct RhoSpan {
  double lo = 0, hi = 0;
};
RhoSpan DetectorRhoSpan(const Geometry& geometry, int n_theta);

/// Widens hough's ρ axis by whole bins (rho_bin_cm > 0) until it covers the detector; an
/// axis that covers it is left as it is (issue 33: 55 layers need more than the default).
void CoverDetector(const Geometry& geometry, HoughConfig* hough);

/// The same as config.Validate(geometry).
inline void ValidateRecoConfig(const RecoConfig& config, const Geometry& geometry) {
  config.Validate(geometry);
}

}  // namespace sdhcal
