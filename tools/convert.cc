// `sdhcal convert`: copies a hit file into another format (.csv <-> .h5), streaming.
#include <gflags/gflags.h>
#include <glog/logging.h>

#include <cstdio>

#include "io/hit_io.h"
#include "io/input_error.h"
#include "io/raw_hits.h"
#include "tools/command.h"
#include "tools/common_flags.h"
#include "app/progress.h"

namespace sdhcal::tools {
namespace {

int RunConvert() {
  const ProgressOptions progress_options = ProgressOptionsFromFlags();
  RequireFlag("input", FLAGS_input);
  RequireFlag("output", FLAGS_output);
  if (FLAGS_input == FLAGS_output) throw std::invalid_argument("--input and --output are the same file");
  const Geometry geometry = GeometryFromFlags();
  const HitReaderOptions options = HitReaderOptionsFromFlags();
  // Under drop the output header records how many hits were left out; the header is written
  // first, so the input is counted in a first pass. That pass runs before the reader is
  // opened: it forgets the input when done, and while the reader holds it, a second open
  // would be refused as the same file given twice.
  const bool drop = options.out_of_geometry == OutOfGeometry::kDrop;
  const uint64_t expected_drops = drop ? CountOutOfGeometry(FLAGS_input, geometry, options) : 0;
  auto reader = OpenHitReader(FLAGS_input, geometry, options);
  RunMetadata metadata = reader->metadata();
  if (drop) {
    metadata.Set("out_of_geometry", "drop");
    metadata.Set("out_of_geometry_dropped", std::to_string(expected_drops));
  }
  auto writer = CreateHitWriter(FLAGS_output, metadata, reader->has_segment(), reader->has_time());
  // A CSV has one row per hit, so an event without hits cannot be stored in it: count them
  // and say so rather than lose them silently.
  const bool csv_output = FLAGS_output.size() >= 4 &&
                          FLAGS_output.compare(FLAGS_output.size() - 4, 4, ".csv") == 0;
  Event event;
  uint64_t events = 0, hits = 0, empty = 0;
  // The total only where the format records it (HDF5): a CSV is not read twice for it.
  Progress progress("sdhcal convert", reader->KnownEventCount().value_or(0), progress_options);
  while (reader->Next(&event)) {
    writer->Write(event);
    ++events;
    hits += event.hits.size();
    empty += event.hits.empty();
    progress.Update(events);
  }
  if (reader->dropped_out_of_geometry() != expected_drops) {
    throw InputError(FLAGS_input + ": changed while it was read (" +
                     std::to_string(expected_drops) + " hits outside the geometry in the first "
                     "pass, " + std::to_string(reader->dropped_out_of_geometry()) + " in the second)");
  }
  writer->Close();
  progress.Finish();
  ReportOutOfGeometry("convert", *reader);
  // The summary is a result: stdout, as every command's (notes and warnings go to stderr).
  std::printf("sdhcal convert: %llu events, %llu hits: %s -> %s\n",
              static_cast<unsigned long long>(events), static_cast<unsigned long long>(hits),
              FLAGS_input.c_str(), FLAGS_output.c_str());
  // Raw runs: the DIF buffers skipped as corrupt (--skip_corrupt_dif) are part of the result.
  if (const auto* raw = dynamic_cast<const RawHitReader*>(&reader->source());
      raw && options.raw.skip_corrupt_dif) {
    std::printf("sdhcal convert: %llu corrupt DIF buffers skipped (--skip_corrupt_dif)%s%s\n",
                static_cast<unsigned long long>(raw->counts().corrupt_buffers),
                raw->first_corrupt().empty() ? "" : "; first: ", raw->first_corrupt().c_str());
  }
  if (csv_output && empty > 0) {
    LOG(WARNING) << "sdhcal convert: note: " << empty << " of the " << events
                 << " events have no hits; a CSV has one row per hit, so they are not in "
                 << FLAGS_output << " (use .h5 to keep them)";
  }
  return 0;
}

}  // namespace

SDHCAL_REGISTER_COMMAND(Command{
    .name = "convert",
    .summary = "convert hit files between .csv, .h5 and .slcio (LCIO)",
    .usage = "sdhcal convert --input=A.csv|A.h5|A.slcio --output=B.csv|B.h5|B.slcio",
    .flags = Flags({{"input", "output", "mask"}, kHitReaderFlags, kGeometryFlags, kProgressFlags}),
    .run = RunConvert,
    .order = 20,
});

}  // namespace sdhcal::tools
