#pragma once
// Output files are whole or absent: written to a temporary sibling, flushed, then renamed.
#include <filesystem>
#include <string>

namespace formbench {

/// Write `content` to `path` atomically (temp file in the same folder + fsync + rename).
/// Throws OutputError (formbench/core/output_error.hpp) naming the path and the OS error.
void write_file_atomically(const std::filesystem::path& path, const std::string& content);

/// Read a whole file; throws std::runtime_error naming the path on failure.
std::string read_file(const std::filesystem::path& path);

/// True when `name` is safe as a single path component: non-empty, no '/', '\\', NUL, not "." or
/// "..". Used for run ids and environment names that become file names.
bool is_safe_file_component(const std::string& name);

}  // namespace formbench
