#pragma once
// Output files are whole or absent: written to a temporary sibling, flushed, then renamed. Every
// file formbench reads or writes goes through these two, so each system call is retried on EINTR
// and each failure names the path and the OS error in one place.
#include <filesystem>
#include <optional>
#include <string>

namespace formbench {

/// Write `content` to `path` atomically (temp file in the same folder + fsync + rename).
/// Throws OutputError (formbench/core/output_error.hpp) naming the path and the OS error.
void write_file_atomically(const std::filesystem::path& path, const std::string& content);

/// Read a whole file. Throws ReadError (formbench/core/read_error.hpp) naming the path and the
/// OS error when it cannot be opened or read, a missing file included.
std::string read_file(const std::filesystem::path& path);

/// The same, but nullopt when there is no such file (ENOENT, or a parent that is not a folder);
/// any other failure still throws ReadError.
std::optional<std::string> read_file_if_exists(const std::filesystem::path& path);

/// True when `name` is safe as a single path component: non-empty, no '/', '\\', NUL, not "." or
/// "..". Used for run ids and environment names that become file names.
bool is_safe_file_component(const std::string& name);

}  // namespace formbench
