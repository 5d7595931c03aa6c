#include "io/hdf5_hits.h"

#include <array>
#include <cstring>
#include <vector>

#include "io/atomic_file.h"
#include "io/hdf5_common.h"
#include "io/input_error.h"
#include "io/seekable_input.h"
#include "io/input_trace.h"
#include "io/output_transaction.h"
#include "io/pad_set.h"

namespace sdhcal {
namespace {

using hdf5::Handle;
using hdf5::kEventChunk;
using hdf5::kHitChunk;
using hdf5::kHitColumns;
using hdf5::SilenceHdf5;

// ---------------------------------------------------------------- reader

// One 1-D integer dataset, read by ranges into a native type.
struct Column1D {
  Handle dataset;
  hsize_t size = 0;
};

class Hdf5HitReader final : public HitReader {
 public:
  Hdf5HitReader(const std::string& path, const Geometry& geometry, OutOfGeometry policy)
      : HitReader(path, policy), trace_(path), geometry_(geometry), pads_(geometry) {
    SilenceHdf5();
    RequireSeekableInput(path, "an HDF5 file");
    if (H5Fis_hdf5(path.c_str()) <= 0) {
      std::FILE* f = std::fopen(path.c_str(), "rb");
      if (!f) throw InputError(path + ": cannot open: " + std::strerror(errno));
      std::fclose(f);
      throw InputError(path + ": not an HDF5 file");
    }
    file_ = Handle(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
    if (!file_.ok()) throw InputError(path + ": cannot open as HDF5");
    RegisterInput(path);
    ReadAttributes();
    for (int c = 0; c < 4; ++c) hits_[c] = OpenColumn(kHitColumns[c], 1, false);
    if (H5Lexists(file_.get(), "/hits", H5P_DEFAULT) > 0 &&
        H5Lexists(file_.get(), "/hits/segment", H5P_DEFAULT) > 0) {
      segment_ = OpenColumn("/hits/segment", 4, true);
      has_segment_ = true;
    }
    events_ = OpenColumn("/events/event", 8, false);
    first_hit_ = OpenColumn("/events/first_hit", 8, false);
    if (H5Lexists(file_.get(), "/events/time_ns", H5P_DEFAULT) > 0) {
      time_ = OpenColumn("/events/time_ns", 8, true);
      has_time_ = true;
    }
    n_hits_ = hits_[0].size;
    for (int c = 1; c < 4; ++c) {
      if (hits_[c].size != n_hits_) SizeMismatch(kHitColumns[c], hits_[c].size, n_hits_);
    }
    if (has_segment_ && segment_.size != n_hits_) {
      SizeMismatch("/hits/segment", segment_.size, n_hits_);
    }
    n_events_ = events_.size;
    if (first_hit_.size != n_events_ + 1) {
      throw InputError::At(path_, "dataset /events/first_hit",
                           "has " + std::to_string(first_hit_.size) +
                               " offsets, expected n_events + 1 = " +
                               std::to_string(n_events_ + 1));
    }
    if (has_time_ && time_.size != n_events_) {
      throw InputError::At(path_, "dataset /events/time_ns",
                           "has " + std::to_string(time_.size) + " entries, /events/event has " +
                               std::to_string(n_events_));
    }
  }

  const RunMetadata& metadata() const override { return metadata_; }
  bool has_segment() const override { return has_segment_; }
  bool has_time() const override { return has_time_; }
  std::optional<uint64_t> KnownEventCount() const override { return n_events_; }

  bool Next(Event* event) override {
    if (batch_pos_ == batch_events_.size() && !ReadBatch()) return false;
    const size_t e = batch_pos_++;
    event->run = run_;
    event->event = batch_events_[e];
    if (has_time_) {
      event->time_ns = batch_times_[e];
    } else {
      event->time_ns.reset();
    }
    const size_t begin = batch_offsets_[e] - batch_offsets_[0];
    const size_t end = batch_offsets_[e + 1] - batch_offsets_[0];
    event->hits.resize(end - begin);
    size_t kept = 0;  // hits stored so far (fewer than read when some are dropped)
    for (size_t h = begin; h < end; ++h) {
      Hit& hit = event->hits[kept];
      hit.i = col_[0][h];
      hit.j = col_[1][h];
      hit.k = col_[2][h];
      hit.threshold = col_[3][h];
      hit.segment = has_segment_ ? seg_[h] : -1;
      const bool outside = hit.i >= geometry_.n_pads_x || hit.j >= geometry_.n_pads_y ||
                           hit.k >= geometry_.n_layers;
      if (outside && DropOutOfGeometry()) continue;
      if (outside || hit.threshold < 1 || hit.threshold > 3 || hit.segment < -1 ||
          !pads_.Insert(hit)) {
        const Hit bad = hit;
        event->hits.resize(kept);
        pads_.Clear(event->hits);
        BadHit(bad, batch_offsets_[0] + h, event->event);
      }
      ++kept;
    }
    event->hits.resize(kept);
    pads_.Clear(event->hits);
    return true;
  }

 private:
  [[noreturn]] void SizeMismatch(const char* name, hsize_t got, hsize_t want) const {
    throw InputError::At(path_, std::string("dataset ") + name,
                         "has " + std::to_string(got) + " entries, /hits/i has " +
                             std::to_string(want));
  }

  [[noreturn]] void BadHit(const Hit& h, uint64_t index, uint64_t event) const {
    std::string where, reason;
    if (h.i >= geometry_.n_pads_x) {
      where = "/hits/i";
      reason = "i=" + std::to_string(h.i) + " is outside 0 … " +
               std::to_string(geometry_.n_pads_x - 1) + kOutOfGeometryHint;
    } else if (h.j >= geometry_.n_pads_y) {
      where = "/hits/j";
      reason = "j=" + std::to_string(h.j) + " is outside 0 … " +
               std::to_string(geometry_.n_pads_y - 1) + kOutOfGeometryHint;
    } else if (h.k >= geometry_.n_layers) {
      where = "/hits/k";
      reason = "k=" + std::to_string(h.k) + " is outside 0 … " +
               std::to_string(geometry_.n_layers - 1) + kOutOfGeometryHint;
    } else if (h.threshold < 1 || h.threshold > 3) {
      where = "/hits/threshold";
      reason = "threshold=" + std::to_string(h.threshold) + " is outside 1 … 3";
    } else if (h.segment < -1) {
      where = "/hits/segment";
      reason = "segment=" + std::to_string(h.segment) + " must be -1 or a segment id";
    } else {
      where = "/hits";
      reason = "pad (i=" + std::to_string(h.i) + ", j=" + std::to_string(h.j) +
               ", k=" + std::to_string(h.k) + ") appears twice in event " +
               std::to_string(event);
    }
    throw InputError::At(path_, "dataset " + where + " entry " + std::to_string(index), reason);
  }

  Column1D OpenColumn(const char* name, size_t bytes, bool is_signed) {
    Column1D col;
    // H5Lexists on "/a/b" fails when "/a" is missing, so check the group first.
    const std::string group = std::string(name).substr(0, std::string(name).rfind('/'));
    if (H5Lexists(file_.get(), group.c_str(), H5P_DEFAULT) <= 0 ||
        H5Lexists(file_.get(), name, H5P_DEFAULT) <= 0) {
      throw InputError::At(path_, std::string("dataset ") + name, "missing");
    }
    col.dataset = Handle(H5Dopen2(file_.get(), name, H5P_DEFAULT), H5Dclose);
    if (!col.dataset.ok()) {
      throw InputError::At(path_, std::string("dataset ") + name, "cannot open");
    }
    Handle type(H5Dget_type(col.dataset.get()), H5Tclose);
    if (H5Tget_class(type.get()) != H5T_INTEGER || H5Tget_size(type.get()) != bytes ||
        (H5Tget_sign(type.get()) == H5T_SGN_2) != is_signed) {
      throw InputError::At(path_, std::string("dataset ") + name,
                           std::string("wrong type: expected ") + (is_signed ? "int" : "uint") +
                               std::to_string(8 * bytes));
    }
    Handle space(H5Dget_space(col.dataset.get()), H5Sclose);
    if (H5Sget_simple_extent_ndims(space.get()) != 1) {
      throw InputError::At(path_, std::string("dataset ") + name, "must be one-dimensional");
    }
    H5Sget_simple_extent_dims(space.get(), &col.size, nullptr);
    const size_t chunk_bytes = CheckChunk(col, name, bytes);
    if (chunk_bytes > kDefaultChunkCacheBytes) {
      // Reopened with a cache that holds one chunk, so that each chunk is inflated once.
      Handle dapl(H5Pcreate(H5P_DATASET_ACCESS), H5Pclose);
      H5Pset_chunk_cache(dapl.get(), H5D_CHUNK_CACHE_NSLOTS_DEFAULT, chunk_bytes, 1.0);
      col.dataset = Handle(H5Dopen2(file_.get(), name, dapl.get()), H5Dclose);
      if (!col.dataset.ok()) {
        throw InputError::At(path_, std::string("dataset ") + name, "cannot open");
      }
    }
    return col;
  }

  static constexpr size_t kDefaultChunkCacheBytes = 1 << 20;  // HDF5's default

  // Refuses chunks above kMaxChunkBytes before anything is read (bounded memory); returns
  // the chunk size in bytes (0 when not chunked).
  size_t CheckChunk(const Column1D& col, const char* name, size_t bytes) const {
    Handle dcpl(H5Dget_create_plist(col.dataset.get()), H5Pclose);
    hsize_t chunk = 0;
    if (H5Pget_layout(dcpl.get()) != H5D_CHUNKED || H5Pget_chunk(dcpl.get(), 1, &chunk) != 1) {
      return 0;
    }
    if (chunk > hdf5::kMaxChunkBytes / bytes) {
      throw InputError::At(path_, std::string("dataset ") + name,
                           "chunks of " + std::to_string(chunk) + " entries (" +
                               std::to_string(chunk * bytes) + " bytes) exceed the " +
                               std::to_string(hdf5::kMaxChunkBytes >> 20) +
                               " MiB the reader accepts (HDF5 inflates whole chunks); "
                               "rewrite the file with smaller chunks");
    }
    return chunk * bytes;
  }

  void ReadRange(const Column1D& col, const char* name, hid_t mem_type, hsize_t start,
                 hsize_t count, void* out) const {
    if (count == 0) return;
    Handle file_space(H5Dget_space(col.dataset.get()), H5Sclose);
    Handle mem_space(H5Screate_simple(1, &count, nullptr), H5Sclose);
    if (H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, &start, nullptr, &count,
                            nullptr) < 0 ||
        H5Dread(col.dataset.get(), mem_type, mem_space.get(), file_space.get(), H5P_DEFAULT,
                out) < 0) {
      throw InputError::At(path_, std::string("dataset ") + name,
                           "read of entries " + std::to_string(start) + " … " +
                               std::to_string(start + count - 1) + " failed");
    }
  }

