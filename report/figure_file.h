// Writing a plot::Figure to a file (atomically, through io/atomic_file.h): plot/ renders
// text only and depends on nothing above core.
#pragma once

#include <string>

#include "io/atomic_file.h"
#include "plot/plot.h"

namespace sdhcal::report {

/// Writes figure.ToSvg() atomically to `path`. Throws like WriteFileAtomically.
inline void SaveFigure(const plot::Figure& figure, const std::string& path) {
  WriteFileAtomically(path, figure.ToSvg());
}

}  // namespace sdhcal::report
