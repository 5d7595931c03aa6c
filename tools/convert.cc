// `sdhcal convert`: copies a hit file into another format (.csv <-> .h5), streaming.
#include <gflags/gflags.h>
#include <glog/logging.h>

#include <cstdio>

#include "reco/io/hit_io.h"
#include "tools/command.h"
#include "tools/common_flags.h"

namespace sdhcal::tools {
namespace {

int RunConvert() {
  RequireFlag("input", FLAGS_input);
  RequireFlag("output", FLAGS_output);
  if (FLAGS_input == FLAGS_output) throw std::invalid_argument("--input and --output are the same file");
  const Geometry geometry = GeometryFromFlags();
  HitReaderOptions options;
  options.lcio_collection = FLAGS_lcio_collection;
  auto reader = OpenHitReader(FLAGS_input, geometry, options);
  auto writer = CreateHitWriter(FLAGS_output, reader->metadata(), reader->has_segment());
  // A CSV has one row per hit, so an event without hits cannot be stored in it: count them
  // and say so rather than lose them silently.
  const bool csv_output = FLAGS_output.size() >= 4 &&
                          FLAGS_output.compare(FLAGS_output.size() - 4, 4, ".csv") == 0;
  Event event;
  uint64_t events = 0, hits = 0, empty = 0;
  while (reader->Next(&event)) {
    writer->Write(event);
    ++events;
    hits += event.hits.size();
    empty += event.hits.empty();
  }
  writer->Close();
  std::fprintf(stderr, "sdhcal convert: %llu events, %llu hits: %s -> %s\n",
               static_cast<unsigned long long>(events), static_cast<unsigned long long>(hits),
               FLAGS_input.c_str(), FLAGS_output.c_str());
  if (csv_output && empty > 0) {
    std::fprintf(stderr,
                 "sdhcal convert: note: %llu of the %llu events have no hits; a CSV has one row "
                 "per hit, so they are not in %s (use .h5 to keep them)\n",
                 static_cast<unsigned long long>(empty), static_cast<unsigned long long>(events),
                 FLAGS_output.c_str());
  }
  return 0;
}

}  // namespace

SDHCAL_REGISTER_COMMAND(Command{
    .name = "convert",
    .summary = "convert hit files between .csv, .h5 and .slcio (LCIO)",
    .usage = "sdhcal convert --input=A.csv|A.h5|A.slcio --output=B.csv|B.h5|B.slcio",
    .flags = Flags({{"input", "output", "lcio_collection"}, kGeometryFlags}),
    .run = RunConvert,
    .order = 20,
});

}  // namespace sdhcal::tools
