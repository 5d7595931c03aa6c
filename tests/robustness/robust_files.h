// Input files for the robustness tests: valid files of every format, and the raw HDF5
// surgery used to break them. Everything is generated; nothing is read from elsewhere.
#pragma once

#include <hdf5.h>
#include <gtest/gtest.h>
#include <sys/resource.h>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "calib/constants.h"
#include "io/hit_io.h"
#include "io/truth_csv.h"
#include "tests/test_files.h"

namespace sdhcal::robust {

namespace fs = std::filesystem;

inline const std::string kHitsHeader = "event,i,j,k,threshold\n";
inline const std::string kFeaturesHeader =
    "run,event,particle,energy_gev,nhit,n1,n2,n3,nht,nht1,nht2,nht3,ntracks,shower_start\n";

/// The first bytes of a PNG image followed by pseudo-random bytes: "a file that is not ours".
inline std::string BinaryJunk(size_t n = 4096) {
  std::string s = "\x89PNG\r\n\x1a\n";
  uint64_t x = 0x9e3779b97f4a7c15ull;
  while (s.size() < n) {
    x ^= x << 13;
    x ^= x >> 7;
    x ^= x << 17;
    s.push_back(static_cast<char>(x >> 56));
  }
  return s;
}

/// Events 0 … n-1 with `hits` distinct pads each (layer e % 48, a row of pads).
inline std::vector<Event> SmallEvents(int n, int hits = 3) {
  std::vector<Event> events(n);
  for (int e = 0; e < n; ++e) {
    events[e].run = 7;
    events[e].event = static_cast<uint64_t>(e);
    for (int h = 0; h < hits; ++h) {
      events[e].hits.push_back(Hit{static_cast<uint8_t>(h % 96), static_cast<uint8_t>(h / 96),
                                   static_cast<uint8_t>(e % 48), 1, -1});
    }
  }
  return events;
}

inline RunMetadata Metadata() {
  RunMetadata m;
  m.Set("run", "7");
  m.Set("particle", "pi-");
  m.Set("energy_gev", "10");
  return m;
}

/// Writes `events` with our writer (format by extension).
inline void WriteHits(const fs::path& path, const std::vector<Event>& events,
                      bool with_segment = false, const RunMetadata& meta = Metadata()) {
  auto w = CreateHitWriter(path.string(), meta, with_segment);
  for (const Event& e : events) w->Write(e);
  w->Close();
}

inline std::string GoodFeaturesCsv(int rows = 20) {
  std::string s = kFeaturesHeader;
  for (int r = 0; r < rows; ++r) {
    s += "7," + std::to_string(r) + ",pi-,10,100,60,30,10,0,0,0,0,1,5\n";
  }
  return s;
}

/// A valid constants JSON of `model` (all parameters 0.01 GeV/hit).
inline std::string ConstantsText(calib::EnergyModel model) {
  calib::CalibrationConstants c;
  c.model = model;
  c.names = calib::ParameterNames(model);
  const size_t n = c.names.size();
  c.values.assign(n, 0.01);
  c.errors.assign(n, 0.001);
  c.covariance.assign(n * n, 0.0);
  for (size_t k = 0; k < n; ++k) c.covariance[k * n + k] = 1e-6;
  c.ndf = 100;
  c.chi2 = 90;
  return calib::ConstantsToJsonText(c);
}

// ---- HDF5 surgery on a file written by our writer.

inline void H5Edit(const fs::path& path, const std::function<void(hid_t)>& edit) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  ASSERT_GE(f, 0) << path;
  edit(f);
  H5Fclose(f);
}

/// Replaces dataset `name` by a 1-D dataset of `file_type` holding `values`.
template <typename T>
void ReplaceDataset(hid_t f, const char* name, hid_t file_type, hid_t mem_type,
                    const std::vector<T>& values) {
  H5Ldelete(f, name, H5P_DEFAULT);
  hsize_t n = values.size();
  const hid_t space = H5Screate_simple(1, &n, nullptr);
  const hid_t d =
      H5Dcreate2(f, name, file_type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (n > 0) H5Dwrite(d, mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data());
  H5Dclose(d);
  H5Sclose(space);
}

/// Replaces dataset `name` by a chunked uint8 dataset of `n` entries, none written (HDF5
/// returns the fill value 0): a tiny file that claims a huge column.
inline void SparseU8Dataset(hid_t f, const char* name, hsize_t n) {
  H5Ldelete(f, name, H5P_DEFAULT);
  hsize_t max = H5S_UNLIMITED, chunk = 1 << 16;
  const hid_t space = H5Screate_simple(1, &n, &max);
  const hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
  H5Pset_chunk(dcpl, 1, &chunk);
  const hid_t d = H5Dcreate2(f, name, H5T_STD_U8LE, space, H5P_DEFAULT, dcpl, H5P_DEFAULT);
  H5Dclose(d);
  H5Pclose(dcpl);
  H5Sclose(space);
}

inline void StringAttribute(hid_t f, const char* name, const std::string& value) {
  H5Adelete(f, name);
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, value.size());
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t a = H5Acreate2(f, name, type, space, H5P_DEFAULT, H5P_DEFAULT);
  H5Awrite(a, type, value.data());
  H5Aclose(a);
  H5Sclose(space);
  H5Tclose(type);
}

// ---- running the tool

/// Result of one run of the sdhcal binary.
struct RunResult {
  int status = -1;       ///< exit code, or 128 + signal
  std::string output;    ///< stdout + stderr
  double seconds = 0;    ///< wall time
};

/// Runs `sdhcal ARGS` under `timeout` (killed after `limit_s` seconds: status 124 or 137).
inline RunResult RunSdhcal(const std::string& args, int limit_s = 60) {
  RunResult r;
  const auto t0 = std::chrono::steady_clock::now();
  r.status = testing::RunCommand("timeout -k 5 " + std::to_string(limit_s) + " " +
                                     sdhcal::testing::SdhcalCommand(args),
                                 &r.output);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

/// False in an AddressSanitizer build: its shadow memory and its quarantine of freed blocks
/// (up to 256 MiB) count in every process's peak RSS, and it reserves terabytes of address
/// space, so memory bounds and `ulimit -v` measure the sanitizer, not the tool.
#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool kMemoryIsTheTools = false;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
inline constexpr bool kMemoryIsTheTools = false;
#else
inline constexpr bool kMemoryIsTheTools = true;
#endif
#else
inline constexpr bool kMemoryIsTheTools = true;
#endif

/// Largest resident set (MiB) of any child process waited for so far.
inline double MaxChildRssMiB() {
  rusage u{};
  getrusage(RUSAGE_CHILDREN, &u);
  return u.ru_maxrss / 1024.0;
}

/// True when `output` holds a sanitizer report or another sign of a crash.
inline bool LooksLikeACrash(const std::string& output) {
  for (const char* s : {"Sanitizer", "runtime error:", "Segmentation", "terminate called",
                        "Aborted", "core dumped", "std::bad_alloc"}) {
    if (output.find(s) != std::string::npos) return true;
  }
  return false;
}

}  // namespace sdhcal::robust
