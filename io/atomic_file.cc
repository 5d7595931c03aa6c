#include "io/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <string>
#include <mutex>

#include "io/input_error.h"
#include "io/output_transaction.h"

namespace sdhcal {
namespace {

// Paths the signal handler removes live in fixed tables so that it can unlink them without
// allocating: the temporary files, and the files an uncommitted transaction already renamed.
// Slots are claimed and released under a mutex; the handler only reads. A transaction stages
// every output of a command (the demo's report alone writes 16 files), hence the size; the
// table is zero-initialised BSS, so untouched slots cost no memory.
constexpr int kMaxTemp = 1024;
constexpr int kMaxPath = 4096;

struct PathTable {
  char paths[kMaxTemp][kMaxPath];
  std::atomic<bool> used[kMaxTemp];

  void Add(const std::string& path) {
    if (path.size() >= kMaxPath) {
      throw OutputError(path.substr(0, 200) + "...: output path longer than 4095 bytes");
    }
    for (int s = 0; s < kMaxTemp; ++s) {
      if (!used[s].load()) {
        std::memcpy(paths[s], path.c_str(), path.size() + 1);
        used[s].store(true);
        return;
      }
    }
    throw OutputError(path + ": more than 1024 outputs open at once");
  }
  void Remove(const std::string& path) {
    for (int s = 0; s < kMaxTemp; ++s) {
      if (used[s].load() && path == paths[s]) used[s].store(false);
    }
  }
  void UnlinkAll() {
    for (int s = 0; s < kMaxTemp; ++s) {
      if (used[s].load()) unlink(paths[s]);
    }
  }
};

PathTable g_temp, g_renamed;
std::mutex g_temp_mutex;
std::atomic<unsigned> g_counter{0};

void Register(const std::string& path) {
  std::lock_guard<std::mutex> lock(g_temp_mutex);
  g_temp.Add(path);
}

void Unregister(const std::string& path) {
  std::lock_guard<std::mutex> lock(g_temp_mutex);
  g_temp.Remove(path);
}

void CleanupOnSignal(int sig) {
  g_temp.UnlinkAll();
  g_renamed.UnlinkAll();
  const char msg[] = "sdhcal: interrupted; partial outputs removed\n";
  ssize_t ignored = write(STDERR_FILENO, msg, sizeof msg - 1);
  (void)ignored;
  _exit(128 + sig);
}

std::string Reason() { return std::strerror(errno); }

}  // namespace

namespace internal {

void RegisterRenamed(const std::string& final_path) {
  std::lock_guard<std::mutex> lock(g_temp_mutex);
  g_renamed.Add(final_path);
}

void ClearRenamed() {
  std::lock_guard<std::mutex> lock(g_temp_mutex);
  for (int s = 0; s < kMaxTemp; ++s) g_renamed.used[s].store(false);
}

void ForgetTemp(const std::string& temp_path) { Unregister(temp_path); }

}  // namespace internal

namespace {

// True when `path` exists and is not a regular file (a device such as /dev/full or
// /dev/stdout, a FIFO): renaming a temporary file onto it would replace the device node.
bool IsSpecialFile(const std::string& path) {
  struct stat st {};
  return stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode);
}

// The file an output really is (issue 35): an output that is a symbolic link is written
// through it, so the temporary file is made next to the link's target and renamed onto the
// target, and the link stays a link (renaming onto the link replaced it by a regular file
// and left the target's old content). A dangling link names the file it would create.
std::string OutputTarget(const std::string& final_path) {
  namespace fs = std::filesystem;
  fs::path p = final_path;
  std::error_code ec;
  for (int depth = 0; fs::is_symlink(fs::symlink_status(p, ec)); ++depth) {
    if (depth == 40) throw OutputError(final_path + ": too many levels of symbolic links");
    const fs::path link = fs::read_symlink(p, ec);
    if (ec) throw OutputError(final_path + ": cannot follow the symbolic link: " + ec.message());
    p = link.is_absolute() ? link : p.parent_path() / link;
  }
  return p == fs::path(final_path) ? final_path : fs::weakly_canonical(p, ec).string();
}

// Longest file name (not path) of a temporary file: NAME_MAX on Linux filesystems.
constexpr size_t kNameMax = 255;

}  // namespace

