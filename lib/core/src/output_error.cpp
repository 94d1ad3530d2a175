#include "formbench/core/output_error.hpp"

#include <cstring>

namespace formbench {

OutputError::OutputError(std::filesystem::path path, const std::string& action, int os_errno)
    : std::runtime_error(path.string() + ": " + action + ": " + std::strerror(os_errno)),
      path_(std::move(path)),
      errno_(os_errno) {}

OutputError::OutputError(std::filesystem::path path, const std::string& reason)
    : std::runtime_error(path.string() + ": " + reason), path_(std::move(path)) {}

}  // namespace formbench
