#include "io/output_transaction.h"

#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstddef>
#include <cstring>
#include <filesystem>
#include <iterator>
#include <mutex>
#include <stdexcept>
#include <utility>
#include <vector>

#include "io/atomic_file.h"
#include "io/input_error.h"

namespace sdhcal {
namespace {

// A file's identity: device and inode when it exists, and its canonical path either way (a
// file that does not exist yet has only the path).
struct FileId {
  bool exists = false;
  dev_t dev = 0;
  ino_t ino = 0;
  std::string canonical;
  std::string given;  // as named on the command line, for messages

  bool Same(const FileId& o) const {
    if (exists && o.exists) return dev == o.dev && ino == o.ino;
    return canonical == o.canonical;
  }
};

FileId Identify(const std::string& path) {
  FileId id;
  id.given = path;
  struct stat st {};
  if (stat(path.c_str(), &st) == 0) {
    id.exists = true;
    id.dev = st.st_dev;
    id.ino = st.st_ino;
  }
  // Follow symlinks by hand first: weakly_canonical leaves a dangling one (a link to an
  // output that does not exist yet) unresolved.
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::path p = path;
  for (int hops = 0; hops < 40 && fs::is_symlink(p, ec); ++hops) {
    const fs::path target = fs::read_symlink(p, ec);
    if (ec) break;
    p = target.is_absolute() ? target : p.parent_path() / target;
  }
  const fs::path c = fs::weakly_canonical(p, ec);
  id.canonical = ec ? p.string() : c.string();
  return id;
}

// Device nodes and pipes (/dev/stdout, /dev/null) may be named more than once.
bool Special(const FileId& id, const std::string& path) {
  struct stat st {};
  return id.exists && stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode);
}

struct State {
  std::mutex mutex;
  bool open = false;
  std::vector<std::pair<std::string, std::string>> staged;  // (temp, final)
  std::vector<FileId> inputs, pending_outputs;
  std::vector<int> locks;  // one socket per output (OutputLock)
};

// A lock on one output, held by the run that writes it until its transaction ends (issue 35:
// two runs into one folder both exited 0 and left a mix of both). It is a Unix socket bound
// to an abstract name made from the output's canonical path: no file is created, and the
// kernel releases it when the process ends, however it ends. The holder listens, so that a
// second run can ask for its process id (SO_PEERCRED) and name it. Machine-local: runs on
// two hosts of a cluster sharing a file system do not see each other's locks.
constexpr size_t kMaxLocks = 256;

int OutputLock(const FileId& id) {
  uint64_t h = 1469598103934665603ull;  // FNV-1a of the canonical path
  for (const unsigned char c : id.canonical) h = (h ^ c) * 1099511628211ull;
  sockaddr_un addr{};
  addr.sun_family = AF_UNIX;
  const int n = std::snprintf(addr.sun_path + 1, sizeof addr.sun_path - 1, "sdhcal-output-%016llx",
                              static_cast<unsigned long long>(h));
  const socklen_t len = static_cast<socklen_t>(offsetof(sockaddr_un, sun_path) + 1 + n);
  const int fd = socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd < 0) return -1;  // no lock rather than no output
  if (bind(fd, reinterpret_cast<sockaddr*>(&addr), len) == 0 && listen(fd, 8) == 0) return fd;
  const int bind_errno = errno;
  close(fd);
  if (bind_errno != EADDRINUSE) return -1;
  std::string holder = "another run";
  const int probe = socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (probe >= 0) {
    ucred cred{};
    socklen_t cred_len = sizeof cred;
    if (connect(probe, reinterpret_cast<sockaddr*>(&addr), len) == 0 &&
        getsockopt(probe, SOL_SOCKET, SO_PEERCRED, &cred, &cred_len) == 0 && cred.pid > 0) {
      holder = "process " + std::to_string(cred.pid);
    }
    close(probe);
  }
  throw OutputError(id.given + ": " + holder +
                    " of sdhcal is writing this output now; two runs into one output would mix "
                    "their files (wait for it to end, or choose another output)");
}

void ReleaseLocks(State& s) {
  for (const int fd : s.locks) close(fd);
  s.locks.clear();
}

void (*g_after_rename)(size_t) = nullptr;

State& S() {
  static State* s = new State;  // never destroyed: used from destructors at exit
  return *s;
}

}  // namespace

