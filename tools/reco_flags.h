// gflags of the Hough-transform reconstruction (--ht_*), shared by the sub-commands that
// reconstruct (reco, evaluate, and later effmap, display). configs/hough_paper.flags holds
// the paper's values.
#pragma once

#include <string>
#include <vector>

#include "reco/reco_config.h"

namespace sdhcal::tools {

/// Names of the --ht_* flags, for Command::flags.
extern const std::vector<std::string> kRecoFlags;

/// RecoConfig from the --ht_* flags (not yet validated against a geometry).
RecoConfig RecoConfigFromFlags();

}  // namespace sdhcal::tools
