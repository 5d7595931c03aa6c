// Pieces shared by the HDF5 hit reader and writer (io/hdf5_hit_reader.cc,
// hdf5_hit_writer.cc): dataset names, chunk sizes and an owning handle for HDF5 ids.
#pragma once

#include <hdf5.h>

namespace sdhcal::hdf5 {

inline constexpr const char* kHitColumns[4] = {"/hits/i", "/hits/j", "/hits/k", "/hits/threshold"};
inline constexpr hsize_t kHitChunk = 1 << 18;   // elements per chunk of the hit columns
inline constexpr hsize_t kEventChunk = 1 << 14; // elements per chunk of the event columns

// HDF5 prints its error stack by default; we report errors ourselves.
inline void SilenceHdf5() {
  static bool done = [] {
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

}  // namespace sdhcal::hdf5
