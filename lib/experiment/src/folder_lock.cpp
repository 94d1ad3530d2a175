#include "formbench/experiment/folder_lock.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <condition_variable>
#include <ctime>
#include <iostream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "formbench/core/atomic_file.hpp"
#include "formbench/core/output_error.hpp"
#include "formbench/core/read_error.hpp"
#include "host_and_time.hpp"

namespace formbench {
namespace fs = std::filesystem;

namespace {

/// A file of /proc: "" when it cannot be read (the process is gone).
std::string read_proc_text(const fs::path& file) {
  try {
    return read_file_if_exists(file).value_or("");
  } catch (const ReadError&) {
    return "";
  }
}

double seconds(const timespec& t) { return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec); }

/// Field 22 of /proc/<pid>/stat (start time in clock ticks since boot), 0 when unknown.
long long process_start_ticks(long pid) {
  const std::string stat = read_proc_text("/proc/" + std::to_string(pid) + "/stat");
  const auto close = stat.rfind(')');  // the command name may hold spaces and parentheses
  if (close == std::string::npos) return 0;
  std::istringstream fields(stat.substr(close + 1));
  std::string field;
  for (int i = 3; i <= 22 && fields >> field; ++i)
    if (i == 22) return std::atoll(field.c_str());
  return 0;
}

/// A holder on this host is alive while its pid exists and, when both are known, started when
/// the lock says (else the pid was reused after the holder died).
bool alive_here(const LockHolder& h) {
  if (h.pid <= 0) return false;
  if (::kill(static_cast<pid_t>(h.pid), 0) != 0 && errno == ESRCH) return false;
  if (h.process_start != 0) {
    const long long now = process_start_ticks(h.pid);
    if (now != 0 && now != h.process_start) return false;
  }
  return true;
}

enum class LockState { kFree, kStale, kHeld, kUnreadable };

struct LockReading {
  LockState state = LockState::kFree;
  std::optional<LockHolder> holder;
  std::string content;
  timespec mtime{};   ///< last refresh by the holder
  double idle_s = 0;  ///< seconds since then
};

/// The lock in `file`. `fs_now` is the file system's clock (the mtime of a file just written next
/// to it, so that another host's clock skew does not count), or nullopt for this host's clock.
/// A lock from this host is stale when its holder is gone; one from another host when it has not
/// been refreshed for `stale_after`.
LockReading read_lock(const fs::path& file, std::optional<timespec> fs_now, std::chrono::seconds stale_after) {
  LockReading r;
  std::optional<std::string> content = read_file_if_exists(file);  // a ReadError is exit 4, never "free"
  if (!content) return r;  // absent (or released just now)
  r.content = std::move(*content);
  struct stat st {};
  if (::stat(file.c_str(), &st) == 0) {
    r.mtime = st.st_mtim;
    timespec now{};
    if (fs_now) now = *fs_now;
    else ::clock_gettime(CLOCK_REALTIME, &now);
    r.idle_s = seconds(now) - seconds(r.mtime);
  }
  try {
    const nlohmann::json j = nlohmann::json::parse(r.content);
    LockHolder h;
    h.pid = j.at("pid").get<long>();
    h.host = j.at("host").get<std::string>();
    h.start_time = j.value("start_time", std::string());
    h.command = j.value("command", std::string());
    h.process_start = j.value("process_start", 0LL);
    r.holder = h;
    const bool stale = h.host == this_host() ? !alive_here(h) : r.idle_s > static_cast<double>(stale_after.count());
    r.state = stale ? LockState::kStale : LockState::kHeld;
  } catch (const std::exception&) {
    r.state = LockState::kUnreadable;
  }
  return r;
}

std::string busy_message(const fs::path& folder, const fs::path& file, const LockHolder& h,
                         const FolderLockOptions& o) {
  std::string m = folder.string() + ": the folder is in use by another formbench, " + describe(h) +
                  " (lock file " + file.string() + "): wait for it to finish, pass --wait to queue behind it, "
                  "or write elsewhere with --out";
  if (h.host != this_host())
    m += "; a lock from another host is taken over once it has not been refreshed for " +
         std::to_string(o.stale_after.count()) + " s";
  return m;
}

std::string why_stale(const LockReading& r, const FolderLockOptions& o) {
  if (r.holder->host == this_host()) return "that process is no longer running";
  return "it was last refreshed " + std::to_string(static_cast<long long>(r.idle_s)) +
         " s ago (its holder refreshes it every " + std::to_string(o.heartbeat.count() / 1000) + " s)";
}

/// Remove `file` if it is still the lock judged stale (same content, not refreshed since),
/// serialised by an flock on the folder so that two processes taking over the same stale lock
/// cannot remove each other's new one. True if removed.
bool remove_stale(const fs::path& folder, const fs::path& file, const LockReading& stale) {
  const int dir = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  // Without the flock (a file system that has none) the window is a few microseconds wide.
  const bool locked = dir >= 0 && ::flock(dir, LOCK_EX) == 0;
  std::optional<std::string> now;
  std::exception_ptr read_error;
  try {
    now = read_file_if_exists(file);
  } catch (const ReadError&) {
    read_error = std::current_exception();
  }
  struct stat st {};
  const bool same = now && *now == stale.content && ::stat(file.c_str(), &st) == 0 &&
                    st.st_mtim.tv_sec == stale.mtime.tv_sec && st.st_mtim.tv_nsec == stale.mtime.tv_nsec;
  const bool removed = same && ::unlink(file.c_str()) == 0;
  if (locked) ::flock(dir, LOCK_UN);
  if (dir >= 0) ::close(dir);
  if (read_error) std::rethrow_exception(read_error);
  return removed;
}

/// Write `content` to a new file `path` (`flag`: O_TRUNC or O_EXCL), each call retried on EINTR,
/// a short write continued; the errno of a failure, or 0. `identity` gets the file's device and
/// inode.
int write_whole(const fs::path& path, const std::string& content, int flag, FileIdentity& identity) {
  int fd = -1;
  do fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_CLOEXEC | flag, 0644);
  while (fd < 0 && errno == EINTR);
  if (fd < 0) return errno;
  struct stat st {};
  if (::fstat(fd, &st) == 0) identity = {st.st_dev, st.st_ino};
  int err = 0;
  for (std::size_t done = 0; done < content.size() && err == 0;) {
    const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
    if (n >= 0) done += static_cast<std::size_t>(n);
    else if (errno != EINTR) err = errno;
  }
  if (::close(fd) != 0 && err == 0 && errno != EINTR) err = errno;
  if (err != 0 && flag == O_EXCL) ::unlink(path.c_str());
  return err;
}

