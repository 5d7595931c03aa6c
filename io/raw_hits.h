// Hits read straight from raw DAQ readouts (RU_XDAQ, docs/FORMAT.md "Raw DAQ readouts"):
// each readout's DIF buffers decoded (io/raw_daq_decode.h), placed on pads by the run's tables
// (io/raw_geometry.h) and clustered in time into events (io/raw_event_builder.h).
#pragma once

#include <array>
#include <bitset>
#include <cstdint>
#include <memory>
#include <string>

#include "io/hit_io.h"
#include "io/raw_daq_decode.h"
#include "io/raw_noise.h"

namespace sdhcal {

/// What a raw reader has seen so far (rawdump prints it).
struct RawCounts {
  uint64_t readouts = 0;
  uint64_t dif_buffers = 0;  ///< objects holding DIF data (XDAQ object 0 excluded)
  uint64_t frames = 0;       ///< of decoded buffers
  uint64_t hits = 0;         ///< fired channels of decoded buffers, mapped or not
  std::array<uint64_t, 3> hits_by_threshold{};
  uint64_t unmapped_buffers = 0;  ///< buffers of DIFs absent from the table or not pads
  uint64_t unmapped_hits = 0;
  std::bitset<256> unmapped_difs;  ///< their DIF ids
  uint64_t corrupt_buffers = 0;    ///< skipped under skip_corrupt_dif
  uint64_t events = 0;             ///< built events
  uint64_t built_hits = 0;         ///< hits the builder put in events, one per frame (Trivent's count)
  uint64_t hits_in_events = 0;     ///< hits of the built events, as returned (pads merged)
  std::array<uint64_t, 3> event_hits_by_threshold{};
  uint64_t duplicate_pads = 0;  ///< a pad fired twice within one event: merged, highest kept
};

/// A HitReader over a raw file, with its counts.
class RawHitReader : public HitReader {
 public:
  const RawCounts& counts() const { return counts_; }
  raw::DaqLayout layout() const { return layout_; }
  /// The hits outside the built events so far, per pad, and the readout time (noise map).
  const raw::NoiseCounts& noise() const { return noise_; }
  /// The message of the first corrupt buffer skipped ("" when none).
  const std::string& first_corrupt() const { return first_corrupt_; }

 protected:
  using HitReader::HitReader;
  RawCounts counts_;
  raw::DaqLayout layout_ = raw::DaqLayout::kDimDaq;
  std::string first_corrupt_;
  raw::NoiseCounts noise_;
};

/// Event numbers of built events: readout event number × 2^24 + the peak's time (ticks).
inline constexpr uint64_t kRawEventsPerReadout = uint64_t{1} << 24;
/// One DAQ clock tick (a BCID step), ns: built events' Event::time_ns = (the readout's
/// absolute BCID − the peak's ticks) × kRawTickNs.
inline constexpr int64_t kRawTickNs = 200;

/// Opens a raw file with options.raw (geometry required). Each event has run = the run
/// header's (else the first event header's) run and event = readout event × 2^24 + peak
/// time; pads i = I − 1, j = J − 1, k = plate − 1 + layer_offset, checked against `geometry`
/// under options.out_of_geometry. Errors: "FILE: readout R, DIF D, byte B: reason" (R the
/// 0-based readout, B the 0-based byte of the DIF buffer), the tables' "FILE:LINE: reason",
/// and a run outside the table's range unless options.raw.check_run is false.
std::unique_ptr<RawHitReader> OpenRawHitReader(const std::string& path, const Geometry& geometry,
                                               const HitReaderOptions& options);

}  // namespace sdhcal
