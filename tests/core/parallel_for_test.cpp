#include <catch2/catch.hpp>

#include <atomic>
#include <stdexcept>
#include <vector>

#include "formbench/core/parallel_for.hpp"
#include "formbench/core/random.hpp"

using namespace formbench;

TEST_CASE("parallel_for runs every index once and its slots do not depend on the threads", "[core][parallel]") {
  auto draw = [](int threads) {
    std::vector<double> out(1000, -1.0);
    std::vector<std::atomic<int>> visits(out.size());
    parallel_for(out.size(), threads, [&](std::size_t k) {
      Rng rng(derive_seed(7, {"slot", std::to_string(k)}));
      out[k] = rng.uniform01();
      visits[k].fetch_add(1);
    });
    for (const auto& v : visits) REQUIRE(v.load() == 1);
    return out;
  };
  const std::vector<double> one = draw(1);
  CHECK(draw(2) == one);
  CHECK(draw(7) == one);
  CHECK(draw(0) == one);
  int calls = 0;
  parallel_for(0, 4, [&](std::size_t) { ++calls; });
  CHECK(calls == 0);
}

TEST_CASE("parallel_for rethrows a body's exception after the threads stop", "[core][parallel]") {
  for (int threads : {1, 3}) {
    std::atomic<int> ran{0};
    CHECK_THROWS_WITH(parallel_for(100, threads,
                                   [&](std::size_t k) {
                                     ran.fetch_add(1);
                                     if (k == 10) throw std::runtime_error("slot 10 failed");
                                   }),
                      "slot 10 failed");
    CHECK(ran.load() >= 11);
  }
}

TEST_CASE("parallel_for starts no index once its cancel flag is set", "[core][parallel]") {
  for (int threads : {1, 3}) {
    INFO(threads << " threads");
    std::atomic<bool> cancel{true};
    std::atomic<int> ran{0};
    parallel_for(100, threads, [&](std::size_t) { ran.fetch_add(1); }, &cancel);
    CHECK(ran.load() == 0);
    // Set by a body: on one thread the next index never starts; on several, only those already
    // taken run (each worker checks the flag before it takes an index).
    cancel = false;
    std::atomic<int> after{0};
    parallel_for(
        100, threads,
        [&](std::size_t k) {
          if (cancel.load()) after.fetch_add(1);
          ran.fetch_add(1);
          if (k == 10) cancel = true;
        },
        &cancel);
    CHECK(ran.load() >= 11);
    CHECK(after.load() <= threads - 1);
    if (threads == 1) CHECK(ran.load() == 11);
  }
}