std::string MakeTempPath(const std::string& final_path) {
  if (IsSpecialFile(final_path)) {
    throw OutputError(final_path + ": not a regular file (this output cannot be streamed to a "
                      "device or pipe)");
  }
  RegisterOutput(final_path);
  const std::string target = OutputTarget(final_path);
  const std::string suffix = ".tmp." + std::to_string(getpid()) + "." +
                             std::to_string(g_counter.fetch_add(1));
  // A legal output name of up to 255 bytes keeps its temporary name within NAME_MAX too
  // (issue 35): the name is cut before the suffix, which alone makes it unique.
  const size_t slash = target.rfind('/');
  const size_t name_start = slash == std::string::npos ? 0 : slash + 1;
  std::string path = target;
  if (target.size() - name_start + suffix.size() > kNameMax) {
    path.resize(name_start + (kNameMax > suffix.size() ? kNameMax - suffix.size() : 0));
  }
  path += suffix;
  Register(path);
  return path;
}

void CommitTempPath(const std::string& temp_path, const std::string& given_path) {
  const std::string final_path = OutputTarget(given_path);
  if (internal::TransactionOpen()) {  // renamed with the command's other outputs
    internal::StageCommit(temp_path, final_path);
    return;
  }
  if (std::rename(temp_path.c_str(), final_path.c_str()) != 0) {
    const std::string reason = Reason();
    DiscardTempPath(temp_path);
    throw OutputError(final_path + ": cannot rename into place: " + reason);
  }
  Unregister(temp_path);
}

void DiscardTempPath(const std::string& temp_path) {
  std::remove(temp_path.c_str());
  Unregister(temp_path);
}

AtomicFile::AtomicFile(std::string final_path) : final_path_(std::move(final_path)) {
  if (IsSpecialFile(final_path_)) {  // a device or pipe: written directly
    RegisterOutput(final_path_);
    file_ = std::fopen(final_path_.c_str(), "wb");
    if (!file_) throw OutputError(final_path_ + ": cannot open output: " + Reason());
    std::setvbuf(file_, nullptr, _IOFBF, 1 << 20);
    return;
  }
  temp_path_ = MakeTempPath(final_path_);
  file_ = std::fopen(temp_path_.c_str(), "wb");
  if (!file_) {
    const std::string reason = Reason();
    Unregister(temp_path_);
    throw OutputError(final_path_ + ": cannot create output: " + reason);
  }
  std::setvbuf(file_, nullptr, _IOFBF, 1 << 20);
}

AtomicFile::~AtomicFile() {
  if (file_) std::fclose(file_);
  if (!committed_ && !temp_path_.empty()) DiscardTempPath(temp_path_);
}

void AtomicFile::Write(std::string_view bytes) {
  if (bytes.empty()) return;
  if (std::fwrite(bytes.data(), 1, bytes.size(), file_) != bytes.size()) {
    throw OutputError(final_path_ + ": write failed: " + Reason());
  }
}

void AtomicFile::Commit() {
  bool ok = std::fflush(file_) == 0 && !std::ferror(file_);
  std::string reason = ok ? "" : Reason();
  if (ok && fsync(fileno(file_)) != 0 && errno != EINVAL && errno != EROFS) {
    ok = false;
    reason = Reason();
  }
  if (std::fclose(file_) != 0 && ok) {
    ok = false;
    reason = Reason();
  }
  file_ = nullptr;
  if (!ok) throw OutputError(final_path_ + ": write failed: " + reason);
  if (!temp_path_.empty()) CommitTempPath(temp_path_, final_path_);
  committed_ = true;
}

void WriteFileAtomically(const std::string& path, std::string_view content) {
  AtomicFile out(path);
  out.Write(content);
  out.Commit();
}

void InstallCleanupSignalHandlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    struct sigaction sa {};
    sa.sa_handler = CleanupOnSignal;
    sigemptyset(&sa.sa_mask);
    // Every signal whose default action ends the process without a core dump of interest.
    // A signal the parent set to be ignored stays ignored (nohup, and SIGXFSZ under a file
    // size limit, where the write then fails with EFBIG and is reported as an error).
    for (int sig : {SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGUSR1, SIGUSR2, SIGPIPE, SIGALRM,
                    SIGVTALRM, SIGPROF, SIGXCPU, SIGXFSZ}) {
      struct sigaction old {};
      if (sigaction(sig, nullptr, &old) == 0 && old.sa_handler == SIG_IGN) continue;
      sigaction(sig, &sa, nullptr);
    }
  });
}

}  // namespace sdhcal
