// Stage 5 (paper §2.2, SPEC §3.5): the (z, y) Hough transform of the clusters of one (z, x)
// peak. It removes clusters aligned in (z, x) by accident but not in 3D.
#pragma once

#include <cstdint>
#include <vector>

#include "reco/clustering.h"
#include "reco/hough_binning.h"
#include "reco/hough_config.h"
#include "reco/hough_peaks.h"

namespace sdhcal {

/// Caller-owned buffers of ConfirmInZY, one per thread.
struct SecondTransformScratch {
  std::vector<double> z, y;
  std::vector<int> bins;        ///< ρ′ bins of the points at one θ′
  std::vector<uint16_t> count;  ///< one θ′ row of the accumulator (kept zeroed)
};

/// The (z, y) accumulator of the clusters *track (same binning and in-layer veto as the
/// first transform, via `binning_zy`), filled one θ′ row at a time: takes its most populated
/// bin (lowest θ′, then lowest ρ′ among ties, as FindBestBin) and, if it has at least
/// config.min_votes entries, replaces *track with the clusters within
/// ±config.collect_rho_bins of that bin (order kept) and sets *peak. Returns false (track
/// unchanged) when no bin reaches min_votes.
bool ConfirmInZY(const Clusters& clusters, const HoughBinning& binning_zy,
                 const HoughConfig& config, std::vector<int>* track,
                 SecondTransformScratch* scratch, HoughPeak* peak);

}  // namespace sdhcal
