#pragma once
// Where the shipped data (configs/, environments/) is for this binary: PREFIX/share/formbench
// next to an installed PREFIX/bin/formbench (cmake/Install.cmake), else the source tree it was
// built from (a binary run from its build folder).
#include <filesystem>
#include <string>

namespace formbench::cli {

/// The shipped file `relative` (e.g. "configs/claims/paper.yaml"); throws InputError naming
/// `what` and the places looked at when neither has it.
std::filesystem::path shipped_file(const std::string& relative, const std::string& what);

}  // namespace formbench::cli
