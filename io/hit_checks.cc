#include "io/hit_checks.h"

#include "io/input_error.h"

namespace sdhcal {
namespace {

uint32_t PadBit(const Hit& h) { return (uint32_t{h.k} << 16) | (uint32_t{h.j} << 8) | h.i; }

}  // namespace

int64_t CheckMetadataForWriting(const std::string& path, const RunMetadata& metadata,
                                std::initializer_list<std::string_view> reserved) {
  const auto fail = [&](const std::string& reason) {
    throw OutputError(path + ": metadata: " + reason);
  };
  if (metadata.entries().size() > kMaxMetadataEntries) {
    fail(std::to_string(metadata.entries().size()) + " entries, more than " +
         std::to_string(kMaxMetadataEntries));
  }
  for (const auto& [k, v] : metadata.entries()) {
    const std::string problem = MetadataEntryProblem(k, v);
    if (!problem.empty()) fail(problem);
    for (const std::string_view r : reserved) {
      if (k == r) fail("key '" + k + "' is reserved by the format");
    }
  }
  try {
    return metadata.run();
  } catch (const std::exception& e) {
    fail(e.what());
  }
  return 0;  // not reached
}

WrittenEventChecks::WrittenEventChecks(std::string path, bool with_segment,
                                       std::optional<int64_t> run, bool with_time)
    : path_(std::move(path)), with_segment_(with_segment), with_time_(with_time), run_(run) {}

void WrittenEventChecks::Fail(const Event& event, const std::string& reason) const {
  throw OutputError(path_ + ": event " + std::to_string(event.event) + ": " + reason);
}

void WrittenEventChecks::Check(const Event& event) {
  if (event.event > kMaxEventNumber) Fail(event, EventOutOfRange(event.event));
  if (have_previous_ && event.event <= previous_) {
    Fail(event, "comes after event " + std::to_string(previous_) +
                    ": event numbers must increase");
  }
  if (run_ && event.run != *run_) {
    Fail(event, "run " + std::to_string(event.run) + ", but the file holds run " +
                    std::to_string(*run_) + " (its metadata) only");
  }
  if (with_time_ && !event.time_ns) Fail(event, "has no time, but the file is written with times");
  if (pads_.empty() && event.hits.size() > 1) pads_.assign((1u << 24) / 64, 0);  // 2 MiB, once
  size_t n = 0;
  std::string reason;
  for (; n < event.hits.size() && reason.empty(); ++n) {
    const Hit& h = event.hits[n];
    uint64_t unused = 0;
    uint64_t& word = pads_.empty() ? unused : pads_[PadBit(h) >> 6];
    const uint64_t bit = uint64_t{1} << (PadBit(h) & 63);
    if (h.threshold < 1 || h.threshold > 3) {
      reason = "threshold " + std::to_string(h.threshold) + " is outside 1 … 3";
    } else if (with_segment_ && h.segment < -1) {
      reason = "segment " + std::to_string(h.segment) + " is not -1 or a segment id";
    } else if (word & bit) {
      reason = "pad (i=" + std::to_string(h.i) + ", j=" + std::to_string(h.j) +
               ", k=" + std::to_string(h.k) + ") appears twice";
    }
    word |= bit;
  }
  if (!pads_.empty()) {
    for (size_t c = 0; c < n; ++c) pads_[PadBit(event.hits[c]) >> 6] = 0;  // O(hits)
  }
  if (!reason.empty()) Fail(event, "hit " + std::to_string(n - 1) + ": " + reason);
  previous_ = event.event;
  have_previous_ = true;
}

}  // namespace sdhcal
