#include "io/seekable_input.h"

#include <sys/stat.h>

#include "io/input_error.h"

namespace sdhcal {

void RequireSeekableInput(const std::string& path, const char* format) {
  struct stat st {};
  if (stat(path.c_str(), &st) != 0 || S_ISREG(st.st_mode)) return;
  const char* kind = S_ISFIFO(st.st_mode)   ? "a named pipe"
                     : S_ISDIR(st.st_mode)  ? "a directory"
                     : S_ISCHR(st.st_mode)  ? "a character device"
                     : S_ISBLK(st.st_mode)  ? "a block device"
                     : S_ISSOCK(st.st_mode) ? "a socket"
                                            : "not a file";
  throw InputError(path + ": is " + kind + ", not a regular file: " + format +
                   " is read with seeks (copy it to a file first)");
}

}  // namespace sdhcal
