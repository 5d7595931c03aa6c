#include "io/hdf5_hits.h"

#include <array>
#include <cerrno>
#include <cstring>
#include <vector>

#include "io/atomic_file.h"
#include "io/hdf5_common.h"
#include "io/hit_checks.h"
#include "io/input_error.h"

namespace sdhcal {
namespace {

using hdf5::Handle;
using hdf5::kEventChunk;
using hdf5::kHitChunk;
using hdf5::kHitColumns;
using hdf5::SilenceHdf5;

// ---------------------------------------------------------------- writer

// An extendible 1-D dataset with an append buffer.
template <typename T>
class AppendColumn {
 public:
  AppendColumn() = default;
  AppendColumn(hid_t parent, const char* name, hid_t file_type, hid_t mem_type, hsize_t chunk,
               const std::string& final_path)
      : mem_type_(mem_type), chunk_(chunk), name_(name), final_path_(final_path) {
    hsize_t zero = 0, unlimited = H5S_UNLIMITED;
    Handle space(H5Screate_simple(1, &zero, &unlimited), H5Sclose);
    Handle dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
    H5Pset_chunk(dcpl.get(), 1, &chunk_);
    H5Pset_obj_track_times(dcpl.get(), false);  // no timestamps: the same events, the same bytes
    dataset_ = Handle(H5Dcreate2(parent, name, file_type, space.get(), H5P_DEFAULT, dcpl.get(),
                                 H5P_DEFAULT),
                      H5Dclose);
    if (!dataset_.ok()) Fail("cannot create");
    buffer_.reserve(chunk_);
  }
  void Push(T v) {
    buffer_.push_back(v);
    if (buffer_.size() >= chunk_) Flush();
  }
  void Flush() {
    if (buffer_.empty()) return;
    hsize_t count = buffer_.size(), new_size = size_ + count;
    if (H5Dset_extent(dataset_.get(), &new_size) < 0) Fail("cannot extend");
    Handle file_space(H5Dget_space(dataset_.get()), H5Sclose);
    Handle mem_space(H5Screate_simple(1, &count, nullptr), H5Sclose);
    H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, &size_, nullptr, &count, nullptr);
    errno = 0;
    if (H5Dwrite(dataset_.get(), mem_type_, mem_space.get(), file_space.get(), H5P_DEFAULT,
                 buffer_.data()) < 0) {
      // HDF5's file driver leaves the system's reason in errno (ENOSPC, EFBIG).
      Fail(errno != 0 ? "write failed: " + std::string(std::strerror(errno))
                      : std::string("write failed (disk full?)"));
    }
    size_ = new_size;
    buffer_.clear();
  }
  void Close() { dataset_.Reset(); }

 private:
  [[noreturn]] void Fail(const std::string& what) const {
    throw OutputError(final_path_ + ": dataset " + name_ + ": " + what);
  }
  Handle dataset_;
  hid_t mem_type_ = -1;
  hsize_t chunk_ = 0, size_ = 0;
  std::string name_, final_path_;
  std::vector<T> buffer_;
};

class Hdf5HitWriter final : public HitWriter {
 public:
  Hdf5HitWriter(const std::string& path, const RunMetadata& metadata, bool with_segment,
                bool with_time)
      : final_path_(path),
        temp_path_(MakeTempPath(path)),
        with_segment_(with_segment),
        with_time_(with_time),
        checks_(path, with_segment, Checked(path, metadata), with_time) {
    SilenceHdf5();
    try {
      Handle fcpl(H5Pcreate(H5P_FILE_CREATE), H5Pclose);
      H5Pset_attr_creation_order(fcpl.get(), H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED);
      // HDF5 stamps every object header with its creation time by default, so two runs on
      // the same input differed in a few bytes; without the times the file is a function of
      // its content alone.
      H5Pset_obj_track_times(fcpl.get(), false);
      file_ = Handle(H5Fcreate(temp_path_.c_str(), H5F_ACC_TRUNC, fcpl.get(), H5P_DEFAULT),
                     H5Fclose);
      if (!file_.ok()) throw OutputError(path + ": cannot create HDF5 output");
      WriteStringAttribute("format", "sdhcal-hits");
      const int version = kHdf5FormatVersion;
      Handle space(H5Screate(H5S_SCALAR), H5Sclose);
      Handle attr(H5Acreate2(file_.get(), "version", H5T_STD_I32LE, space.get(), H5P_DEFAULT,
                             H5P_DEFAULT),
                  H5Aclose);
      H5Awrite(attr.get(), H5T_NATIVE_INT, &version);
      for (const auto& [k, v] : metadata.entries()) WriteStringAttribute(k, v);
      Handle gcpl(H5Pcreate(H5P_GROUP_CREATE), H5Pclose);
      H5Pset_obj_track_times(gcpl.get(), false);
      Handle hits(H5Gcreate2(file_.get(), "/hits", H5P_DEFAULT, gcpl.get(), H5P_DEFAULT),
                  H5Gclose);
      Handle events(H5Gcreate2(file_.get(), "/events", H5P_DEFAULT, gcpl.get(), H5P_DEFAULT),
                    H5Gclose);
      for (int c = 0; c < 4; ++c) {
        cols_[c] = AppendColumn<uint8_t>(file_.get(), kHitColumns[c], H5T_STD_U8LE,
                                         H5T_NATIVE_UINT8, kHitChunk, path);
      }
      if (with_segment_) {
        segment_ = AppendColumn<int32_t>(file_.get(), "/hits/segment", H5T_STD_I32LE,
                                         H5T_NATIVE_INT32, kHitChunk, path);
      }
      events_ = AppendColumn<uint64_t>(file_.get(), "/events/event", H5T_STD_U64LE,
                                       H5T_NATIVE_UINT64, kEventChunk, path);
      first_hit_ = AppendColumn<uint64_t>(file_.get(), "/events/first_hit", H5T_STD_U64LE,
                                          H5T_NATIVE_UINT64, kEventChunk, path);
      first_hit_.Push(0);
      if (with_time_) {
        time_ = AppendColumn<int64_t>(file_.get(), "/events/time_ns", H5T_STD_I64LE,
                                      H5T_NATIVE_INT64, kEventChunk, path);
      }
    } catch (...) {
      Abandon();
      throw;
    }
  }