/// Create `file` holding `content` unless it exists: written whole under a private name, then
/// linked into place (link fails when the name exists), so the lock is never seen half written.
/// False when the file exists; `fs_now` gets the file system's time of the attempt. Throws
/// OutputError when the lock cannot be written.
bool try_create_lock(const fs::path& file, const std::string& content, timespec& fs_now, FileIdentity& identity) {
  static std::atomic<unsigned> counter{0};
  const fs::path tmp = file.string() + ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter++);
  int err = write_whole(tmp, content, O_TRUNC, identity);
  struct stat st {};
  if (err == 0 && ::stat(tmp.c_str(), &st) == 0) fs_now = st.st_mtim;
  else ::clock_gettime(CLOCK_REALTIME, &fs_now);
  bool linked = err == 0 && ::link(tmp.c_str(), file.c_str()) == 0;
  if (err == 0 && !linked && errno != EEXIST) err = errno;
  ::unlink(tmp.c_str());
  if (err == EPERM || err == ENOTSUP || err == ENOSYS) {
    // A file system without hard links: exclusive create, then write (a reader may see it empty
    // for a moment: read_lock then reports it unreadable and the caller says so).
    err = write_whole(file, content, O_EXCL, identity);
    linked = err == 0;
    if (err == EEXIST) err = 0;
  }
  if (err != 0) throw OutputError(file, "cannot create the lock file", err);
  return linked;
}

}  // namespace

