#pragma once
// The tests' scratch folders: formbench-<area>-<pid>/<name> in the temp directory, one per test
// case and process, emptied first so that a rerun starts from nothing.
#include <unistd.h>

#include <filesystem>
#include <string>

/// The empty scratch folder `name` of `area` (created, or left absent when `create` is false,
/// for a test of what creates it).
inline std::filesystem::path scratch_folder(const std::string& area, const std::string& name, bool create = true) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("formbench-" + area + "-" + std::to_string(::getpid())) / name;
  std::filesystem::remove_all(dir);
  if (create) std::filesystem::create_directories(dir);
  return dir;
}
