// `sdhcal convert`: copies a hit file into another format (.csv <-> .h5), streaming.
#include <gflags/gflags.h>
#include <glog/logging.h>

#include <cstdio>

#include "reco/io/hit_io.h"
#include "tools/command.h"
#include "tools/common_flags.h"

DEFINE_string(input, "", "Input hit file(s) (.csv, .h5 or .slcio)");
DEFINE_string(output, "", "Output file (.csv, .h5 or .slcio); written atomically");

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
  Event event;
  uint64_t events = 0, hits = 0;
  while (reader->Next(&event)) {
    writer->Write(event);
    ++events;
    hits += event.hits.size();
  }
  writer->Close();
  std::fprintf(stderr, "sdhcal convert: %llu events, %llu hits: %s -> %s\n",
               static_cast<unsigned long long>(events), static_cast<unsigned long long>(hits),
               FLAGS_input.c_str(), FLAGS_output.c_str());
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
