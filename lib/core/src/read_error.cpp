#include "formbench/core/read_error.hpp"

#include <cstring>

namespace formbench {

ReadError::ReadError(std::filesystem::path path, const std::string& action, int os_errno)
    : std::runtime_error(path.string() + ": " + action + ": " + std::strerror(os_errno)),
      path_(std::move(path)),
      errno_(os_errno) {}

}  // namespace formbench