void RegisterInput(const std::string& path) {
  State& s = S();
  const FileId id = Identify(path);
  if (Special(id, path)) return;
  std::lock_guard<std::mutex> lock(s.mutex);
  if (!s.open) return;  // identities are compared within one command's transaction
  for (const FileId& o : s.pending_outputs) {
    if (o.Same(id)) {
      throw InputError(path + ": is the same file as the output " + o.given +
                       "; an output must not overwrite an input");
    }
  }
  // The same file listed twice (or under two names) would be counted twice: refuse it.
  for (const FileId& i : s.inputs) {
    if (i.Same(id)) {
      throw InputError(path + ": is given twice as an input" +
                       (i.given == path ? std::string() : " (also as " + i.given + ")"));
    }
  }
  s.inputs.push_back(id);
}

void ForgetInput(const std::string& path) {
  State& s = S();
  const FileId id = Identify(path);
  std::lock_guard<std::mutex> lock(s.mutex);
  for (auto it = s.inputs.rbegin(); it != s.inputs.rend(); ++it) {
    if (it->Same(id)) {
      s.inputs.erase(std::next(it).base());
      return;
    }
  }
}

void RegisterOutput(const std::string& final_path) {
  State& s = S();
  const FileId id = Identify(final_path);
  if (Special(id, final_path)) return;
  std::lock_guard<std::mutex> lock(s.mutex);
  if (!s.open) return;
  for (const FileId& i : s.inputs) {
    if (i.Same(id)) {
      throw OutputError(final_path + ": is the same file as the input " + i.given +
                        "; an output must not overwrite an input");
    }
  }
  for (const FileId& o : s.pending_outputs) {
    if (o.Same(id)) {
      throw OutputError(final_path + ": is the same file as the output " + o.given +
                        "; each output needs its own file");
    }
  }
  // At most kMaxLocks descriptors: a run with more outputs locks its first ones, which a
  // second run onto the same set meets first all the same.
  if (s.locks.size() < kMaxLocks) {
    const int output_lock = OutputLock(id);
    if (output_lock >= 0) s.locks.push_back(output_lock);
  }
  s.pending_outputs.push_back(id);
}

OutputTransaction::OutputTransaction() {
  State& s = S();
  std::lock_guard<std::mutex> lock(s.mutex);
  if (s.open) throw std::logic_error("an OutputTransaction is already open");
  s.open = true;
  s.staged.clear();
  s.pending_outputs.clear();
  s.inputs.clear();
}

OutputTransaction::~OutputTransaction() {
  State& s = S();
  std::lock_guard<std::mutex> lock(s.mutex);
  if (!s.open) return;
  for (const auto& [temp, final_path] : s.staged) DiscardTempPath(temp);
  s.staged.clear();
  s.pending_outputs.clear();
  s.inputs.clear();
  ReleaseLocks(s);
  s.open = false;
}

void OutputTransaction::Commit() {
  State& s = S();
  std::lock_guard<std::mutex> lock(s.mutex);
  std::vector<std::string> renamed;
  for (size_t k = 0; k < s.staged.size(); ++k) {
    const auto& [temp, final_path] = s.staged[k];
    // Registered before the rename: a signal between two renames removes this one too.
    internal::RegisterRenamed(final_path);
    if (std::rename(temp.c_str(), final_path.c_str()) != 0) {
      const std::string reason = std::strerror(errno);
      // A copy: final_path refers into s.staged, which is cleared below.
      const std::string failed = final_path;
      for (const std::string& r : renamed) std::remove(r.c_str());
      for (size_t j = k; j < s.staged.size(); ++j) DiscardTempPath(s.staged[j].first);
      internal::ClearRenamed();
      s.staged.clear();
      s.pending_outputs.clear();
      s.inputs.clear();
      ReleaseLocks(s);
      s.open = false;
      throw OutputError(failed + ": cannot rename into place: " + reason +
                        " (every output of this run was removed)");
    }
    internal::ForgetTemp(temp);
    renamed.push_back(final_path);
    if (g_after_rename) g_after_rename(renamed.size());
  }
  internal::ClearRenamed();
  s.staged.clear();
  s.pending_outputs.clear();
  s.inputs.clear();
  ReleaseLocks(s);
  s.open = false;
}

namespace internal {

bool TransactionOpen() {
  State& s = S();
  std::lock_guard<std::mutex> lock(s.mutex);
  return s.open;
}

void SetAfterRenameHook(void (*hook)(size_t renamed)) { g_after_rename = hook; }

void StageCommit(const std::string& temp_path, const std::string& final_path) {
  State& s = S();
  std::lock_guard<std::mutex> lock(s.mutex);
  s.staged.emplace_back(temp_path, final_path);
}

}  // namespace internal
}  // namespace sdhcal
