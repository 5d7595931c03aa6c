// Stage 5 (paper §2.2, SPEC §3.5): the (z, y) Hough transform of the clusters of one (z, x)
// peak. It removes clusters aligned in (z, x) by accident but not in 3D.
#pragma once

#include <cstdint>
#include <vector>

#include "reco/clustering.h"
#include "reco/hough_binning.h"
#include "reco/hough_config.h"
#include "reco/hough_peaks.h"
#include "reco/zy_index.h"

namespace sdhcal {

/// Caller-owned buffers of ConfirmInZY, one per thread.
struct SecondTransformScratch {
  std::vector<double> z, y;
  std::vector<int> bins;        ///< ρ′ bins of the points at one θ′
  std::vector<uint16_t> count;  ///< one θ′ row of the accumulator (kept zeroed)
  std::vector<uint64_t> planes;      ///< ConfirmInZYIndexed: CountAtLeast's scratch
  std::vector<uint64_t> at_least;    ///< ConfirmInZYIndexed: θ′ samples with enough points
  std::vector<uint64_t> row_points;  ///< ConfirmInZYIndexed: hot points per θ′ (bitsets)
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

/// ConfirmInZY for the candidates *points (indices into `index`, the event's (z, y) index
/// built with config.min_votes), giving exactly ConfirmInZY's result on their clusters: the
/// same bin and votes in *peak and the same kept points (order kept) in *points, or false
/// with *points unchanged. Faster: only θ′ samples where at least min_votes of the points
/// lie in hot bins are counted, and only those points (a bin that is not hot holds fewer
/// than min_votes candidates, so it can neither reach min_votes nor be the maximum).
/// Throws std::invalid_argument when the index was built for a higher min_votes.
bool ConfirmInZYIndexed(const ZyIndex& index, const HoughConfig& config,
                        std::vector<int>* points, SecondTransformScratch* scratch,
                        HoughPeak* peak);

}  // namespace sdhcal
