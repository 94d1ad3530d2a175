#pragma once
// One folder, one writer: `formbench run`, `merge` and `tables` hold FOLDER/formbench.lock while
// they write into FOLDER, so two of them never redo each other's work or replace each other's
// files. The lock file is created whole (written aside, then hard-linked into place: link fails
// when the name exists) and names its holder: pid, host, start time, command. The holder
// refreshes its mtime every `heartbeat`. A stale lock is taken over with a note on stderr: one from
// this host whose process is gone (killed with SIGKILL, a crash), or one from another host (whose
// pid means nothing here) not refreshed for `stale_after` (the node died or the job was killed).
// The layout and exit codes are in docs/results.md.
#include <chrono>
#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

namespace formbench {

/// A file's device and inode: tells the lock file we created from one made later.
struct FileIdentity {
  unsigned long long device = 0, inode = 0;
};

/// Who holds a folder's lock (the content of formbench.lock).
struct LockHolder {
  long pid = 0;
  std::string host;
  std::string start_time;          ///< UTC, ISO 8601
  std::string command;             ///< "formbench run", "formbench merge", ...
  long long process_start = 0;     ///< the holder's start in clock ticks since boot (0 = unknown):
                                   ///< tells a reused pid from the holder
};

/// "pid 123 on host h (formbench run, since 2026-01-01T00:00:00Z)".
std::string describe(const LockHolder& holder);

/// The folder is locked by another live formbench (or its lock file cannot be read). The CLI
/// maps it to exit code 5.
class FolderBusyError : public std::runtime_error {
 public:
  FolderBusyError(std::filesystem::path lock_file, std::optional<LockHolder> holder,
                  const std::string& message);
  const std::filesystem::path& lock_file() const { return lock_file_; }
  const std::optional<LockHolder>& holder() const { return holder_; }

 private:
  std::filesystem::path lock_file_;
  std::optional<LockHolder> holder_;
};

struct FolderLockOptions {
  std::string command = "formbench";  ///< recorded in the lock
  bool wait = false;                  ///< poll until the holder is done instead of failing
  std::chrono::milliseconds poll{1000};
  std::chrono::milliseconds heartbeat{10'000};  ///< how often the holder refreshes the lock's mtime
  std::chrono::seconds stale_after{120};        ///< another host's lock unrefreshed this long is stale
};

class FolderLock {
 public:
  static constexpr const char* kFileName = "formbench.lock";

  /// Take the lock of `folder`, an existing folder. Throws FolderBusyError when a live process
  /// holds it (unless options.wait: then waits, with a note on stderr), OutputError when the lock
  /// file cannot be written, ReadError when an existing one cannot be read. A stale lock is taken
  /// over with a note on stderr.
  FolderLock(const std::filesystem::path& folder, const FolderLockOptions& options);
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;
  /// Removes the lock file if it is still ours.
  ~FolderLock();

  const std::filesystem::path& file() const { return file_; }

 private:
  class Heartbeat;
  std::filesystem::path file_;
  std::string content_;  ///< what we wrote: the lock is removed only while it holds this
  FileIdentity identity_;  ///< and while it is the file we created
  std::unique_ptr<Heartbeat> heartbeat_;
};

/// The live holder of `folder`'s lock, or nullopt when the folder is free (no lock, or a stale
/// one). Reads only: for `run --dry-run`. A lock file that cannot be parsed counts as held.
std::optional<LockHolder> live_lock_holder(const std::filesystem::path& folder);

}  // namespace formbench
