// The reference reconstruction (issue 30): ReconstructEvent (reco/reconstruct_event.h) in a
// plain form written for reading, from the reference stages (reference/clustering.h,
// reference/hough.h) and the stages that have no fast form (cleaning, fit, trimming,
// observables, features). It has no kernels and no SIMD: the fast reconstruction must give
// exactly its features and tracks at every level (tests/reco/reference_diff_test.cc). Slow
// (a full accumulator per transform), for tests and for reading the algorithm top to bottom.
#pragma once

#include "core/event.h"
#include "core/geometry.h"
#include "reco/reco_config.h"
#include "reco/reconstruct_event.h"

namespace sdhcal::reference {

/// Reconstructs `event` into *out as ReconstructEvent does (same contract; *out is cleared
/// first). The config must have passed ValidateRecoConfig for this geometry. Throws
/// std::invalid_argument for a hit outside the geometry.
void ReconstructEvent(const Event& event, const Geometry& geometry, const RecoConfig& config,
                      EventReco* out);

}  // namespace sdhcal::reference