/// Refreshes the lock's mtime every `interval` until stopped: how another host tells a live
/// holder from a dead one.
class FolderLock::Heartbeat {
 public:
  Heartbeat(fs::path file, std::chrono::milliseconds interval)
      : thread_([this, file = std::move(file), interval] {
          std::unique_lock<std::mutex> lock(mutex_);
          while (!cv_.wait_for(lock, interval, [this] { return stop_; }))
            ::utimensat(AT_FDCWD, file.c_str(), nullptr, 0);  // both times to now (the server's on NFS)
        }) {}
  ~Heartbeat() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stop_ = true;
    }
    cv_.notify_all();
    thread_.join();
  }

 private:
  std::mutex mutex_;
  std::condition_variable cv_;
  bool stop_ = false;
  std::thread thread_;  ///< last: starts once the members it uses exist
};

std::string describe(const LockHolder& h) {
  if (h.pid <= 0) return "an unknown holder (the lock file cannot be read)";
  std::string s = "pid " + std::to_string(h.pid) + " on host " + h.host;
  if (!h.command.empty() || !h.start_time.empty()) {
    s += " (" + h.command;
    if (!h.start_time.empty()) s += (h.command.empty() ? "since " : ", since ") + h.start_time;
    s += ")";
  }
  return s;
}

FolderBusyError::FolderBusyError(fs::path lock_file, std::optional<LockHolder> holder,
                                 const std::string& message)
    : std::runtime_error(message), lock_file_(std::move(lock_file)), holder_(std::move(holder)) {}

FolderLock::FolderLock(const fs::path& folder, const FolderLockOptions& options)
    : file_(folder / kFileName) {
  const long pid = static_cast<long>(::getpid());
  content_ = nlohmann::json({{"pid", pid},
                             {"host", this_host()},
                             {"start_time", utc_now()},
                             {"command", options.command},
                             {"process_start", process_start_ticks(pid)}})
                 .dump() + "\n";
  bool told_waiting = false;
  int stale_attempts = 0;
  while (true) {
    timespec fs_now{};
    if (try_create_lock(file_, content_, fs_now, identity_)) break;
    const LockReading r = read_lock(file_, fs_now, options.stale_after);
    if (r.state == LockState::kFree) continue;  // released between our attempt and the read
    if (r.state == LockState::kStale) {
      if (remove_stale(folder, file_, r)) {
        std::cerr << "formbench: note: took over the stale lock " << file_.string() << " of "
                  << describe(*r.holder) << ": " << why_stale(r, options) << "\n";
      } else if (++stale_attempts > 100) {
        throw OutputError(file_, "cannot remove the stale lock file", errno);
      }
      continue;
    }
    if (r.state == LockState::kUnreadable)
      throw FolderBusyError(file_, std::nullopt,
                            file_.string() + ": the lock file cannot be read; if no formbench writes into " +
                                folder.string() + ", delete it");
    if (!options.wait) throw FolderBusyError(file_, r.holder, busy_message(folder, file_, *r.holder, options));
    if (!told_waiting) {
      std::cerr << "formbench: waiting for " << describe(*r.holder) << " to release " << file_.string()
                << " (--wait)\n";
      told_waiting = true;
    }
    std::this_thread::sleep_for(options.poll);
  }
  heartbeat_ = std::make_unique<Heartbeat>(file_, options.heartbeat);
}

FolderLock::~FolderLock() {
  heartbeat_.reset();
  // Only our own lock: never remove one another process took over (wrongly) in the meantime. It
  // is ours while it is the file we created and holds what we wrote; when it cannot be read (an
  // I/O error) the file's identity decides, so that a failed read never leaves the lock behind.
  struct stat st {};
  if (::stat(file_.c_str(), &st) != 0 || st.st_dev != identity_.device || st.st_ino != identity_.inode) return;
  try {
    if (read_file_if_exists(file_) != content_) return;
  } catch (const ReadError&) {
  }
  ::unlink(file_.c_str());
}

std::optional<LockHolder> live_lock_holder(const fs::path& folder) {
  const LockReading r = read_lock(folder / FolderLock::kFileName, std::nullopt, FolderLockOptions{}.stale_after);
  if (r.state == LockState::kHeld) return r.holder;
  if (r.state == LockState::kUnreadable) return LockHolder{};
  return std::nullopt;
}

}  // namespace formbench
