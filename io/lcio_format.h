// LCIO objects inside SIO blocks (docs/FORMAT.md): run and event headers, collection
// headers, parameters, and the CalorimeterHit / SimCalorimeterHit layouts. Every layout rule
// depends on the block version (major << 16 | minor) as in LCIO's SIO handlers.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "io/lcio_sio.h"

namespace sdhcal::lcio {

// Record and block names.
inline constexpr const char* kRunRecord = "LCRunHeader";
inline constexpr const char* kRunBlock = "RunHeader";
inline constexpr const char* kEventHeaderRecord = "LCEventHeader";
inline constexpr const char* kEventHeaderBlock = "EventHeader";
inline constexpr const char* kEventRecord = "LCEvent";
inline constexpr const char* kIndexRecord = "LCIOIndex";
inline constexpr const char* kRandomAccessRecord = "LCIORandomAccess";
inline constexpr uint32_t kRandomAccessRecordBytes = 136;  ///< LCSIO_RANDOMACCESS_SIZE

inline constexpr const char* kCalorimeterHitType = "CalorimeterHit";
inline constexpr const char* kSimCalorimeterHitType = "SimCalorimeterHit";
inline constexpr const char* kSubsetSuffix = "_References";  ///< type suffix of subsets
inline constexpr const char* kCellIdEncodingKey = "CellIDEncoding";

// Collection flag bits.
inline constexpr int kBitSubset = 30;  ///< LCCollection::BITSubset: elements are pointers only
inline constexpr int kRchBitLong = 31;         ///< CalorimeterHit: position stored
inline constexpr int kRchBitId1 = 29;          ///< CalorimeterHit: cellID1 stored
inline constexpr int kRchBitNoPtr = 28;        ///< CalorimeterHit: no pointer tag
inline constexpr int kRchBitTime = 27;         ///< CalorimeterHit: time stored
inline constexpr int kRchBitEnergyError = 26;  ///< CalorimeterHit: energy error stored
inline constexpr int kChBitLong = 31;          ///< SimCalorimeterHit: position stored
inline constexpr int kChBitId1 = 29;           ///< SimCalorimeterHit: cellID1 stored
inline constexpr int kChBitStep = 28;          ///< SimCalorimeterHit: per-step contributions

constexpr bool BitSet(uint32_t flag, int bit) { return (flag >> bit) & 1; }

/// LCParameters: named int, float, double (from v2.17) and string vectors, in file order.
struct Parameters {
  std::vector<std::pair<std::string, std::vector<int32_t>>> ints;
  std::vector<std::pair<std::string, std::vector<float>>> floats;
  std::vector<std::pair<std::string, std::vector<double>>> doubles;
  std::vector<std::pair<std::string, std::vector<std::string>>> strings;
  /// First value of string parameter `key`, or nullptr.
  const std::string* FindString(const std::string& key) const;
};
/// Reads parameters written at block `version` (doubles only when version > 2.16).
Parameters ReadParameters(SioCursor* in, uint32_t version);
/// Writes parameters for block `version`.
void WriteParameters(const Parameters& p, uint32_t version, SioWriter* out);

/// The RunHeader block of an LCRunHeader record.
struct RunHeader {
  int32_t run = 0;
  std::string detector;
  std::string description;
  std::vector<std::string> subdetectors;
  Parameters parameters;  ///< present from v1.2
};
RunHeader ReadRunHeader(SioCursor* in, uint32_t version);
void WriteRunHeader(const RunHeader& h, uint32_t version, SioWriter* out);

/// The EventHeader block of an LCEventHeader record: the event's collections with types.
struct EventHeader {
  int32_t run = 0;
  int32_t event = 0;
  int64_t timestamp = 0;  ///< ns since 1970
  std::string detector;
  std::vector<std::pair<std::string, std::string>> collections;  ///< (name, type)
  Parameters parameters;  ///< present from v1.2
  /// Type of collection `name` (the "_References" suffix of subsets removed), or nullptr.
  const std::string* TypeOf(const std::string& name) const;
};
EventHeader ReadEventHeader(SioCursor* in, uint32_t version);
void WriteEventHeader(const EventHeader& h, uint32_t version, SioWriter* out);

/// The start of every collection block: flag, parameters (from v1.2) and element count.
/// After ReadCollectionHeader the cursor is at the first element.
struct CollectionHeader {
  uint32_t flag = 0;
  Parameters parameters;
  uint32_t n_elements = 0;
  bool subset() const { return BitSet(flag, kBitSubset); }
};
CollectionHeader ReadCollectionHeader(SioCursor* in, uint32_t version);

/// Word layout of one CalorimeterHit for a collection flag and block version:
/// cellID0, cellID1 (bit 29, or always in v0.8), energy, energyError (v > 1.9 and bit 26),
/// time (v > 1.2 and bit 27), position[3] (bit 31), type and rawHit pointer (v > 1.2), and
/// the pointer tag (v > 1.2: unless bit 28; v <= 1.2: only if bit 28).
struct CalorimeterHitLayout {
  CalorimeterHitLayout(uint32_t flag, uint32_t version);
  int words = 0;         ///< 4-byte words per hit
  int cell_id1 = -1;     ///< word index of cellID1, -1 when absent
  int energy = 0;        ///< word index of the energy
  int type = -1;         ///< word index of the type, -1 when absent
  bool subset = false;   ///< a subset collection: one pointer word per element
};

/// One SimCalorimeterHit's identity and energy (the MC contributions are skipped).
struct SimCalorimeterHitData {
  int32_t cell_id0 = 0, cell_id1 = 0;
  float energy = 0;  ///< GeV
};
/// Reads one SimCalorimeterHit (cellID1 if bit 29 or v0.8, position if bit 31, the MC
/// contributions with their step data per bit 28 and version, the pointer tag from v1.1).
SimCalorimeterHitData ReadSimCalorimeterHit(SioCursor* in, uint32_t flag, uint32_t version);

}  // namespace sdhcal::lcio
