#include <catch2/catch.hpp>

#include "formbench/core/random.hpp"

using namespace formbench;

TEST_CASE("Rng is reproducible and in range", "[core][random]") {
  Rng a(42), b(42), c(43);
  double sum = 0;
  for (int i = 0; i < 10000; ++i) {
    const double x = a.uniform01();
    CHECK(x == b.uniform01());
    REQUIRE(x >= 0.0);
    REQUIRE(x < 1.0);
    sum += x;
  }
  CHECK(sum / 10000 == Approx(0.5).margin(0.02));
  CHECK(a.uniform01() != c.uniform01());
  double m = 0, s2 = 0;
  Rng n(7);
  for (int i = 0; i < 20000; ++i) {
    const double z = n.normal();
    m += z;
    s2 += z * z;
  }
  CHECK(m / 20000 == Approx(0.0).margin(0.03));
  CHECK(s2 / 20000 == Approx(1.0).margin(0.05));
  Rng k(3);
  for (int i = 0; i < 1000; ++i) REQUIRE(k.below(7) < 7);
}

TEST_CASE("derive_seed depends on every label and their boundaries", "[core][random]") {
  const auto s = derive_seed(2026, {"env1", "FP-AW", "protection", "0"});
  CHECK(s == derive_seed(2026, {"env1", "FP-AW", "protection", "0"}));
  CHECK(s != derive_seed(2027, {"env1", "FP-AW", "protection", "0"}));
  CHECK(s != derive_seed(2026, {"env1", "FP-AW", "protection", "1"}));
  CHECK(derive_seed(1, {"ab", "c"}) != derive_seed(1, {"a", "bc"}));
}
