#include "io/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <mutex>

#include "io/input_error.h"

namespace sdhcal {
namespace {

// Temporary paths live in a fixed table so the signal handler can unlink them without
// allocating. Slots are claimed and released under a mutex; the handler only reads.
constexpr int kMaxTemp = 64;
constexpr int kMaxPath = 4096;
char g_temp_paths[kMaxTemp][kMaxPath];
std::atomic<bool> g_temp_used[kMaxTemp];
std::mutex g_temp_mutex;
std::atomic<unsigned> g_counter{0};

void Register(const std::string& path) {
  std::lock_guard<std::mutex> lock(g_temp_mutex);
  if (path.size() >= kMaxPath) return;
  for (int s = 0; s < kMaxTemp; ++s) {
    if (!g_temp_used[s].load()) {
      std::memcpy(g_temp_paths[s], path.c_str(), path.size() + 1);
      g_temp_used[s].store(true);
      return;
    }
  }
}

void Unregister(const std::string& path) {
  std::lock_guard<std::mutex> lock(g_temp_mutex);
  for (int s = 0; s < kMaxTemp; ++s) {
    if (g_temp_used[s].load() && path == g_temp_paths[s]) g_temp_used[s].store(false);
  }
}

void CleanupOnSignal(int sig) {
  for (int s = 0; s < kMaxTemp; ++s) {
    if (g_temp_used[s].load()) unlink(g_temp_paths[s]);
  }
  const char msg[] = "sdhcal: interrupted; partial outputs removed\n";
  ssize_t ignored = write(STDERR_FILENO, msg, sizeof msg - 1);
  (void)ignored;
  _exit(128 + sig);
}

std::string Reason() { return std::strerror(errno); }

// True when `path` exists and is not a regular file (a device such as /dev/full or
// /dev/stdout, a FIFO): renaming a temporary file onto it would replace the device node.
bool IsSpecialFile(const std::string& path) {
  struct stat st {};
  return stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode);
}

}  // namespace

std::string MakeTempPath(const std::string& final_path) {
  if (IsSpecialFile(final_path)) {
    throw OutputError(final_path + ": not a regular file (this output cannot be streamed to a "
                      "device or pipe)");
  }
  std::string path = final_path + ".tmp." + std::to_string(getpid()) + "." +
                     std::to_string(g_counter.fetch_add(1));
  Register(path);
  return path;
}

void CommitTempPath(const std::string& temp_path, const std::string& final_path) {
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
    sigaction(SIGINT, &sa, nullptr);
    sigaction(SIGTERM, &sa, nullptr);
    sigaction(SIGHUP, &sa, nullptr);
  });
}

}  // namespace sdhcal
