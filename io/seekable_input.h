// The binary formats are read with seeks (HDF5 by its library, SIO by record lengths against
// the file size), so they must come from a regular file, not a pipe or a device.
#pragma once

#include <string>

namespace sdhcal {

/// Throws InputError "PATH: is a named pipe, not a regular file: FORMAT is read with seeks
/// (copy it to a file first)" when `path` exists and is not a regular file (after following
/// symlinks). Does nothing when it does not exist: opening it reports that. Checked before
/// opening, since opening a named pipe would wait for a writer.
void RequireSeekableInput(const std::string& path, const char* format);

}  // namespace sdhcal
