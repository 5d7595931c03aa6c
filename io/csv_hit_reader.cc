// OpenCsvHitReader (io/csv_hits.h): the reader of io/csv_hit_reader.h with its fast path.
#include "io/csv_hit_reader.h"

#include <memory>

#include "io/csv_hits.h"

namespace sdhcal {

std::unique_ptr<HitReader> OpenCsvHitReader(const std::string& path, const Geometry& geometry,
                                            OutOfGeometry policy) {
  return std::make_unique<csv_detail::CsvHitReader<true>>(path, geometry, policy);
}

}  // namespace sdhcal
