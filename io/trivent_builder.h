// Trivent's event selection (the collaboration's event builder, SDHCAL/EventBuilder,
// TriventProcessor::FillTimes and processCollection), ported rule for rule for one raw
// readout. The toolkit's own rule is io/raw_event_builder.h ("peak"); docs/RAW_DAQ.md,
// "Two event builders", says where the two differ.
#pragma once

#include <vector>

#include "io/raw_event_builder.h"

namespace sdhcal::raw {

/// Trivent's settings under Trivent's names; defaults from its xml/Trivent.xml (the values
/// the collaboration ran with; the processor's built-in noiseCut default is 7).
struct TriventConfig {
  int time_win = 2;   ///< timeWin: neighbour peaks and event hits within ± this, ticks
                      ///< (--trivent_time_win)
  int noise_cut = 3;  ///< noiseCut: a time bin needs ≥ this many hits (--trivent_noise_cut)
  int layer_cut = 3;  ///< LayerCut: an event needs hits on ≥ this many plates
                      ///< (--trivent_layer_cut)
  /// TriggerTime: 0 = triggerless (every hit is built); otherwise hits later than this many
  /// ticks are not built (--trivent_trigger_time).
  int trigger_time = 0;
  /// Throws std::invalid_argument naming the flag: time_win 0 … 1000, noise_cut 1 … 1000000,
  /// layer_cut 1 … 255, trigger_time 0 … 2^24 − 1.
  void Validate() const;
};

/// Trivent's events of one readout, in increasing time; no hit is in two events.
///
/// The time bins (one tick, times as Streamout writes them: negative when the frame's BCID
/// is after the DIF's) are walked in order: a bin below noise_cut is dropped; a bin whose next
/// bin lies within time_win is dropped when that one has at least as many hits, otherwise the
/// next is dropped and the bin compared with its new next. (The first bin, when dropped, is
/// removed only after the walk.) Of the bins left, both bins of any neighbouring pair closer
/// than 2 × time_win are removed. Each remaining bin, in order, takes the hits not yet taken
/// in [t − time_win, t + time_win] and is an event when they lie on ≥ layer_cut plates;
/// faithful to Trivent, when that window reaches the earliest untaken bin, that bin is left
/// out of the event. A readout with a hit earlier than −1 tick (Streamout time) gives no
/// event, as in Trivent. Empty input gives no event.
std::vector<BuiltEvent> BuildTriventEvents(const std::vector<RawPadHit>& hits,
                                           const TriventConfig& config);

}  // namespace sdhcal::raw
