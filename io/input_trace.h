// Which input was being read when memory ran out. std::bad_alloc carries no file name, and
// by the time it reaches the top (tools/main.cc) the readers are gone; each reader holds an
// InputTrace, which remembers its file in a static buffer, so that the last message can
// still name the file.
#pragma once

#include <string>

namespace sdhcal {

/// Marks `path` as the input being read while the object lives. Destroyed by an exception
/// unwinding the stack, it leaves the mark (until the next input is opened): the read did
/// not end.
class InputTrace {
 public:
  explicit InputTrace(const std::string& path);
  ~InputTrace();
  InputTrace(const InputTrace&) = delete;
  InputTrace& operator=(const InputTrace&) = delete;

 private:
  int exceptions_;  // std::uncaught_exceptions() at construction
};

/// " while reading FILE" (a read was under way or ended by an exception), " after reading
/// FILE" (the last input opened, since closed) or "" (none). Allocates nothing, so that it
/// works when memory has run out.
const char* OutOfMemoryContext();

}  // namespace sdhcal