  // Reads the next batch of events: offsets first, then as many events as fit the hit budget.
  bool ReadBatch() {
    if (next_event_ >= n_events_) {
      CheckEnd();
      return false;
    }
    const hsize_t n = std::min<hsize_t>(kHdf5BatchEvents, n_events_ - next_event_);
    batch_offsets_.resize(n + 1);
    ReadRange(first_hit_, "/events/first_hit", H5T_NATIVE_UINT64, next_event_, n + 1,
              batch_offsets_.data());
    if (next_event_ == 0 && batch_offsets_[0] != 0) {
      throw InputError::At(path_, "dataset /events/first_hit entry 0",
                           "first offset is " + std::to_string(batch_offsets_[0]) +
                               ", expected 0");
    }
    size_t take = 0;
    while (take < n) {
      const uint64_t a = batch_offsets_[take], b = batch_offsets_[take + 1];
      if (b < a || b > n_hits_) {
        throw InputError::At(
            path_, "dataset /events/first_hit entry " + std::to_string(next_event_ + take + 1),
            "offset " + std::to_string(b) +
                (b < a ? " decreases (offsets must not decrease)"
                       : " exceeds the hit count " + std::to_string(n_hits_)));
      }
      // More hits than pads must repeat a pad: refuse before reading (bounded memory).
      if (b - a > static_cast<uint64_t>(geometry_.NumPads())) {
        throw InputError::At(
            path_, "dataset /events/first_hit entry " + std::to_string(next_event_ + take + 1),
            "event " + std::to_string(next_event_ + take) + " has " + std::to_string(b - a) +
                " hits, more than the " + std::to_string(geometry_.NumPads()) +
                " pads of the detector");
      }
      if (take > 0 && b - batch_offsets_[0] > kHdf5BatchHits) break;
      ++take;
    }
    batch_offsets_.resize(take + 1);
    batch_events_.resize(take);
    ReadRange(events_, "/events/event", H5T_NATIVE_UINT64, next_event_, take,
              batch_events_.data());
    for (size_t e = 0; e < take; ++e) {
      const uint64_t ev = batch_events_[e];
      if (ev > kMaxEventNumber) {
        throw InputError::At(path_,
                             "dataset /events/event entry " + std::to_string(next_event_ + e),
                             EventOutOfRange(ev));
      }
      if ((next_event_ + e > 0) && ev <= previous_event_) {
        throw InputError::At(path_, "dataset /events/event entry " + std::to_string(next_event_ + e),
                             "event " + std::to_string(ev) + " after event " +
                                 std::to_string(previous_event_) +
                                 ": event numbers must increase");
      }
      previous_event_ = ev;
    }
    if (has_time_) {
      batch_times_.resize(take);
      ReadRange(time_, "/events/time_ns", H5T_NATIVE_INT64, next_event_, take,
                batch_times_.data());
    }
    const hsize_t h0 = batch_offsets_[0], nh = batch_offsets_[take] - h0;
    for (int c = 0; c < 4; ++c) {
      col_[c].resize(nh);
      ReadRange(hits_[c], kHitColumns[c], H5T_NATIVE_UINT8, h0, nh, col_[c].data());
    }
    if (has_segment_) {
      seg_.resize(nh);
      ReadRange(segment_, "/hits/segment", H5T_NATIVE_INT32, h0, nh, seg_.data());
    }
    next_event_ += take;
    batch_pos_ = 0;
    return true;
  }

