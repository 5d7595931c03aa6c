// Fuzzes the HDF5 reader's validation of offsets, event numbers and hit values. The fuzz
// bytes become the datasets of a structurally valid file (written with the raw HDF5 API,
// not our writer, so that anything can be stored); the reader must read it or throw
// InputError.
#include <hdf5.h>

#include <cstdint>
#include <cstring>
#include <vector>

#include "tests/fuzz/fuzz_file.h"

namespace {

template <typename T>
void Dataset(hid_t file, const char* name, hid_t type, hid_t mem, const std::vector<T>& v) {
  hsize_t n = v.size();
  hid_t space = H5Screate_simple(1, &n, nullptr);
  hid_t d = H5Dcreate2(file, name, type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (n > 0) H5Dwrite(d, mem, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
  H5Dclose(d);
  H5Sclose(space);
}

void StringAttr(hid_t file, const char* name, const char* value) {
  hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, strlen(value));
  hid_t space = H5Screate(H5S_SCALAR);
  hid_t a = H5Acreate2(file, name, type, space, H5P_DEFAULT, H5P_DEFAULT);
  H5Awrite(a, type, value);
  H5Aclose(a);
  H5Sclose(space);
  H5Tclose(type);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 3) return 0;
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  // Layout of the input: n_events, n_offsets - n_events, then offsets (1 byte each, scaled),
  // event-number deltas, and the hit columns from the remaining bytes.
  size_t p = 0;
  const size_t n_events = data[p++] % 32;
  const size_t n_offsets = n_events + (data[p++] % 3);  // usually n_events + 1 ± 1
  std::vector<uint64_t> offsets, events;
  uint64_t ev = 0;
  for (size_t e = 0; e < n_offsets; ++e) offsets.push_back(p < size ? data[p++] : 0);
  for (size_t e = 0; e < n_events; ++e) events.push_back(ev += (p < size ? data[p++] : 1) % 4);
  const size_t n_hits = (size - std::min(p, size)) / 4;
  std::vector<uint8_t> cols[4];
  for (size_t h = 0; h < n_hits; ++h)
    for (int c = 0; c < 4; ++c) cols[c].push_back(data[p++]);

  const std::string path = sdhcal::fuzz::WriteScratch(nullptr, 0, ".h5");
  hid_t file = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (file < 0) return 0;
  StringAttr(file, "format", "sdhcal-hits");
  const int version = 1;
  hid_t space = H5Screate(H5S_SCALAR);
  hid_t a = H5Acreate2(file, "version", H5T_STD_I32LE, space, H5P_DEFAULT, H5P_DEFAULT);
  H5Awrite(a, H5T_NATIVE_INT, &version);
  H5Aclose(a);
  H5Sclose(space);
  H5Gclose(H5Gcreate2(file, "/hits", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
  H5Gclose(H5Gcreate2(file, "/events", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
  const char* names[4] = {"/hits/i", "/hits/j", "/hits/k", "/hits/threshold"};
  for (int c = 0; c < 4; ++c) Dataset(file, names[c], H5T_STD_U8LE, H5T_NATIVE_UINT8, cols[c]);
  Dataset(file, "/events/event", H5T_STD_U64LE, H5T_NATIVE_UINT64, events);
  Dataset(file, "/events/first_hit", H5T_STD_U64LE, H5T_NATIVE_UINT64, offsets);
  H5Fclose(file);

  sdhcal::fuzz::ReadAllEvents(path);
  return 0;
}
