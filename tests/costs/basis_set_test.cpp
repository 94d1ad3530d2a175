// BasisSet: f(x) and the Theorem 1 matrix A agree with the individual functions, sigma_min(A)
// against a closed form, degenerate sets, and no allocation per call.
// GCC 12 reports a false -Wmaybe-uninitialized inside Eigen 3.4's blocked Householder code
// (TriangularMatrixVector.h), which the SVD and eigen solver here instantiate; silence it for
// this file only.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <catch2/catch.hpp>
#include <cmath>

#include "formbench/core/allocation_counter.hpp"
#include "formbench/core/random.hpp"
#include "formbench/costs/basis_set.hpp"
#include "paper_basis.hpp"

namespace {
double sigma_min(const Eigen::MatrixXd& a) {
  Eigen::JacobiSVD<Eigen::MatrixXd> workspace;
  return formbench::smallest_singular_value(a, workspace);
}
}  // namespace

using namespace formbench;

namespace {

struct Fixture {
  Vec2 payload{0.1, -0.05};
  std::vector<Vec2> threats{Vec2(1.0, 0.4), Vec2(-0.9, 0.6), Vec2(0.2, -0.8)};
  std::vector<Vec2> obstacles{Vec2(0.35, 0.2), Vec2(-0.4, -0.3)};
  Eigen::Matrix2Xd agents;
  Fixture() : agents(2, 4) {
    agents << 0.3, -0.2, 0.25, -0.3,
              0.25, 0.3, -0.3, -0.1;
  }
  CostContext context() const { return CostContext{payload, &threats, &obstacles}; }
};

}  // namespace

TEST_CASE("basis set fills f(x) and A column by column", "[basis_set]") {
  const Fixture fixture;
  const CostContext context = fixture.context();
  const BasisSet set(paper_basis_specs());
  REQUIRE(set.size() == 5);
  REQUIRE(set.names() == paper_basis_function_names());
  const Eigen::Index m = fixture.agents.cols();
  Eigen::VectorXd f(set.size()), f_only(set.size());
  Eigen::MatrixXd a(2 * m, set.size());
  set.values_and_gradients(fixture.agents, context, f, a);
  set.values(fixture.agents, context, f_only);
  for (int i = 0; i < set.size(); ++i) {
    Eigen::Matrix2Xd grad(2, m);
    const double value = set.function(i).value_and_gradient(fixture.agents, context, grad);
    CHECK(f(i) == value);
    CHECK(f_only(i) == Approx(value).epsilon(1e-14));
    // vec stacks columns: entry 2j + k of column i is d f_i / d x_j[k].
    for (Eigen::Index j = 0; j < m; ++j) {
      CHECK(a(2 * j, i) == grad(0, j));
      CHECK(a(2 * j + 1, i) == grad(1, j));
    }
  }
  // The surrogate's gradient is A alpha.
  Eigen::VectorXd alpha(5);
  alpha << 0.1, 0.4, 0.2, 0.2, 0.1;
  Eigen::Matrix2Xd weighted = Eigen::Matrix2Xd::Zero(2, m);
  for (int i = 0; i < set.size(); ++i) {
    Eigen::Matrix2Xd grad(2, m);
    set.function(i).value_and_gradient(fixture.agents, context, grad);
    weighted += alpha(i) * grad;
  }
  const Eigen::VectorXd a_alpha = a * alpha;
  CHECK((a_alpha - Eigen::Map<const Eigen::VectorXd>(weighted.data(), 2 * m)).norm() < 1e-12);
  // Five distinct gradients in R^8 at a generic configuration: independent.
  CHECK(sigma_min(a) > 1e-3);
}

TEST_CASE("smallest singular value agrees with sqrt(lambda_min(A^T A))", "[basis_set]") {
  Rng rng(31);
  for (int trial = 0; trial < 100; ++trial) {
    const int n = 1 + static_cast<int>(rng.below(5));
    const int rows = n + static_cast<int>(rng.below(6));
    Eigen::MatrixXd a(rows, n);
    for (Eigen::Index c = 0; c < a.cols(); ++c)
      for (Eigen::Index r = 0; r < a.rows(); ++r) a(r, c) = rng.normal();
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(a.transpose() * a);
    const double expected = std::sqrt(std::max(eigen.eigenvalues()(0), 0.0));
    REQUIRE(sigma_min(a) == Approx(expected).epsilon(1e-8).margin(1e-10));
  }
}

TEST_CASE("dependent gradients give sigma_min = 0 (Theorem 1 fails)", "[basis_set]") {
  const Fixture fixture;
  const CostContext context = fixture.context();
  const Eigen::Index m = fixture.agents.cols();
  SECTION("the same basis twice") {
    BasisSpec proximity;
    proximity.name = "proximity";
    const BasisSet set({proximity, proximity});
    Eigen::VectorXd f(2);
    Eigen::MatrixXd a(2 * m, 2);
    set.values_and_gradients(fixture.agents, context, f, a);
    CHECK(sigma_min(a) < 1e-12 * a.norm());
  }
  SECTION("more basis functions than coordinates") {
    const BasisSet set(paper_basis_specs());
    const Eigen::Matrix2Xd one_agent = fixture.agents.leftCols(2);  // 2M = 4 < N = 5
    Eigen::VectorXd f(5);
    Eigen::MatrixXd a(4, 5);
    set.values_and_gradients(one_agent, context, f, a);
    CHECK(sigma_min(a) == 0.0);
  }
  SECTION("no obstacles makes the obstacle gradient vanish") {
    const std::vector<Vec2> none;
    const CostContext no_obstacles{fixture.payload, &fixture.threats, &none};
    const BasisSet set(paper_basis_specs());
    Eigen::VectorXd f(5);
    Eigen::MatrixXd a(2 * m, 5);
    set.values_and_gradients(fixture.agents, no_obstacles, f, a);
    CHECK(f(2) == 0.0);
    CHECK(sigma_min(a) == 0.0);
  }
}

TEST_CASE("basis set construction errors", "[basis_set]") {
  CHECK_THROWS_AS(BasisSet(std::vector<BasisSpec>{}), std::invalid_argument);
  BasisSpec bad;
  bad.name = "curvature";
  CHECK_THROWS_WITH(BasisSet({bad}), Catch::Contains("known: proximity"));
}

TEST_CASE("basis set evaluation does not allocate", "[basis_set][allocation]") {
  if (!allocation_counter_linked()) {
    WARN("allocation counting is off in this build (sanitizer)");
    return;
  }
  const Fixture fixture;
  const CostContext context = fixture.context();
  const BasisSet set(paper_basis_specs());
  Eigen::VectorXd f(set.size());
  Eigen::MatrixXd a(2 * fixture.agents.cols(), set.size());
  const AllocationCounter counter;
  set.values(fixture.agents, context, f);
  set.values_and_gradients(fixture.agents, context, f, a);
  const std::size_t allocations = counter.calls();
  CHECK(allocations == 0);
}
