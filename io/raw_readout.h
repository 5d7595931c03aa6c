// Streams the readouts of a raw DAQ .slcio file: per LCEvent, the LCGenericObject collection
// (default RU_XDAQ) as one byte buffer per object (docs/FORMAT.md, "Raw DAQ readouts").
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "io/lcio_format.h"
#include "io/lcio_sio.h"

namespace sdhcal::raw {

/// One readout (one LCEvent).
struct Readout {
  size_t index = 0;   ///< 0-based position among the file's readouts
  int32_t run = 0;    ///< from the event header
  int32_t event = 0;  ///< from the event header (≥ 0, increasing)
  /// One buffer per object: the DAQ byte stream, i.e. each 32-bit int with its four bytes
  /// reversed (LCIO stores the ints big-endian, the DAQ wrote little-endian memory).
  std::vector<std::vector<uint8_t>> objects;
  size_t n_objects = 0;  ///< objects in use (the vector keeps capacity between readouts)
};

class ReadoutReader {
 public:
  /// Opens `path`; throws InputError if it cannot be read.
  ReadoutReader(const std::string& path, std::string collection);

  /// Reads the next readout into *readout (reusing its storage); false at the end. Throws
  /// InputError naming the record for bad SIO, a missing or mistyped collection, a
  /// fixed-size LCGenericObject collection, decreasing or negative event numbers.
  bool Next(Readout* readout);
  /// The run: of the first run header, else of the first event header (0 before either).
  int32_t run() const { return run_; }
  bool has_run() const { return has_run_; }
  const std::string& path() const { return sio_.path(); }

 private:
  void Decode(const lcio::SioRecord& record, Readout* readout);

  lcio::SioReader sio_;
  std::string collection_;
  lcio::EventHeader header_;
  lcio::SioRecord header_record_;
  lcio::SioRecord record_;
  bool have_header_ = false;
  bool have_previous_ = false;
  int32_t previous_event_ = 0;
  size_t readouts_ = 0;
  int32_t run_ = 0;
  bool has_run_ = false;
};

}  // namespace sdhcal::raw
