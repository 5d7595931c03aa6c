// Write-then-rename outputs: a failed or interrupted run never leaves a half-written file
// under the final name.
#pragma once

#include <cstdio>
#include <string>
#include <string_view>

namespace sdhcal {

/// A temporary file "<final>.tmp.<pid>.<n>" in the final file's folder. Commit() flushes,
/// fsyncs and renames it onto the final path (inside an OutputTransaction it is staged and
/// renamed with the command's other outputs); the destructor deletes it if not committed.
/// The final path is registered as an output (io/output_transaction.h: refused if it is the
/// same file as an input or another output). Temporary paths are also registered so that
/// the signal handler
/// (InstallCleanupSignalHandlers) can remove them. A final path that already exists and is
/// not a regular file (/dev/stdout, /dev/full, a FIFO) is written directly instead: there
/// is nothing to rename, and renaming would replace the device node.
class AtomicFile {
 public:
  /// Opens the temporary file for writing. Throws OutputError if it cannot be created.
  explicit AtomicFile(std::string final_path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  /// The stdio stream to write to (fully buffered). Null after Commit().
  std::FILE* stream() const { return file_; }
  const std::string& temp_path() const { return temp_path_; }
  const std::string& final_path() const { return final_path_; }

  /// Writes bytes; throws OutputError naming the final file on failure (e.g. disk full).
  void Write(std::string_view bytes);
  /// Flushes, closes and renames into place. Throws OutputError on failure (temp removed).
  void Commit();

 private:
  std::string final_path_;
  std::string temp_path_;
  std::FILE* file_ = nullptr;
  bool committed_ = false;
};

/// Returns a fresh temporary path next to `final_path` and registers it for signal cleanup.
/// Throws OutputError when `final_path` exists and is not a regular file.
/// For writers that create the file through another library (HDF5). Pair with
/// CommitTempPath / DiscardTempPath.
/// The temporary name is `<final>.tmp.<pid>.<n>`, with the final file name cut so that the
/// temporary one stays within NAME_MAX (255 bytes). An output that is a symbolic link is
/// written through it: the temporary file goes next to the link's target.
std::string MakeTempPath(const std::string& final_path);
/// Renames `temp_path` onto `final_path` (onto its target when it is a symbolic link);
/// throws OutputError on failure.
void CommitTempPath(const std::string& temp_path, const std::string& final_path);
/// Deletes `temp_path` (if present) and unregisters it.
void DiscardTempPath(const std::string& temp_path);

/// Writes `content` to `path` atomically.
void WriteFileAtomically(const std::string& path, std::string_view content);

/// Installs handlers for SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGUSR1/2, SIGPIPE, SIGALRM,
/// SIGVTALRM, SIGPROF, SIGXCPU and SIGXFSZ that delete every registered temporary file and
/// every file an uncommitted OutputTransaction already renamed (io/output_transaction.h),
/// print "interrupted" to stderr and exit with 128+signal. Idempotent.
void InstallCleanupSignalHandlers();

}  // namespace sdhcal
