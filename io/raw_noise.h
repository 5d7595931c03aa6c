// Noisy channels and ASICs of a raw run (issue 33 part 3): the hits outside the built events,
// per pad and per ASIC, over the time the readouts cover; the ones above a rate cut form the
// noise map that `rawdump --noise_map` writes and --mask reads (io/hit_mask.h).
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "core/geometry.h"
#include "io/raw_event_builder.h"

namespace sdhcal::raw {

/// The DAQ clock tick (the BCID period), seconds.
inline constexpr double kTickSeconds = 200e-9;

/// Hits outside the events, per pad (0-based k, i, j), and the time they were counted over.
struct NoiseCounts {
  std::map<std::array<int, 3>, uint64_t> pads;  ///< (k, i, j) -> hits outside events
  uint64_t ticks = 0;     ///< Σ over readouts of (latest hit time + 1), clock ticks
  uint64_t readouts = 0;  ///< readouts counted
  double Seconds() const { return static_cast<double>(ticks) * kTickSeconds; }
};

/// Adds one readout: the hits of `hits` that are in no event of `events`, on pads inside
/// `geometry` (k = plate − 1 + layer_offset). The readout covers ticks 0 … the latest time of
/// a hit whose frame precedes the DIF's BCID (io/raw_event_builder.h, frame_after_dif).
void CountOutsideEvents(const std::vector<RawPadHit>& hits, const std::vector<BuiltEvent>& events,
                        int layer_offset, const Geometry& geometry, NoiseCounts* counts);

/// The rate cuts of the noise map (defaults: docs/RAW_DAQ.md, "Noisy channels").
struct NoiseMapConfig {
  /// A pad is noisy above this rate of hits outside events, Hz (--noise_pad_hz): a thousand
  /// times the ~1 Hz/cm² noise of a GRPC pad (1 cm²), and above the beam's hits outside
  /// events on all but the hottest pads of run 728753 (docs/RAW_DAQ.md).
  double pad_hz = 1000;
  /// An ASIC (64 pads) is noisy above this rate, Hz (--noise_asic_hz): ~300 Hz per pad on
  /// average.
  double asic_hz = 20000;
  /// Throws std::invalid_argument naming the flag: both in (0, 10^9].
  void Validate() const;
};

/// One noisy pad or ASIC.
struct NoisyChannel {
  bool asic = false;  ///< an ASIC (i, j unused) or a pad
  int k = 0, i = 0, j = 0;
  int asic_index = 0;  ///< Geometry::Asic(i, j) of the pad, or the ASIC's
  uint64_t hits = 0;   ///< hits outside events
  double rate_hz = 0;  ///< hits / counts.Seconds()
};

/// The pads and ASICs above the cuts, pads first, each in (k, i, j) or (k, ASIC) order. No
/// readout time (no hit) gives an empty map.
std::vector<NoisyChannel> FindNoisy(const NoiseCounts& counts, const Geometry& geometry,
                                    const NoiseMapConfig& config);

}  // namespace sdhcal::raw
