// `sdhcal demo`: the whole chain on simulated runs (docs/ARCHITECTURE.md, "Data flow of
// `sdhcal demo`"), each step run through its entry point (app/steps.h) after printing the
// command line that repeats it (app/command_line.h).
#pragma once

#include <cstdint>
#include <string>

namespace sdhcal::app {

struct DemoOptions {
  std::string output_dir = "demo-output";  ///< every output, in sub-folders and index.html
  int64_t events = 4000;  ///< per pion energy (>= 10); the side samples get a quarter
  uint64_t seed = 1;      ///< of the first run; run k is simulated with seed + k
  int threads = 0;        ///< 0 = all cores
  std::string binary = "sdhcal";  ///< the binary as invoked, at the start of each line printed
};

/// Runs the chain; each step's outputs are committed when the step ends (later steps read
/// them). Returns the exit status (0). Throws std::invalid_argument for fewer than 10 events.
int Demo(const DemoOptions& options);

}  // namespace sdhcal::app
