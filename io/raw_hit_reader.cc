// The raw DAQ hit reader (io/raw_hits.h): readouts -> DIF buffers -> pads -> built events.
#include <algorithm>
#include <filesystem>
#include <optional>
#include <utility>

#include "io/input_error.h"
#include "io/raw_event_builder.h"
#include "io/raw_geometry.h"
#include "io/raw_hits.h"
#include "io/raw_noise.h"
#include "io/raw_readout.h"
#include "io/trivent_builder.h"

namespace sdhcal {
namespace {

// Mapped hits held for one readout (16 bytes each: 64 MiB). The real readouts hold < 10^5;
// a record of the largest accepted size (64 MiB) could claim 2·10^8.
constexpr size_t kMaxReadoutHits = size_t{1} << 22;

class RawReader final : public RawHitReader {
 public:
  RawReader(const std::string& path, const Geometry& geometry, const HitReaderOptions& options)
      : RawHitReader(path, options.out_of_geometry),
        raw_(options.raw),
        geometry_(geometry),
        tables_(raw::RawGeometry::Load(raw_.geometry, raw_.PadMapPath(), raw_.AsicShiftPath())),
        readouts_(path, raw_.collection) {
    pending_ = readouts_.Next(&readout_);
    if (pending_ && readout_.n_objects > 0) {
      layout_ = raw_.layout == RawLayoutChoice::kXdaq     ? raw::DaqLayout::kXdaq
                : raw_.layout == RawLayoutChoice::kDimDaq ? raw::DaqLayout::kDimDaq
                    : raw::DetectLayout(readout_.objects, readout_.n_objects);
    }
    run_ = readouts_.run();
    if (raw_.check_run && (run_ < tables_.first_run() || run_ > tables_.last_run())) {
      throw InputError(path_ + ": run " + std::to_string(run_) + " is outside the runs " +
                       std::to_string(tables_.first_run()) + "-" +
                       std::to_string(tables_.last_run()) + " of " + raw_.geometry +
                       " (--raw_check_run=false reads it with this table anyway)");
    }
    metadata_.Set("run", std::to_string(run_));
    metadata_.Set("source", "raw_daq");
    metadata_.Set("raw_geometry", std::filesystem::path(raw_.geometry).filename().string());
    metadata_.Set("raw_daq", raw::DaqLayoutName(layout_));
    metadata_.Set("raw_layer_offset", std::to_string(raw_.layer_offset));
    metadata_.Set("raw_builder", RawBuilderName(raw_.builder));
    if (raw_.builder == RawBuilder::kPeak) {
      metadata_.Set("raw_time_window", std::to_string(raw_.events.time_window));
      metadata_.Set("raw_noise_cut", std::to_string(raw_.events.noise_cut));
      metadata_.Set("raw_layer_cut", std::to_string(raw_.events.layer_cut));
    } else {
      metadata_.Set("trivent_time_win", std::to_string(raw_.trivent.time_win));
      metadata_.Set("trivent_noise_cut", std::to_string(raw_.trivent.noise_cut));
      metadata_.Set("trivent_layer_cut", std::to_string(raw_.trivent.layer_cut));
      metadata_.Set("trivent_trigger_time", std::to_string(raw_.trivent.trigger_time));
    }
  }

  const RunMetadata& metadata() const override { return metadata_; }
  bool has_segment() const override { return false; }
  /// Every built event has a time: its readout's absolute BCID less the peak's ticks.
  bool has_time() const override { return true; }

  bool Next(Event* event) override {
    while (next_event_ == built_.size()) {
      if (!pending_ && !readouts_.Next(&readout_)) {
        if (counts_.events == 0 && raw_.require_events) {
          throw InputError(path_ + ": " + NoEvent());
        }
        return false;
      }
      pending_ = false;
      ProcessReadout();
    }
    std::swap(*event, built_[next_event_++]);
    return true;
  }

