// Peak finding in a filled Hough accumulator (paper §2.2, SPEC §3.4): candidate bins with
// at least min_votes entries, of which only the most populated of adjacent ones is kept.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "reco/hough_accumulator.h"

namespace sdhcal {

/// Fills *peaks (cleared first) with the candidate bins (count ≥ min_votes, the paper's
/// "more than 6 entries" for 7, HoughConfig::min_votes; within the rows' ranges row_lo …
/// row_hi) that are local maxima: no candidate among the 8 adjacent bins has more entries, and
/// of equal neighbours only the one with the lowest flat index (θ first, then ρ) is kept.
/// Sorted by decreasing votes, then by increasing flat index. min_votes < 1 counts as 1.
void FindPeaks(const HoughAccumulator& acc, int min_votes, std::vector<HoughPeak>* peaks);

/// The single most populated candidate bin (count ≥ min_votes; lowest flat index among ties).
/// Returns false when no bin reached min_votes.
bool FindBestBin(const HoughAccumulator& acc, int min_votes, HoughPeak* best);

/// Fills *points (cleared first) with the points (z[p], u[p]) (cm, the ones `acc` was filled
/// with) whose ρ bin at the peak's θ lies within ±collect_rho_bins of the peak's bin, in
/// increasing point order. Points with skip[p] != 0 are left out (skip may be null). The
/// bins are read from the accumulator when it kept them, else recomputed (RhoBinsAtTheta).
void CollectPeakPoints(const HoughAccumulator& acc, const HoughBinning& binning,
                       std::span<const double> z, std::span<const double> u, const HoughPeak& peak,
                       int collect_rho_bins, const uint8_t* skip, std::vector<int>* points);

}  // namespace sdhcal
