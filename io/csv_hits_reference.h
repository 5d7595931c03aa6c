// The plain hits CSV reader, every fast path off (issue 18): the oracle that the reader of
// OpenCsvHitReader must match exactly, hit for hit and error for error
// (tests/io/csv_fast_oracle_test.cc). Not for use outside the tests and benchmarks.
#pragma once

#include <memory>
#include <string>

#include "io/hit_io.h"

namespace sdhcal {

std::unique_ptr<HitReader> OpenCsvHitReaderReference(const std::string& path,
                                                     const Geometry& geometry,
                                                     OutOfGeometry policy = OutOfGeometry::kError);

}  // namespace sdhcal