 private:
  std::string Where(size_t object, int dif, size_t byte) const {
    std::string w = "readout " + std::to_string(readout_.index) + ", ";
    w += dif >= 0 ? "DIF " + std::to_string(dif)
                  : "object " + std::to_string(object) + " (DIF unknown)";
    return w + ", byte " + std::to_string(byte);
  }

  // Why a run gave no event (issue 33: a run whose buffers were all skipped ended with exit
  // status 0 and an empty output).
  std::string NoEvent() const {
    std::string why = "no event built from its " + std::to_string(counts_.readouts) +
                      " readouts (" + std::to_string(counts_.dif_buffers) + " DIF buffers, " +
                      std::to_string(counts_.corrupt_buffers) + " corrupt and skipped, " +
                      std::to_string(counts_.unmapped_buffers) + " of unmapped DIFs; " +
                      std::to_string(counts_.hits - counts_.unmapped_hits) + " mapped hits)";
    if (counts_.corrupt_buffers > 0) why += "; first corrupt buffer: " + first_corrupt_;
    return why;
  }

  void ProcessReadout() {
    ++counts_.readouts;
    pad_hits_.clear();
    readout_bcid_.reset();
    for (size_t n = 0; n < readout_.n_objects; ++n) {
      if (layout_ == raw::DaqLayout::kXdaq && n == 0) continue;  // the XDAQ's own header
      ++counts_.dif_buffers;
      const std::vector<uint8_t>& bytes = readout_.objects[n];
      try {
        raw::DecodeDif(bytes.data(), bytes.size(), layout_, &dif_);
      } catch (const raw::DifError& e) {
        const InputError error = InputError::At(path_, Where(n, e.dif(), e.offset()), e.what());
        if (!raw_.skip_corrupt_dif) throw error;
        if (counts_.corrupt_buffers++ == 0) first_corrupt_ = error.what();
        continue;
      }
      // The DIFs of a readout share the trigger's clock; the first decoded one gives it.
      if (!readout_bcid_) readout_bcid_ = dif_.header.absolute_bcid;
      AddDif(n);
    }
    const std::vector<raw::BuiltEvent> events =
        raw_.builder == RawBuilder::kPeak ? raw::BuildEvents(pad_hits_, raw_.events)
                                          : raw::BuildTriventEvents(pad_hits_, raw_.trivent);
    raw::CountOutsideEvents(pad_hits_, events, raw_.layer_offset, geometry_, &noise_);
    built_.resize(events.size());
    next_event_ = 0;
    for (size_t e = 0; e < events.size(); ++e) ToEvent(events[e], &built_[e]);
  }

  void AddDif(size_t object) {
    counts_.frames += dif_.frames;
    counts_.hits += dif_.hits.size();
    for (const raw::ChannelHit& h : dif_.hits) ++counts_.hits_by_threshold[h.threshold - 1];
    const int id = dif_.header.dif;
    const raw::DifPlacement& place = tables_.Dif(id);
    if (!place.pad) {
      ++counts_.unmapped_buffers;
      counts_.unmapped_hits += dif_.hits.size();
      counts_.unmapped_difs.set(id);
      // Trivent takes every DIF of its geometry but the scintillators into its time bins and
      // plate count (a Cherenkov DIF's hits included); they are on no pad.
      if (raw_.builder != RawBuilder::kTrivent || !place.present || place.scintillator) return;
    }
    if (pad_hits_.size() + dif_.hits.size() > kMaxReadoutHits) {
      throw InputError::At(path_, Where(object, id, 0),
                           "the readout holds more than " + std::to_string(kMaxReadoutHits) +
                               " hits (the reader's limit)");
    }
    for (const raw::ChannelHit& h : dif_.hits) {
      raw::RawPadHit p;
      p.time = h.time;
      p.byte = h.byte;
      if (place.pad) {
        const raw::RawPad pad = tables_.Pad(id, h.asic, h.channel);
        p.i = static_cast<uint16_t>(pad.i);
        p.j = static_cast<uint16_t>(pad.j);
      }
      p.on_pad = place.pad;
      p.plate = static_cast<uint8_t>(place.plate);
      p.threshold = h.threshold;
      p.dif = static_cast<uint8_t>(id);
      p.frame_after_dif = h.time > dif_.header.dif_bcid;
      pad_hits_.push_back(p);
    }
  }

