// The plain hits CSV reader, every fast path off (issue 18): the oracle that the reader of
// OpenCsvHitReader must match exactly, hit for hit and error for error
// (tests/io/csv_fast_oracle_test.cc). The reader of io/csv_hit_reader.h without its fast
// path, instantiated here: io itself holds no test oracle.
#pragma once

#include <memory>
#include <string>

#include "io/csv_hit_reader.h"
#include "io/hit_io.h"

namespace sdhcal {

inline std::unique_ptr<HitReader> OpenCsvHitReaderReference(
    const std::string& path, const Geometry& geometry,
    OutOfGeometry policy = OutOfGeometry::kError) {
  return std::make_unique<csv_detail::CsvHitReader<false>>(path, geometry, policy);
}

}  // namespace sdhcal