  ~Hdf5HitWriter() override {
    if (!closed_) Abandon();
  }

  void Write(const Event& event) override {
    checks_.Check(event);
    for (const Hit& h : event.hits) {
      cols_[0].Push(h.i);
      cols_[1].Push(h.j);
      cols_[2].Push(h.k);
      cols_[3].Push(h.threshold);
      if (with_segment_) segment_.Push(h.segment);
    }
    n_hits_ += event.hits.size();
    events_.Push(event.event);
    first_hit_.Push(n_hits_);
    if (with_time_) time_.Push(*event.time_ns);
  }

  void Close() override {
    for (auto& c : cols_) c.Flush();
    if (with_segment_) segment_.Flush();
    events_.Flush();
    first_hit_.Flush();
    if (with_time_) time_.Flush();
    for (auto& c : cols_) c.Close();
    segment_.Close();
    events_.Close();
    first_hit_.Close();
    time_.Close();
    errno = 0;
    if (H5Fclose(file_.Release()) < 0) {
      // The file stays open in HDF5 (its flush failed): not closed again, here or at exit
      // (SilenceHdf5); the destructor removes the temporary file.
      throw OutputError(final_path_ + ": closing the HDF5 file failed: " +
                        (errno != 0 ? std::string(std::strerror(errno)) : "disk full?"));
    }
    CommitTempPath(temp_path_, final_path_);
    closed_ = true;
  }

 private:
  // The run of the metadata, after the checks every writer makes (the temporary path is
  // dropped when they throw, before the file exists).
  int64_t Checked(const std::string& path, const RunMetadata& metadata) {
    try {
      return CheckMetadataForWriting(path, metadata, {"format", "version"});
    } catch (...) {
      DiscardTempPath(temp_path_);
      throw;
    }
  }

  void WriteStringAttribute(const std::string& key, const std::string& value) {
    Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(type.get(), std::max<size_t>(1, value.size()));
    H5Tset_strpad(type.get(), H5T_STR_NULLPAD);
    Handle space(H5Screate(H5S_SCALAR), H5Sclose);
    Handle attr(
        H5Acreate2(file_.get(), key.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT),
        H5Aclose);
    if (!attr.ok()) {
      throw OutputError(final_path_ + ": cannot write attribute '" + Printable(key) + "'");
    }
    std::vector<char> buf(std::max<size_t>(1, value.size()), '\0');
    std::memcpy(buf.data(), value.data(), value.size());
    if (H5Awrite(attr.get(), type.get(), buf.data()) < 0) {
      throw OutputError(final_path_ + ": cannot write attribute '" + Printable(key) + "'");
    }
  }

  void Abandon() {
    for (auto& c : cols_) c.Close();
    segment_.Close();
    events_.Close();
    first_hit_.Close();
    time_.Close();
    file_.Reset();
    DiscardTempPath(temp_path_);
  }

  std::string final_path_, temp_path_;
  bool with_segment_;
  bool with_time_;
  WrittenEventChecks checks_;
  Handle file_;
  std::array<AppendColumn<uint8_t>, 4> cols_;
  AppendColumn<int32_t> segment_;
  AppendColumn<uint64_t> events_, first_hit_;
  AppendColumn<int64_t> time_;
  uint64_t n_hits_ = 0;
  bool closed_ = false;
};


}  // namespace

std::unique_ptr<HitWriter> CreateHdf5HitWriter(const std::string& path,
                                               const RunMetadata& metadata, bool with_segment,
                                               bool with_time) {
  return std::make_unique<Hdf5HitWriter>(path, metadata, with_segment, with_time);
}

}  // namespace sdhcal
