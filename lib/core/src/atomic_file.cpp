#include "formbench/core/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>

#include "formbench/core/output_error.hpp"
#include "formbench/core/read_error.hpp"

namespace formbench {
namespace fs = std::filesystem;

namespace {

/// `call()` again while it fails with EINTR (a signal arrived before it did anything).
template <class Call>
auto retry_on_eintr(Call call) {
  auto r = call();
  while (r < 0 && errno == EINTR) r = call();
  return r;
}

/// Open `path` for reading; -1 with errno set on failure.
int open_for_reading(const fs::path& path) {
  return retry_on_eintr([&] { return ::open(path.c_str(), O_RDONLY | O_CLOEXEC); });
}

/// Read all of `fd` into `out`; 0, or the errno of the failed read.
int read_all(int fd, std::string& out) {
  struct stat st {};
  if (::fstat(fd, &st) == 0 && st.st_size > 0) out.reserve(static_cast<std::size_t>(st.st_size));
  char buf[65536];
  while (true) {
    const ssize_t n = retry_on_eintr([&] { return ::read(fd, buf, sizeof buf); });
    if (n < 0) return errno;
    if (n == 0) return 0;
    out.append(buf, static_cast<std::size_t>(n));
  }
}

std::string read_open_file(const fs::path& path, int fd) {
  std::string content;
  const int err = read_all(fd, content);
  ::close(fd);  // read-only: nothing is lost when close fails
  if (err != 0) throw ReadError(path, "read failed", err);
  return content;
}

}  // namespace

void write_file_atomically(const fs::path& path, const std::string& content) {
  static std::atomic<unsigned> counter{0};
  const fs::path tmp = path.string() + ".tmp." + std::to_string(::getpid()) + "." +
                       std::to_string(counter.fetch_add(1));
  const int fd =
      retry_on_eintr([&] { return ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644); });
  if (fd < 0) throw OutputError(path, "cannot create file", errno);
  const char* p = content.data();
  std::size_t left = content.size();
  while (left > 0) {
    const ssize_t n = retry_on_eintr([&] { return ::write(fd, p, left); });
    if (n < 0) {
      const int err = errno;
      ::close(fd);
      ::unlink(tmp.c_str());
      throw OutputError(path, "write failed", err);
    }
    p += n;  // a short write (a signal, a nearly full disk) goes on with the rest
    left -= static_cast<std::size_t>(n);
  }
  // Close even when fsync fails (no descriptor leaks in a long batch); the first error wins. A
  // close interrupted by a signal has still closed the descriptor on Linux, and the data is
  // already on disk: not an error, and never retried (the number may belong to another file).
  int err = retry_on_eintr([&] { return ::fsync(fd); }) != 0 ? errno : 0;
  if (::close(fd) != 0 && err == 0 && errno != EINTR) err = errno;
  if (err != 0) {
    ::unlink(tmp.c_str());
    throw OutputError(path, "flush failed", err);
  }
  if (retry_on_eintr([&] { return ::rename(tmp.c_str(), path.c_str()); }) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    throw OutputError(path, "rename failed", err);
  }
}

std::string read_file(const fs::path& path) {
  const int fd = open_for_reading(path);
  if (fd < 0) throw ReadError(path, "cannot open", errno);
  return read_open_file(path, fd);
}

std::optional<std::string> read_file_if_exists(const fs::path& path) {
  const int fd = open_for_reading(path);
  if (fd < 0) {
    if (errno == ENOENT || errno == ENOTDIR) return std::nullopt;
    throw ReadError(path, "cannot open", errno);
  }
  return read_open_file(path, fd);
}

bool is_safe_file_component(const std::string& name) {
  if (name.empty() || name == "." || name == ".." || name.size() > 200) return false;
  for (char c : name)
    if (c == '/' || c == '\\' || c == '\0' || static_cast<unsigned char>(c) < 0x20) return false;
  return true;
}

}  // namespace formbench