  void ToEvent(const raw::BuiltEvent& built, Event* event) {
    event->run = run_;
    event->event = static_cast<uint64_t>(readout_.event) * kRawEventsPerReadout + built.time;
    // The peak lies built.time ticks before the readout (io/raw_event_builder.h); one tick is
    // one 200 ns bunch crossing of the DAQ clock.
    event->time_ns = readout_bcid_ ? (static_cast<int64_t>(*readout_bcid_) -
                                      static_cast<int64_t>(built.time)) * kRawTickNs
                                   : int64_t{0};
    event->hits.clear();
    counts_.built_hits += built.hits.size();
    for (const uint32_t index : built.hits) {
      const raw::RawPadHit& p = pad_hits_[index];
      if (!p.on_pad) continue;
      const long i = p.i - 1, j = p.j - 1, k = long{p.plate} - 1 + raw_.layer_offset;
      if (!geometry_.Contains(i, j, k)) {
        if (DropOutOfGeometry()) continue;
        throw InputError::At(path_, Where(0, p.dif, p.byte),
                             "pad (i=" + std::to_string(i) + ", j=" + std::to_string(j) +
                                 ", k=" + std::to_string(k) +
                                 ") is outside the geometry (0-based; I=" + std::to_string(p.i) +
                                 ", J=" + std::to_string(p.j) + ", plate " +
                                 std::to_string(p.plate) + " with --raw_layer_offset=" +
                                 std::to_string(raw_.layer_offset) + ")" + kOutOfGeometryHint);
      }
      Hit hit;
      hit.i = static_cast<uint8_t>(i);
      hit.j = static_cast<uint8_t>(j);
      hit.k = static_cast<uint8_t>(k);
      hit.threshold = p.threshold;
      event->hits.push_back(hit);
    }
    // One hit per pad: a pad that fired in two frames of the window keeps its highest level.
    std::sort(event->hits.begin(), event->hits.end(), [](const Hit& a, const Hit& b) {
      if (a.k != b.k) return a.k < b.k;
      if (a.j != b.j) return a.j < b.j;
      if (a.i != b.i) return a.i < b.i;
      return a.threshold > b.threshold;
    });
    const auto same_pad = [](const Hit& a, const Hit& b) {
      return a.k == b.k && a.j == b.j && a.i == b.i;
    };
    const size_t before = event->hits.size();
    event->hits.erase(std::unique(event->hits.begin(), event->hits.end(), same_pad),
                      event->hits.end());
    counts_.duplicate_pads += before - event->hits.size();
    ++counts_.events;
    counts_.hits_in_events += event->hits.size();
    for (const Hit& h : event->hits) ++counts_.event_hits_by_threshold[h.threshold - 1];
  }

  RawOptions raw_;
  Geometry geometry_;
  raw::RawGeometry tables_;
  raw::ReadoutReader readouts_;
  RunMetadata metadata_;
  int64_t run_ = 0;
  raw::Readout readout_;
  bool pending_ = false;  // readout_ read (by the constructor), not yet processed
  raw::DecodedDif dif_;
  std::optional<uint64_t> readout_bcid_;  // absolute BCID of the readout being built
  std::vector<raw::RawPadHit> pad_hits_;
  std::vector<Event> built_;
  size_t next_event_ = 0;
};

}  // namespace

std::unique_ptr<RawHitReader> OpenRawHitReader(const std::string& path, const Geometry& geometry,
                                               const HitReaderOptions& options) {
  options.raw.Validate();
  if (options.raw.geometry.empty()) {
    throw std::invalid_argument("--raw_geometry is required to read raw DAQ readouts");
  }
  return std::make_unique<RawReader>(path, geometry, options);
}

}  // namespace sdhcal
