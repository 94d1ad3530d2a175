#pragma once
// ReadError: a file that exists cannot be read because the system refuses (an I/O error, a
// permission). Like OutputError it is the environment's fault, not the input's: the CLI maps it to
// exit 4, so "fix the disk and rerun" is told apart from bad content (exit 2) and from a bug (3).
#include <filesystem>
#include <stdexcept>
#include <string>

namespace formbench {

class ReadError : public std::runtime_error {
 public:
  /// "PATH: ACTION: STRERROR(os_errno)", e.g. "out/runs/x.json: read failed: Input/output error".
  ReadError(std::filesystem::path path, const std::string& action, int os_errno);
  const std::filesystem::path& path() const { return path_; }
  int os_errno() const { return errno_; }

 private:
  std::filesystem::path path_;
  int errno_ = 0;
};

}  // namespace formbench
