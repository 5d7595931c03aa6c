// Pieces shared by the HDF5 hit reader and writer (io/hdf5_hit_reader.cc,
// hdf5_hit_writer.cc, hdf5_attributes.cc): dataset names, chunk sizes, an owning handle for
// HDF5 ids and the root attributes.
#pragma once

#include <hdf5.h>

#include <string>

#include "core/event.h"

namespace sdhcal::hdf5 {

inline constexpr const char* kHitColumns[4] = {"/hits/i", "/hits/j", "/hits/k", "/hits/threshold"};
inline constexpr hsize_t kHitChunk = 1 << 18;   // elements per chunk of the hit columns
inline constexpr hsize_t kEventChunk = 1 << 14; // elements per chunk of the event columns
/// Largest chunk the reader accepts, in bytes (docs/ROBUSTNESS.md). HDF5 inflates a whole
/// chunk to read any part of it, so the chunk size, not the file size, sets the memory: a
/// 2.2 MB file with 2^29-entry gzip chunks cost 543 MB. Ours are at most 1 MiB (2^18 int32
/// segments), as are h5py's automatic chunks.
inline constexpr size_t kMaxChunkBytes = 4 << 20;

// HDF5 prints its error stack by default; we report errors ourselves. Called before any
// other HDF5 function (the reader and the writer start with it), it also tells HDF5 not to
// close what is still open at exit (H5dont_atexit): a file whose last flush failed (a full
// disk, EFBIG) cannot be closed, and HDF5's exit handler, closing it again, crashed in
// H5F__close_cb (issue 35). The toolkit closes every object itself (the writer in order:
// datasets, then the file), so nothing is left to the exit handler but such a file, whose
// temporary name is already removed.
inline void SilenceHdf5() {
  static bool done = [] {
    H5dont_atexit();
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    return true;
  }();
  (void)done;
}

// Closes an HDF5 identifier with the matching function when it goes out of scope.
class Handle {
 public:
  Handle() = default;
  Handle(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
  ~Handle() { Reset(); }
  Handle(Handle&& o) noexcept : id_(o.id_), close_(o.close_) { o.id_ = -1; }
  Handle& operator=(Handle&& o) noexcept {
    Reset();
    id_ = o.id_;
    close_ = o.close_;
    o.id_ = -1;
    return *this;
  }
  void Reset() {
    if (id_ >= 0 && close_) close_(id_);
    id_ = -1;
  }
  /// Gives up ownership without closing.
  hid_t Release() {
    const hid_t id = id_;
    id_ = -1;
    return id;
  }
  hid_t get() const { return id_; }
  bool ok() const { return id_ >= 0; }

 private:
  hid_t id_ = -1;
  herr_t (*close_)(hid_t) = nullptr;
};

/// The root attributes: `format`, `version` (as text) and the rest as run metadata in
/// creation order (name order when the file does not track it).
struct RootAttributes {
  std::string format, version;
  RunMetadata metadata;
};
/// Reads every root attribute exactly: strings (cut at their padding), integers of up to 64
/// bits (signed or not) and floats of up to 64 bits as decimal text. Other types are skipped.
/// Throws InputError "PATH: attribute /NAME: reason" for an array, a wider number, a NUL
/// byte or a metadata rule (RunMetadata::AddFromFile).
RootAttributes ReadRootAttributes(hid_t file, const std::string& path);

}  // namespace sdhcal::hdf5
