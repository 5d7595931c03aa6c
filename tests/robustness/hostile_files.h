// Hostile but well-formed files for the round-two robustness tests (issue 16, classes 5-7):
// HDF5 attributes of any type, re-chunked datasets, and .slcio files built record by record
// with the library's own SIO/LCIO encoders (so that any parameter, type word or record size
// can be stored, which our writer refuses).
#pragma once

#include <hdf5.h>
#include <gtest/gtest.h>
#include <zlib.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "io/lcio_cellid.h"
#include "io/lcio_format.h"
#include "io/lcio_hits.h"
#include "io/lcio_sio.h"

namespace sdhcal::hostile {

namespace fs = std::filesystem;

// ---- HDF5

/// Replaces root attribute `name` by a scalar of `file_type` holding *value (as `mem_type`).
inline void ScalarAttribute(hid_t f, const std::string& name, hid_t file_type, hid_t mem_type,
                            const void* value) {
  if (H5Aexists(f, name.c_str()) > 0) H5Adelete(f, name.c_str());
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t a = H5Acreate2(f, name.c_str(), file_type, space, H5P_DEFAULT, H5P_DEFAULT);
  ASSERT_GE(a, 0) << name;
  H5Awrite(a, mem_type, value);
  H5Aclose(a);
  H5Sclose(space);
}

/// A fixed-length string attribute of exactly `bytes` (NUL bytes included), padded `pad`.
inline void FixedStringAttribute(hid_t f, const std::string& name, const std::string& bytes,
                                 H5T_str_t pad = H5T_STR_NULLPAD) {
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, bytes.empty() ? 1 : bytes.size());
  H5Tset_strpad(type, pad);
  std::string buf = bytes.empty() ? std::string(1, '\0') : bytes;
  ScalarAttribute(f, name, type, type, buf.data());
  H5Tclose(type);
}

/// A variable-length string attribute (as h5py writes Python str).
inline void VlenStringAttribute(hid_t f, const std::string& name, const std::string& value) {
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, H5T_VARIABLE);
  const char* p = value.c_str();
  ScalarAttribute(f, name, type, type, &p);
  H5Tclose(type);
}

/// Rewrites 1-D dataset `name` with chunks of `chunk` entries (gzip at `gzip_level`, 0: none),
/// the values unchanged: a valid file whose chunks are as large as another tool may make them.
inline void Rechunk(hid_t f, const char* name, hsize_t chunk, int gzip_level = 6) {
  const hid_t d = H5Dopen2(f, name, H5P_DEFAULT);
  ASSERT_GE(d, 0) << name;
  const hid_t type = H5Dget_type(d);
  const hid_t space = H5Dget_space(d);
  hsize_t n = 0;
  H5Sget_simple_extent_dims(space, &n, nullptr);
  std::vector<char> data(n * H5Tget_size(type) + 1);
  if (n > 0) H5Dread(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data());
  H5Dclose(d);
  H5Ldelete(f, name, H5P_DEFAULT);
  hsize_t max = H5S_UNLIMITED;
  const hid_t new_space = H5Screate_simple(1, &n, &max);
  const hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
  H5Pset_chunk(dcpl, 1, &chunk);
  if (gzip_level > 0) H5Pset_deflate(dcpl, gzip_level);
  const hid_t nd = H5Dcreate2(f, name, type, new_space, H5P_DEFAULT, dcpl, H5P_DEFAULT);
  ASSERT_GE(nd, 0) << name;
  if (n > 0) H5Dwrite(nd, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data());
  H5Dclose(nd);
  H5Pclose(dcpl);
  H5Sclose(new_space);
  H5Sclose(space);
  H5Tclose(type);
}

// ---- .slcio

struct CraftedHit {
  uint8_t i = 0, j = 0, k = 0;
  float energy = 1;  ///< the threshold
  int32_t type = 0;  ///< the truth segment in our files
};
struct CraftedEvent {
  int32_t event = 0;
  std::vector<CraftedHit> hits;
};

/// Appends one record to *out (compressed like ours).
inline void AddRecord(const char* name, lcio::SioWriter* body, std::vector<uint8_t>* out) {
  lcio::AppendRecord(name, body->bytes(), true, out);
  body->clear();
}

