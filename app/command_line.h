// The command line that reproduces a run: each options struct of app/steps.h rendered as the
// flags of its command (`sdhcal demo` prints these before each step, so the chain can be
// repeated by hand). The files and the settings that name the run are always written (e.g.
// simulate's --particle, --energy, --events, --seed, --run, --output, --threads); every
// other setting is written when it differs from its default (for the simulation: from the
// defaults of the named --model). A setting that has no flag of its own here and differs
// from its default is refused (std::logic_error naming it): a line that would not reproduce
// the run is never printed.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "app/steps.h"

namespace sdhcal::app {

/// (flag name without "--", value), in the order written.
using FlagList = std::vector<std::pair<std::string, std::string>>;

/// "BINARY COMMAND --flag=value ...".
std::string CommandLine(const std::string& binary, const std::string& command,
                        const FlagList& flags);

FlagList SimulateFlags(const SimulateOptions& o);
FlagList RecoFlags(const RecoOptions& o);
FlagList EffmapFlags(const EffmapOptions& o);
FlagList CalibrateFlags(const CalibrateOptions& o);
FlagList ReportFlags(const ReportOptions& o);
FlagList SeparationFlags(const SeparationOptions& o);
FlagList CompareFlags(const CompareOptions& o);
FlagList DisplayFlags(const DisplayOptions& o);

}  // namespace sdhcal::app
