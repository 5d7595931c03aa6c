#include "io/lcio_format.h"

#include <bit>

namespace sdhcal::lcio {
namespace {

constexpr uint32_t kParametersSince = Version(1, 1);  // present when version > 1.1
constexpr uint32_t kDoublesSince = Version(2, 16);    // present when version > 2.16

template <typename T, typename ReadOne>
void ReadVectors(SioCursor* in, std::vector<std::pair<std::string, std::vector<T>>>* out,
                 ReadOne read_one, const char* what) {
  const uint32_t n = in->Count(what, 8);
  out->reserve(n);
  for (uint32_t p = 0; p < n; ++p) {
    std::string key = in->String();
    const uint32_t m = in->Count("parameter value count", 4);
    std::vector<T> values;
    values.reserve(m);
    for (uint32_t v = 0; v < m; ++v) values.push_back(read_one(in));
    out->emplace_back(std::move(key), std::move(values));
  }
}

}  // namespace

const std::string* Parameters::FindString(const std::string& key) const {
  for (const auto& [k, v] : strings) {
    if (k == key && !v.empty()) return &v.front();
  }
  return nullptr;
}

Parameters ReadParameters(SioCursor* in, uint32_t version) {
  Parameters p;
  ReadVectors(in, &p.ints, [](SioCursor* c) { return c->I32(); }, "int parameter count");
  ReadVectors(in, &p.floats, [](SioCursor* c) { return c->F32(); }, "float parameter count");
  if (version > kDoublesSince) {
    ReadVectors(in, &p.doubles, [](SioCursor* c) { return c->F64(); },
                "double parameter count");
  }
  ReadVectors(in, &p.strings, [](SioCursor* c) { return c->String(); },
              "string parameter count");
  return p;
}

void WriteParameters(const Parameters& p, uint32_t version, SioWriter* out) {
  out->U32(static_cast<uint32_t>(p.ints.size()));
  for (const auto& [k, v] : p.ints) {
    out->String(k);
    out->U32(static_cast<uint32_t>(v.size()));
    for (int32_t x : v) out->I32(x);
  }
  out->U32(static_cast<uint32_t>(p.floats.size()));
  for (const auto& [k, v] : p.floats) {
    out->String(k);
    out->U32(static_cast<uint32_t>(v.size()));
    for (float x : v) out->F32(x);
  }
  if (version > kDoublesSince) {
    out->U32(static_cast<uint32_t>(p.doubles.size()));
    for (const auto& [k, v] : p.doubles) {
      out->String(k);
      out->U32(static_cast<uint32_t>(v.size()));
      for (double x : v) out->U64(std::bit_cast<uint64_t>(x));
    }
  }
  out->U32(static_cast<uint32_t>(p.strings.size()));
  for (const auto& [k, v] : p.strings) {
    out->String(k);
    out->U32(static_cast<uint32_t>(v.size()));
    for (const std::string& x : v) out->String(x);
  }
}

RunHeader ReadRunHeader(SioCursor* in, uint32_t version) {
  RunHeader h;
  h.run = in->I32();
  h.detector = in->String();
  h.description = in->String();
  const uint32_t n = in->Count("subdetector count", 4);
  for (uint32_t s = 0; s < n; ++s) h.subdetectors.push_back(in->String());
  if (version > kParametersSince) h.parameters = ReadParameters(in, version);
  return h;
}

void WriteRunHeader(const RunHeader& h, uint32_t version, SioWriter* out) {
  out->I32(h.run);
  out->String(h.detector);
  out->String(h.description);
  out->U32(static_cast<uint32_t>(h.subdetectors.size()));
  for (const std::string& s : h.subdetectors) out->String(s);
  if (version > kParametersSince) WriteParameters(h.parameters, version, out);
}

const std::string* EventHeader::TypeOf(const std::string& name) const {
  for (const auto& [n, t] : collections) {
    if (n == name) return &t;
  }
  return nullptr;
}

EventHeader ReadEventHeader(SioCursor* in, uint32_t version) {
  EventHeader h;
  h.run = in->I32();
  h.event = in->I32();
  h.timestamp = in->I64();
  h.detector = in->String();
  const uint32_t n = in->Count("collection count", 8);
  h.collections.reserve(n);
  const std::string suffix = kSubsetSuffix;
  for (uint32_t c = 0; c < n; ++c) {
    std::string name = in->String();
    std::string type = in->String();
    if (type.size() > suffix.size() &&
        type.compare(type.size() - suffix.size(), suffix.size(), suffix) == 0) {
      type.resize(type.size() - suffix.size());
    }
    h.collections.emplace_back(std::move(name), std::move(type));
  }
  if (version > kParametersSince) h.parameters = ReadParameters(in, version);
  return h;
}

void WriteEventHeader(const EventHeader& h, uint32_t version, SioWriter* out) {
  out->I32(h.run);
  out->I32(h.event);
  out->I64(h.timestamp);
  out->String(h.detector);
  out->U32(static_cast<uint32_t>(h.collections.size()));
  for (const auto& [name, type] : h.collections) {
    out->String(name);
    out->String(type);
  }
  if (version > kParametersSince) WriteParameters(h.parameters, version, out);
}

CollectionHeader ReadCollectionHeader(SioCursor* in, uint32_t version) {
  CollectionHeader h;
  h.flag = in->U32();
  if (version > kParametersSince) h.parameters = ReadParameters(in, version);
  h.n_elements = in->Count("element count", 4);
  return h;
}

CalorimeterHitLayout::CalorimeterHitLayout(uint32_t flag, uint32_t version) {
  subset = BitSet(flag, kBitSubset);
  if (subset) {
    words = 1;
    return;
  }
  const bool v08 = (version >> 16) == 0 && (version & 0xffff) == 8;
  const bool after_1_2 = version > Version(1, 2);
  int w = 1;  // cellID0
  if (BitSet(flag, kRchBitId1) || v08) cell_id1 = w++;
  energy = w++;
  if (version > Version(1, 9) && BitSet(flag, kRchBitEnergyError)) ++w;
  if (after_1_2 && BitSet(flag, kRchBitTime)) ++w;
  if (BitSet(flag, kRchBitLong)) w += 3;
  if (after_1_2) {
    type = w;
    w += 2;  // type, rawHit pointer
  }
  const bool ptag = after_1_2 ? !BitSet(flag, kRchBitNoPtr) : BitSet(flag, kRchBitNoPtr);
  if (ptag) ++w;
  words = w;
}

SimCalorimeterHitData ReadSimCalorimeterHit(SioCursor* in, uint32_t flag, uint32_t version) {
  SimCalorimeterHitData hit;
  const bool v08 = (version >> 16) == 0 && (version & 0xffff) == 8;
  hit.cell_id0 = in->I32();
  if (BitSet(flag, kChBitId1) || v08) hit.cell_id1 = in->I32();
  hit.energy = in->F32();
  if (BitSet(flag, kChBitLong)) in->SkipWords(3);
  const uint32_t n_contributions = in->Count("MC contribution count", 12);
  for (uint32_t c = 0; c < n_contributions; ++c) {
    in->SkipWords(3);  // particle pointer, energy, time
    if (BitSet(flag, kChBitStep)) {
      if (version > Version(2, 10)) in->SkipWords(1);  // step length
      in->SkipWords(1);                                // PDG
      if (version > Version(1, 51)) in->SkipWords(3);  // step position
    }
  }
  if (version > Version(1, 0)) in->SkipWords(1);  // pointer tag
  return hit;
}

}  // namespace sdhcal::lcio
