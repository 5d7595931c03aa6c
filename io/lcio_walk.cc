#include "io/lcio_walk.h"

#include "io/input_error.h"

namespace sdhcal::lcio {

FileSummary WalkFile(const std::string& path, const CollectionVisitor& visit) {
  FileSummary summary;
  SioReader reader(path);
  SioRecord record;
  EventSummary header;
  bool have_header = false;
  while (reader.Next(&record)) {
    ++summary.records[record.name];
    ++summary.record_options[record.options];
    const bool is_run = record.name == kRunRecord;
    const bool is_header = record.name == kEventHeaderRecord;
    const bool is_event = record.name == kEventRecord;
    std::vector<SioBlock> blocks;
    try {
      blocks = SplitBlocks(record.body);
    } catch (const SioError& e) {
      reader.Fail(record, e.what(), static_cast<long long>(e.offset()));
    }
    for (SioBlock& block : blocks) {
      ++summary.block_versions[block.version];
      try {
        if (is_run && block.name == kRunBlock) {
          summary.run_headers.push_back(ReadRunHeader(&block.data, block.version));
        } else if (is_header && block.name == kEventHeaderBlock) {
          const EventHeader h = ReadEventHeader(&block.data, block.version);
          header = EventSummary{h.run, h.event, h.detector, {}};
          for (const auto& [name, type] : h.collections) {
            header.collections.push_back(CollectionSummary{name, type, 0, 0});
          }
          have_header = true;
        } else if (is_event) {
          if (!have_header) reader.Fail(record, "LCEvent record without an LCEventHeader before it");
          CollectionSummary* c = nullptr;
          for (CollectionSummary& x : header.collections) {
            if (x.name == block.name) c = &x;
          }
          if (!c) {
            reader.Fail(record, "block '" + block.name + "' is not a collection listed in the "
                                "event header", static_cast<long long>(block.offset));
          }
          const CollectionHeader ch = ReadCollectionHeader(&block.data, block.version);
          c->flag = ch.flag;
          c->n_elements = ch.n_elements;
          if (visit) visit(header, *c, ch, block.version, &block.data);
        }
      } catch (const SioError& e) {
        reader.Fail(record, "block '" + block.name + "': " + e.what(),
                    static_cast<long long>(e.offset()));
      }
    }
    if (is_event) {
      // Collections in block order; header entries without a block are dropped (LCIO does
      // not write blocks for types it has no handler for).
      EventSummary event = header;
      event.collections.clear();
      for (const SioBlock& block : blocks) {
        for (const CollectionSummary& x : header.collections) {
          if (x.name == block.name) event.collections.push_back(x);
        }
      }
      summary.events.push_back(std::move(event));
      have_header = false;
    }
  }
  return summary;
}

}  // namespace sdhcal::lcio
