#include "io/hit_mask.h"

#include <algorithm>
#include <cstdint>
#include <string_view>

#include "core/printable.h"
#include "io/csv_fields.h"
#include "io/input_error.h"
#include "io/line_reader.h"
#include "io/output_transaction.h"

namespace sdhcal {
namespace {

constexpr size_t kMaxMaskLineBytes = 4096;

// A 0-based index field; false when it is not an integer in 0 … 2^31 − 1.
bool ParseIndex(std::string_view text, int* v) {
  int64_t wide = 0;
  if (!ParseCsvInteger(text, &wide) || wide < 0 || wide > INT32_MAX) return false;
  *v = static_cast<int>(wide);
  return true;
}

class MaskedReader final : public HitReader {
 public:
  MaskedReader(std::unique_ptr<HitReader> inner, std::shared_ptr<const HitMask> mask)
      : HitReader(inner->path(), OutOfGeometry::kError),
        inner_(std::move(inner)),
        mask_(std::move(mask)) {}

  const RunMetadata& metadata() const override { return inner_->metadata(); }
  bool has_segment() const override { return inner_->has_segment(); }
  std::optional<uint64_t> KnownEventCount() const override { return inner_->KnownEventCount(); }
  const HitReader& source() const override { return inner_->source(); }

  bool Next(Event* event) override {
    const bool more = inner_->Next(event);
    dropped_ = inner_->dropped_out_of_geometry();
    if (!more) return false;
    const size_t before = event->hits.size();
    event->hits.erase(std::remove_if(event->hits.begin(), event->hits.end(),
                                     [&](const Hit& h) { return mask_->Masks(h); }),
                      event->hits.end());
    masked_ += before - event->hits.size();
    return true;
  }

 private:
  std::unique_ptr<HitReader> inner_;
  std::shared_ptr<const HitMask> mask_;
};

}  // namespace

HitMask HitMask::Load(const std::string& path, const Geometry& g) {
  HitMask m;
  m.nx_ = g.n_pads_x;
  m.ny_ = g.n_pads_y;
  m.asics_x_ = g.AsicsX();
  m.asics_per_layer_ = g.AsicsPerLayer();
  m.asic_pads_ = g.asic_pads;
  m.pads_.assign(static_cast<size_t>(g.NumPads()), 0);
  m.asics_.assign(static_cast<size_t>(g.n_layers) * g.AsicsPerLayer(), 0);
  // Every reader of a command loads the mask again (each input, a counting pass): one mask
  // is one input, so its earlier record is replaced, not refused as given twice.
  ForgetInput(path);
  LineReader in(path, "mask", kMaxMaskLineBytes);
  std::string_view line;
  bool have_header = false;
  std::vector<std::string_view> f;
  while (in.Next(&line)) {
    if (line.empty() || line[0] == '#') continue;
    const auto fail = [&](const std::string& why) { throw InputError::AtLine(path, in.line(), why); };
    if (!have_header) {
      if (line != kMaskHeader) {
        fail("expected the header '" + std::string(kMaskHeader) + "', found '" +
             Printable(line) + "'");
      }
      have_header = true;
      continue;
    }
    SplitCsvFields(line, &f);
    if (f.size() < 5) fail(std::to_string(f.size()) + " fields, at least 5 expected");
    int k = 0, i = 0, j = 0, a = 0;
    if (!ParseIndex(f[1], &k) || k < 0 || k >= g.n_layers) {
      fail("layer k '" + Printable(f[1]) + "' is not in 0-" + std::to_string(g.n_layers - 1));
    }
    if (f[0] == "pad") {
      if (!ParseIndex(f[2], &i) || !ParseIndex(f[3], &j) || i < 0 || j < 0 ||
          i >= g.n_pads_x || j >= g.n_pads_y) {
        fail("pad (i=" + Printable(f[2]) + ", j=" + Printable(f[3]) +
             ") is outside the geometry's " + std::to_string(g.n_pads_x) + " x " +
             std::to_string(g.n_pads_y) + " pads");
      }
      uint8_t& bit = m.pads_[(static_cast<size_t>(k) * m.ny_ + j) * m.nx_ + i];
      m.n_pads_ += bit == 0;
      bit = 1;
    } else if (f[0] == "asic") {
      if (!ParseIndex(f[4], &a) || a < 0 || a >= g.AsicsPerLayer()) {
        fail("ASIC '" + Printable(f[4]) + "' is not in 0-" + std::to_string(g.AsicsPerLayer() - 1));
      }
      uint8_t& bit = m.asics_[static_cast<size_t>(k) * m.asics_per_layer_ + a];
      if (bit == 0) m.asic_list_.emplace_back(k, a);
      bit = 1;
    } else {
      fail("kind '" + Printable(f[0]) + "' is neither pad nor asic");
    }
  }
  if (!have_header) throw InputError(path + ": no '" + std::string(kMaskHeader) + "' header");
  std::sort(m.asic_list_.begin(), m.asic_list_.end());
  return m;
}

std::unique_ptr<HitReader> MaskHitReader(std::unique_ptr<HitReader> inner,
                                         std::shared_ptr<const HitMask> mask) {
  return std::make_unique<MaskedReader>(std::move(inner), std::move(mask));
}

}  // namespace sdhcal
