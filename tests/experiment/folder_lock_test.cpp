#include "formbench/experiment/folder_lock.hpp"

#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>

#include "formbench/core/atomic_file.hpp"
#include "formbench/core/output_error.hpp"
#include "scratch_folder.hpp"

using namespace formbench;
namespace fs = std::filesystem;

namespace {
fs::path fresh_folder(const std::string& name) { return scratch_folder("lock", name); }
}  // namespace

TEST_CASE("a folder lock is exclusive, names its holder and is removed when released", "[experiment][lock]") {
  const fs::path dir = fresh_folder("exclusive");
  {
    FolderLock first(dir, {"formbench run"});
    const auto lock = nlohmann::json::parse(read_file(dir / FolderLock::kFileName));
    CHECK(lock.at("pid") == ::getpid());
    CHECK(lock.at("command") == "formbench run");
    CHECK(lock.at("process_start").get<long long>() > 0);
    // Held by a live process (this one): a second lock fails and says by whom.
    try {
      FolderLock second(dir, {"formbench tables"});
      FAIL("the second lock was granted");
    } catch (const FolderBusyError& e) {
      REQUIRE(e.holder());
      CHECK(e.holder()->pid == ::getpid());
      CHECK(std::string(e.what()).find("in use by another formbench, pid " + std::to_string(::getpid())) !=
            std::string::npos);
    }
    REQUIRE(live_lock_holder(dir));
    CHECK(live_lock_holder(dir)->command == "formbench run");
  }
  CHECK_FALSE(fs::exists(dir / FolderLock::kFileName));
  CHECK_FALSE(live_lock_holder(dir));
  // Only the lock file is left behind while held: no temporaries.
  FolderLock again(dir, {});
  int files = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++files;
  CHECK(files == 1);
}

TEST_CASE("a lock is not removed by a holder whose lock was replaced", "[experiment][lock]") {
  const fs::path dir = fresh_folder("replaced");
  {
    FolderLock mine(dir, {});
    std::ofstream(dir / FolderLock::kFileName, std::ios::trunc) << "{\"pid\": 1, \"host\": \"elsewhere\"}";
  }
  CHECK(fs::exists(dir / FolderLock::kFileName));
  CHECK(live_lock_holder(dir)->host == "elsewhere");
}

TEST_CASE("a lock in a folder that does not exist is an OutputError", "[experiment][lock]") {
  CHECK_THROWS_AS(FolderLock(fresh_folder("gone") / "missing", {}), OutputError);
}

TEST_CASE("a held lock is refreshed, and another host's lock is stale once it is not", "[experiment][lock]") {
  const fs::path dir = fresh_folder("heartbeat");
  const fs::path file = dir / FolderLock::kFileName;
  FolderLockOptions fast;
  fast.heartbeat = std::chrono::milliseconds(20);
  {
    FolderLock lock(dir, fast);
    const auto old = fs::file_time_type::clock::now() - std::chrono::hours(1);
    fs::last_write_time(file, old);
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    CHECK(fs::last_write_time(file) > old + std::chrono::minutes(59));
  }
  // Another host's lock: held while fresh, taken over once older than stale_after.
  std::ofstream(file) << R"({"pid": 4242, "host": "elsewhere", "command": "formbench run"})";
  FolderLockOptions o;
  o.stale_after = std::chrono::seconds(60);
  CHECK_THROWS_AS(FolderLock(dir, o), FolderBusyError);
  fs::last_write_time(file, fs::file_time_type::clock::now() - std::chrono::seconds(61));
  CHECK(live_lock_holder(dir));  // 61 s is still live under the default 120 s
  {
    FolderLock taken(dir, o);
    CHECK(nlohmann::json::parse(read_file(file)).at("pid") == ::getpid());
  }
  CHECK_FALSE(fs::exists(file));
}
