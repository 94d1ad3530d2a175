#pragma once
// OutputError: an output that cannot be written (disk full, read-only or permission denied, a
// path that is a file). The environment's fault, not the input's and not formbench's: the CLI
// maps it to its own exit code (4) so scripts can tell "make room and rerun" from a bug.
#include <filesystem>
#include <stdexcept>
#include <string>

namespace formbench {

class OutputError : public std::runtime_error {
 public:
  /// "PATH: ACTION: STRERROR(os_errno)", e.g. "out/runs/x.json: write failed: No space left on device".
  OutputError(std::filesystem::path path, const std::string& action, int os_errno);
  /// For a reason with no errno ("exists and is not a folder").
  OutputError(std::filesystem::path path, const std::string& reason);
  const std::filesystem::path& path() const { return path_; }
  int os_errno() const { return errno_; }  ///< 0 when there is none

 private:
  std::filesystem::path path_;
  int errno_ = 0;
};

}  // namespace formbench
