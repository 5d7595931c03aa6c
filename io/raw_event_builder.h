// Time clustering of one raw readout into physics events (docs/FORMAT.md, "Raw DAQ
// readouts", "Events"): a histogram of the hit times in clock ticks, peaks above a noise cut,
// the hits around each peak, kept when they span enough layers.
#pragma once

#include <cstdint>
#include <vector>

namespace sdhcal::raw {

/// Event-building settings (the DAQ's usual values as defaults).
struct RawEventConfig {
  int time_window = 2;  ///< a peak takes hits within ± this many ticks (--raw_time_window)
  int noise_cut = 3;    ///< time bins with fewer hits are not peaks (--raw_noise_cut)
  int layer_cut = 3;    ///< a peak becomes an event when its hits span ≥ this many plates
                        ///< (--raw_layer_cut)
  /// Throws std::invalid_argument naming the flag: time_window 0 … 1000, noise_cut
  /// 1 … 1000000, layer_cut 1 … 255.
  void Validate() const;
};

/// A mapped hit of a readout: the tables' 1-based pad (I, J, plate) and its time.
struct RawPadHit {
  uint32_t time = 0;      ///< (DIF BCID − frame BCID) mod 2^24, ticks
  uint32_t byte = 0;      ///< byte of its frame in the DIF buffer (for messages)
  uint16_t i = 0, j = 0;  ///< I, J of the tables, 1-based
  uint8_t plate = 0;      ///< K of the tables, 1-based
  uint8_t threshold = 0;  ///< 1, 2 or 3
  uint8_t dif = 0;        ///< DIF id
  /// The frame's BCID is after the DIF's (time > DIF BCID): the DAQ's signed time, DIF BCID
  /// − frame BCID, is negative (Trivent refuses such readouts, io/trivent_builder.h).
  bool frame_after_dif = false;
  /// False for a hit of a DIF that is in the table but not on pads (a Cherenkov counter): the
  /// Trivent builder counts it, with its plate, as Trivent does; it is in no event's pads.
  bool on_pad = true;
};

/// One built event: the peak's time and the indices of its hits (increasing).
struct BuiltEvent {
  uint32_t time = 0;
  std::vector<uint32_t> hits;
};

/// Builds the events of one readout. Bins of one tick; candidate peaks are bins with
/// ≥ noise_cut hits; of candidates within time_window of each other only the larger is kept
/// (on a tie the earlier). Peaks are then taken largest first: each takes the hits not yet
/// used within ± time_window, and becomes an event when they lie on ≥ layer_cut distinct
/// plates; only then are its hits removed. Times are not wrapped at 2^24. Returns the events
/// in increasing time; no hit is in two events. Empty input gives no event.
std::vector<BuiltEvent> BuildEvents(const std::vector<RawPadHit>& hits,
                                    const RawEventConfig& config);

}  // namespace sdhcal::raw