/// An .slcio file laid out as our writer lays it out, but with any run-header string
/// parameters (repeats allowed, in order) and any hit type words. `segments` adds our
/// SDHCAL_SEGMENT_IN_TYPE=1 marker; `run_padding` bytes of zeros in a block of their own
/// (which readers skip) make the run-header record as large as wanted.
inline void WriteCraftedSlcio(const fs::path& path,
                              const std::vector<std::pair<std::string, std::string>>& params,
                              const std::vector<CraftedEvent>& events, bool segments = true,
                              int32_t run = 7, uint32_t run_padding = 0) {
  const uint32_t v = kLcioWriteVersion;
  std::vector<uint8_t> out;
  lcio::SioWriter body;
  lcio::RunHeader rh;
  rh.run = run;
  rh.detector = "SDHCAL";
  for (const auto& [k, value] : params) rh.parameters.strings.push_back({k, {value}});
  if (segments) rh.parameters.strings.push_back({kLcioSegmentParameter, {"1"}});
  body.BeginBlock(lcio::kRunBlock, v);
  lcio::WriteRunHeader(rh, v, &body);
  body.EndBlock();
  if (run_padding > 0) {
    body.BeginBlock("Padding", v);
    body.bytes().resize(body.bytes().size() + run_padding, 0);
    body.EndBlock();
  }
  AddRecord(lcio::kRunRecord, &body, &out);
  const lcio::PadDecoder decoder(lcio::CellIdEncoding::Parse(lcio::kSdhcalCellIdEncoding));
  for (const CraftedEvent& e : events) {
    lcio::EventHeader eh;
    eh.run = run;
    eh.event = e.event;
    eh.detector = "SDHCAL";
    eh.collections.push_back({"SDHCAL_HIT", lcio::kCalorimeterHitType});
    body.BeginBlock(lcio::kEventHeaderBlock, v);
    lcio::WriteEventHeader(eh, v, &body);
    body.EndBlock();
    AddRecord(lcio::kEventHeaderRecord, &body, &out);
    body.BeginBlock("SDHCAL_HIT", v);
    body.U32(uint32_t{1} << lcio::kRchBitNoPtr);
    lcio::Parameters p;
    p.strings.push_back({lcio::kCellIdEncodingKey, {lcio::kSdhcalCellIdEncoding}});
    lcio::WriteParameters(p, v, &body);
    body.U32(static_cast<uint32_t>(e.hits.size()));
    for (const CraftedHit& h : e.hits) {
      body.U32(static_cast<uint32_t>(decoder.Encode(h.i, h.j, h.k)));
      body.F32(h.energy);
      body.I32(h.type);
      body.U32(0);
    }
    body.EndBlock();
    AddRecord(lcio::kEventRecord, &body, &out);
  }
  std::ofstream(path, std::ios::binary)
      .write(reinterpret_cast<const char*>(out.data()), static_cast<std::streamsize>(out.size()));
}

// Deflates `n` zeros with a full flush at the end: the dictionary is reset, so the bytes do
// not depend on what came before and can be repeated.
inline std::vector<uint8_t> DeflateZeros(uInt n) {
  z_stream z{};
  EXPECT_EQ(deflateInit(&z, Z_BEST_COMPRESSION), Z_OK);
  std::vector<uint8_t> in(n, 0), out(deflateBound(&z, n) + 64);
  z.next_in = in.data();
  z.avail_in = n;
  z.next_out = out.data();
  z.avail_out = static_cast<uInt>(out.size());
  EXPECT_EQ(deflate(&z, Z_FULL_FLUSH), Z_OK);
  const size_t used = out.size() - z.avail_out;
  deflateEnd(&z);
  if (used < 2) return {};
  return std::vector<uint8_t>(out.data() + 2, out.data() + used);  // without the zlib header
}

/// A one-record .slcio file: record `name` whose body is `zeros` zero bytes, deflated as
/// zlib does it at its best (1028:1): a valid record, only its size is hostile. The
/// deflate stream is assembled from one flushed 1 MiB block repeated, so that writing it
/// does not take a deflate of the whole body.
inline void WriteZeroRecord(const fs::path& path, const char* name, uint32_t zeros) {
  constexpr uInt kBlock = 1 << 20;
  const std::vector<uint8_t> block = DeflateZeros(kBlock);
  std::vector<uint8_t> packed = {0x78, 0xda};  // zlib header, best compression
  for (uint32_t n = 0; n < zeros / kBlock; ++n) {
    packed.insert(packed.end(), block.begin(), block.end());
  }
  if (zeros % kBlock) {
    const std::vector<uint8_t> rest = DeflateZeros(zeros % kBlock);
    packed.insert(packed.end(), rest.begin(), rest.end());
  }
  const uint32_t adler = (zeros % 65521u) << 16 | 1u;  // Adler-32 of zeros: A = 1, B = n
  for (uint8_t b : {uint8_t{0x03}, uint8_t{0x00}, uint8_t(adler >> 24), uint8_t(adler >> 16),
                    uint8_t(adler >> 8), uint8_t(adler)}) {
    packed.push_back(b);  // an empty final block, then the checksum
  }
  lcio::SioWriter head;
  const uint32_t name_bytes = static_cast<uint32_t>(std::strlen(name));
  head.U32(24 + (name_bytes + 3) / 4 * 4);
  head.U32(lcio::kRecordMarker);
  head.U32(lcio::kCompressedOption);
  head.U32(static_cast<uint32_t>(packed.size()));
  head.U32(zeros);
  head.String(name);  // name length + name, padded: the rest of the record header
  std::vector<uint8_t> out = head.bytes();
  out.insert(out.end(), packed.begin(), packed.end());
  out.resize((out.size() + 3) / 4 * 4, 0);
  std::ofstream(path, std::ios::binary)
      .write(reinterpret_cast<const char*>(out.data()), static_cast<std::streamsize>(out.size()));
}

}  // namespace sdhcal::hostile