  void CheckEnd() const {
    if (n_events_ == 0 && n_hits_ != 0) {
      throw InputError::At(path_, "dataset /events/first_hit",
                           "no events but " + std::to_string(n_hits_) + " hits");
    }
    if (n_events_ > 0 && batch_offsets_.size() > 0 && batch_offsets_.back() != n_hits_) {
      throw InputError::At(path_,
                           "dataset /events/first_hit entry " + std::to_string(n_events_),
                           "last offset is " + std::to_string(batch_offsets_.back()) +
                               ", but there are " + std::to_string(n_hits_) + " hits");
    }
  }

  void ReadAttributes() {
    hdf5::RootAttributes attributes = hdf5::ReadRootAttributes(file_.get(), path_);
    metadata_ = std::move(attributes.metadata);
    const std::string& format = attributes.format;
    const std::string& version = attributes.version;
    if (format != "sdhcal-hits") {
      throw InputError::At(path_, "attribute /format",
                           format.empty() ? "missing (not an sdhcal-hits file)"
                                          : "is '" + Printable(format) +
                                                "', expected 'sdhcal-hits'");
    }
    if (version != std::to_string(kHdf5FormatVersion)) {
      throw InputError::At(path_, "attribute /version",
                           "unsupported version '" + Printable(version) + "'");
    }
    try {
      run_ = metadata_.run();
    } catch (const std::exception& e) {
      throw InputError(path_ + ": attribute /run: " + e.what());
    }
  }

  InputTrace trace_;
  Geometry geometry_;
  PadSet pads_;
  Handle file_;
  RunMetadata metadata_;
  int64_t run_ = 0;
  std::array<Column1D, 4> hits_;
  Column1D segment_, events_, first_hit_, time_;
  bool has_segment_ = false;
  bool has_time_ = false;
  hsize_t n_hits_ = 0, n_events_ = 0, next_event_ = 0;
  uint64_t previous_event_ = 0;
  std::vector<uint64_t> batch_offsets_, batch_events_;
  std::vector<int64_t> batch_times_;
  size_t batch_pos_ = 0;
  std::array<std::vector<uint8_t>, 4> col_;
  std::vector<int32_t> seg_;
};


}  // namespace

std::unique_ptr<HitReader> OpenHdf5HitReader(const std::string& path, const Geometry& geometry,
                                             OutOfGeometry policy) {
  return std::make_unique<Hdf5HitReader>(path, geometry, policy);
}

}  // namespace sdhcal
