#include <unistd.h>

#include <catch2/catch.hpp>
#include <cerrno>
#include <filesystem>

#include "formbench/core/atomic_file.hpp"
#include "formbench/core/read_error.hpp"

using namespace formbench;

TEST_CASE("atomic writes leave a whole file and no temporaries", "[core][file]") {
  const auto dir = std::filesystem::temp_directory_path() / ("formbench-atomic-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  write_file_atomically(dir / "a.json", "first");
  write_file_atomically(dir / "a.json", "second");
  CHECK(read_file(dir / "a.json") == "second");
  int files = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++files;
  CHECK(files == 1);
  CHECK_THROWS(write_file_atomically(dir / "missing-dir" / "b.json", "x"));
  std::filesystem::remove_all(dir);
}

TEST_CASE("unsafe file components are rejected", "[core][file]") {
  CHECK(is_safe_file_component("env1__FP-AW__protection__t0"));
  for (const char* bad : {"", ".", "..", "a/b", "../x", "a\\b"}) CHECK_FALSE(is_safe_file_component(bad));
}

TEST_CASE("read_file names the path and the OS error, read_file_if_exists tells a missing file apart",
          "[core][file]") {
  const auto dir = std::filesystem::temp_directory_path() / ("formbench-read-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string big(200000, 'x');  // several reads of the 64 KiB buffer
  write_file_atomically(dir / "big.txt", big);
  CHECK(read_file(dir / "big.txt") == big);
  CHECK(read_file_if_exists(dir / "big.txt") == big);
  CHECK_FALSE(read_file_if_exists(dir / "absent.txt").has_value());
  CHECK_FALSE(read_file_if_exists(dir / "big.txt" / "under-a-file").has_value());
  try {
    (void)read_file(dir / "absent.txt");
    FAIL("no ReadError");
  } catch (const ReadError& e) {
    CHECK(e.os_errno() == ENOENT);
    CHECK(std::string(e.what()) == (dir / "absent.txt").string() + ": cannot open: No such file or directory");
  }
  // A folder opens but cannot be read: an OS error, not "missing".
  try {
    (void)read_file_if_exists(dir);
    FAIL("no ReadError");
  } catch (const ReadError& e) {
    CHECK(e.os_errno() == EISDIR);
    CHECK(std::string(e.what()) == dir.string() + ": read failed: Is a directory");
  }
  std::filesystem::remove_all(dir);
}
