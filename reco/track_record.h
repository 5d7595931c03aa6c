// A reconstructed track as a row of the tracks CSV (io/tracks_csv.h, SPEC §7).
#pragma once

#include <cstdint>

#include "io/tracks_csv.h"
#include "reco/track.h"

namespace sdhcal {

/// The record of track `index` (0-based) of event (run, event): angles of the fit in
/// radians, ψ in degrees, lengths in cm and in λ_I.
TrackRecord MakeTrackRecord(int64_t run, uint64_t event, int index, const Track& track);

}  // namespace sdhcal
