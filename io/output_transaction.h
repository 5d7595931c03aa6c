// All-or-nothing outputs, and outputs that must not be the same file as another output or an
// input (issue 16, classes 3 and 4).
//
// While an OutputTransaction is open, committing an AtomicFile (or CommitTempPath) does not
// rename it: the finished temporary file is staged. OutputTransaction::Commit() renames every
// staged file into place once all of them were written. If the transaction ends without
// Commit() (an exception), or a signal arrives at any point, every staged temporary file and
// every file the transaction already renamed is removed: a command's outputs appear together
// or not at all.
#pragma once

#include <string>

namespace sdhcal {

class OutputTransaction {
 public:
  /// Opens the process's transaction. Throws std::logic_error if one is already open.
  OutputTransaction();
  /// Without Commit(): removes the staged files.
  ~OutputTransaction();
  OutputTransaction(const OutputTransaction&) = delete;
  OutputTransaction& operator=(const OutputTransaction&) = delete;

  /// Renames every staged file into place, in staging order. If a rename fails, the files
  /// already renamed and the ones still staged are removed and OutputError is thrown.
  void Commit();
};

/// Records `path` as an input of the open transaction (readers call it when they open a
/// file; without a transaction, e.g. in library use, nothing is recorded). Throws InputError
/// if it is the same file as an output of the transaction, or as an input already recorded
/// (a file listed twice would count its events twice).
void RegisterInput(const std::string& path);
/// Removes the latest record of `path` as an input (a file opened once to count its events
/// and then again to read them is one input, not two).
void ForgetInput(const std::string& path);

/// Records `final_path` as an output of the open transaction (AtomicFile and MakeTempPath
/// call it). Throws OutputError if it is the same file as an input or another output of the
/// transaction. Identity: device and inode for existing files, else the canonical path after
/// following symlinks. Device nodes and pipes are exempt.
void RegisterOutput(const std::string& final_path);

namespace internal {
/// True if a transaction is open; then StageCommit records (temp, final) instead of renaming.
bool TransactionOpen();
void StageCommit(const std::string& temp_path, const std::string& final_path);
/// The signal handler's table of files renamed by an uncommitted transaction (atomic_file.cc).
void RegisterRenamed(const std::string& final_path);
void ClearRenamed();
/// Drops a temporary path from the signal handler's table after it was renamed.
void ForgetTemp(const std::string& temp_path);
/// Tests only: called with the count of files renamed so far after each rename of Commit(),
/// to deliver a signal between two renames. nullptr (the default) = none.
void SetAfterRenameHook(void (*hook)(size_t renamed));
}  // namespace internal

}  // namespace sdhcal
