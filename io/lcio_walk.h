// Walks every record of an .slcio file and every collection of every event, reading each
// collection's element count from its block header (whatever its type). Used to check the
// reader against files written by LCIO itself, and handy for inspecting a file.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "io/lcio_format.h"

namespace sdhcal::lcio {

/// One collection of one event.
struct CollectionSummary {
  std::string name;
  std::string type;         ///< from the event header ("_References" removed)
  uint32_t flag = 0;
  uint32_t n_elements = 0;  ///< element count from the collection block
};

/// One event: its header and its collections in block order.
struct EventSummary {
  int32_t run = 0;
  int32_t event = 0;
  std::string detector;
  std::vector<CollectionSummary> collections;
};

/// Everything counted in a file.
struct FileSummary {
  std::map<std::string, int> records;         ///< record name -> count
  std::map<uint32_t, int> record_options;     ///< options word -> count
  std::map<uint32_t, int> block_versions;     ///< block version -> count
  std::vector<RunHeader> run_headers;
  std::vector<EventSummary> events;
};

/// Called for every collection block (with the cursor at its first element) so that tests
/// can decode the elements of types they know.
using CollectionVisitor = std::function<void(const EventSummary& event,
                                             const CollectionSummary& collection,
                                             const CollectionHeader& header,
                                             uint32_t version, SioCursor* elements)>;

/// Reads the whole file. Unknown record types are counted and skipped. Every LCEvent record
/// must follow its LCEventHeader and hold one block per listed collection. Throws InputError
/// (file, record index, byte offset) on malformed data.
FileSummary WalkFile(const std::string& path, const CollectionVisitor& visit = nullptr);

}  // namespace sdhcal::lcio
