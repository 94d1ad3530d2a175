#include <catch2/catch.hpp>
#include <filesystem>

#include "formbench/core/atomic_file.hpp"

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
