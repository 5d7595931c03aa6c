// Fuzzes what another tool may put in an HDF5 hit file around valid data: root attributes of
// any name, type (fixed or variable strings with any padding, integers of 1 to 16 bytes,
// floats of 4, 8 or 16 bytes) and value, and chunks of any size on every column. The reader
// must read the file or throw InputError; when it reads it, the metadata must survive a CSV
// and an HDF5 file of ours unchanged (docs/FORMAT.md, "Round trips"). Anything else is a bug.
#include <hdf5.h>

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "io/hit_io.h"
#include "io/input_error.h"
#include "tests/fuzz/fuzz_file.h"

namespace {

struct Input {
  const uint8_t* data;
  size_t size, p = 0;
  uint8_t Byte() { return p < size ? data[p++] : 0; }
  std::string Bytes(size_t n) {
    n = std::min(n, size - p);
    std::string s(reinterpret_cast<const char*>(data + p), n);
    p += n;
    return s;
  }
};

void Attribute(hid_t file, Input& in) {
  const uint8_t kind = in.Byte();
  std::string name = in.Bytes(in.Byte());
  const std::string value = in.Bytes(in.Byte());
  if (name.empty() || name.find('\0') != std::string::npos || H5Aexists(file, name.c_str()) != 0) {
    return;  // HDF5 cannot name an attribute so: nothing to read
  }
  hid_t type = -1;
  std::vector<char> buf(value.begin(), value.end());
  buf.resize(std::max<size_t>(buf.size(), 16), '\0');
  const char* vlen = nullptr;
  const void* write = buf.data();
  switch (kind % 4) {
    case 0:  // fixed string, any padding
      type = H5Tcopy(H5T_C_S1);
      H5Tset_size(type, std::max<size_t>(1, value.size()));
      H5Tset_strpad(type, static_cast<H5T_str_t>(kind / 4 % 3));
      break;
    case 1:  // variable string (h5py's str)
      type = H5Tcopy(H5T_C_S1);
      H5Tset_size(type, H5T_VARIABLE);
      buf.push_back('\0');
      vlen = buf.data();
      write = &vlen;
      break;
    case 2:  // integer of 1 … 16 bytes, signed or not
      type = H5Tcopy(kind & 4 ? H5T_STD_I8LE : H5T_STD_U8LE);
      H5Tset_size(type, 1 + kind / 8 % 16);
      H5Tset_precision(type, 8 * (1 + kind / 8 % 16));
      break;
    default:  // float of 4, 8 or 16 bytes
      type = H5Tcopy(kind & 4 ? H5T_NATIVE_DOUBLE : kind & 8 ? H5T_NATIVE_LDOUBLE
                                                             : H5T_NATIVE_FLOAT);
      break;
  }
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t a = H5Acreate2(file, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT);
  if (a >= 0) {
    H5Awrite(a, type, write);
    H5Aclose(a);
  }
  H5Sclose(space);
  H5Tclose(type);
}

// Chunk sizes around the reader's limit (4 MiB) and HDF5's cache (1 MiB), and small ones.
hsize_t Chunk(uint8_t b, size_t bytes) {
  const hsize_t limit = (4u << 20) / bytes;
  const hsize_t choices[8] = {1, 3, 1024, (1u << 20) / bytes, limit, limit + 1, 16, 255};
  return choices[b % 8];
}

template <typename T>
void Column(hid_t file, const char* name, hid_t type, const std::vector<T>& v, hsize_t chunk) {
  hsize_t n = v.size(), max = H5S_UNLIMITED;
  const hid_t space = H5Screate_simple(1, &n, &max);
  const hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
  H5Pset_chunk(dcpl, 1, &chunk);
  H5Pset_deflate(dcpl, 1);  // big chunks of a few values cost little to write
  const hid_t d = H5Dcreate2(file, name, type, space, H5P_DEFAULT, dcpl, H5P_DEFAULT);
  if (n > 0) H5Dwrite(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
  H5Dclose(d);
  H5Pclose(dcpl);
  H5Sclose(space);
}

void RoundTrip(const sdhcal::RunMetadata& m, const char* ext, const sdhcal::Geometry& g) {
  const std::string path = sdhcal::fuzz::WriteScratch(nullptr, 0, ext);
  sdhcal::Event e;
  e.run = m.run();
  e.hits.push_back(sdhcal::Hit{1, 2, 3, 1, -1});
  auto w = sdhcal::CreateHitWriter(path, m, false);  // what was read can be written
  w->Write(e);
  w->Close();
  auto r = sdhcal::OpenHitReader(path, g);
  if (r->metadata().entries() != m.entries()) __builtin_trap();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const sdhcal::Geometry geometry;
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  Input in{data, size};
  const uint8_t chunks[6] = {in.Byte(), in.Byte(), in.Byte(), in.Byte(), in.Byte(), in.Byte()};
  const std::string path = sdhcal::fuzz::WriteScratch(nullptr, 0, ".h5");
  const hid_t file = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (file < 0) return 0;
  {
    const hid_t type = H5Tcopy(H5T_C_S1);
    H5Tset_size(type, 11);
    const int version = 1;
    const hid_t space = H5Screate(H5S_SCALAR);
    const hid_t f = H5Acreate2(file, "format", type, space, H5P_DEFAULT, H5P_DEFAULT);
    H5Awrite(f, type, "sdhcal-hits");
    const hid_t v = H5Acreate2(file, "version", H5T_STD_I32LE, space, H5P_DEFAULT, H5P_DEFAULT);
    H5Awrite(v, H5T_NATIVE_INT, &version);
    H5Aclose(f);
    H5Aclose(v);
    H5Sclose(space);
    H5Tclose(type);
  }
  while (in.p < in.size) Attribute(file, in);
  H5Gclose(H5Gcreate2(file, "/hits", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
  H5Gclose(H5Gcreate2(file, "/events", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
  const std::vector<uint8_t> i = {1, 2, 3}, j = {4, 4, 4}, k = {0, 0, 1}, t = {1, 2, 3};
  Column(file, "/hits/i", H5T_STD_U8LE, i, Chunk(chunks[0], 1));
  Column(file, "/hits/j", H5T_STD_U8LE, j, Chunk(chunks[1], 1));
  Column(file, "/hits/k", H5T_STD_U8LE, k, Chunk(chunks[2], 1));
  Column(file, "/hits/threshold", H5T_STD_U8LE, t, Chunk(chunks[3], 1));
  Column(file, "/events/event", H5T_STD_U64LE, std::vector<uint64_t>{0, 5},
         Chunk(chunks[4], 8));
  Column(file, "/events/first_hit", H5T_STD_U64LE, std::vector<uint64_t>{0, 2, 3},
         Chunk(chunks[5], 8));
  H5Fclose(file);

  sdhcal::RunMetadata metadata;
  try {
    auto reader = sdhcal::OpenHitReader(path, geometry);
    sdhcal::Event e;
    while (reader->Next(&e)) {
    }
    metadata = reader->metadata();
  } catch (const sdhcal::InputError& e) {
    sdhcal::fuzz::RequirePrintableMessage(e);
    return 0;
  }
  RoundTrip(metadata, ".csv", geometry);
  RoundTrip(metadata, ".h5", geometry);
  return 0;
}
