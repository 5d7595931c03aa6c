// Options of the raw DAQ reader (RU_XDAQ readouts, docs/FORMAT.md "Raw DAQ readouts"),
// carried in HitReaderOptions so that every command that opens hit files accepts raw files.
#pragma once

#include <string>

#include "io/raw_event_builder.h"
#include "io/trivent_builder.h"

namespace sdhcal {

/// How the layout before the DIF data is chosen.
enum class RawLayoutChoice { kAuto, kXdaq, kDimDaq };

/// Which rule builds the events of a readout (--raw_builder).
enum class RawBuilder {
  kTrivent,  ///< the collaboration's Trivent selection (io/trivent_builder.h)
  kPeak,     ///< the toolkit's own: largest peak first (io/raw_event_builder.h)
};

struct RawOptions {
  /// The run period's DIF geometry CSV (--raw_geometry). Non-empty: .slcio inputs are read
  /// as raw RU_XDAQ readouts; empty: as SDHCAL_HIT CalorimeterHits.
  std::string geometry;
  /// HARDROC2 channel map (--raw_pad_map); "" = hr2_pad_map.csv beside `geometry`.
  std::string pad_map;
  /// ASIC shifts (--raw_asic_shift); "" = asic_shift.csv beside `geometry`.
  std::string asic_shift;
  std::string collection = "RU_XDAQ";  ///< LCGenericObject collection (--raw_collection)
  /// Prefix layout (--raw_daq=auto|xdaq|dimdaq); auto looks at the file's first object.
  RawLayoutChoice layout = RawLayoutChoice::kAuto;
  /// Toolkit layer k (0-based) = plate (1-based) − 1 + layer_offset (--raw_layer_offset).
  int layer_offset = 0;
  /// Skip and count corrupt DIF buffers instead of refusing the file (--skip_corrupt_dif).
  bool skip_corrupt_dif = false;
  /// Refuse a run outside the geometry table's run range (--raw_check_run); false accepts it.
  bool check_run = true;
  /// A run from which no event is built is an InputError at its end (issue 33: it gave an
  /// empty output and exit status 0); rawdump turns it off to print the counts.
  bool require_events = true;
  RawBuilder builder = RawBuilder::kTrivent;  ///< --raw_builder=trivent|peak
  raw::TriventConfig trivent;  ///< settings of the Trivent builder (--trivent_*)
  raw::RawEventConfig events;  ///< settings of the peak builder (--raw_time_window, …)

  /// The pad map and ASIC shift paths after the defaults beside `geometry`.
  std::string PadMapPath() const;
  std::string AsicShiftPath() const;
  /// Throws std::invalid_argument naming the flag (layer_offset −255 … 255, the event
  /// settings, a non-empty collection).
  void Validate() const;
};

/// Parses auto, xdaq or dimdaq; throws std::invalid_argument naming --raw_daq otherwise.
RawLayoutChoice ParseRawLayout(const std::string& text);
/// "auto", "xdaq" or "dimdaq".
const char* RawLayoutChoiceName(RawLayoutChoice choice);
/// Parses trivent or peak; throws std::invalid_argument naming --raw_builder otherwise.
RawBuilder ParseRawBuilder(const std::string& text);
/// "trivent" or "peak".
const char* RawBuilderName(RawBuilder builder);

}  // namespace sdhcal
