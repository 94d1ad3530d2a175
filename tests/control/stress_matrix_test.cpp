// Stress matrix design and checks: the check list of docs/design/affine_formation.md §4.3 on the
// box with its centre, the alternative graphs of §5.2, the wheel graph's rejection, the leader-set
// table, and the min-eigenvalue maximiser against a grid search.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "formbench/control/box_shape.hpp"
#include "formbench/control/eigen_decompositions.hpp"
#include "formbench/control/stress_check.hpp"
#include "formbench/control/stress_matrix.hpp"
#include "formbench/core/random.hpp"

namespace formbench {
namespace {

// Node order L, FL, FR, RR, RL.
constexpr int kL = 0, kFL = 1, kFR = 2, kRR = 3, kRL = 4;

Eigen::Matrix2Xd box_nominal(double a = 0.3, double b = 0.25) {
  BoxShapeConfig config;
  config.half_length_m = a;
  config.half_width_m = b;
  return box_nominal_configuration(config);
}

Eigen::MatrixXd note_stress() {  // docs/design/affine_formation.md §5.2: 5 (I - Pbar Pbar^+)
  Eigen::MatrixXd omega(5, 5);
  omega << 4.0, -1.0, -1.0, -1.0, -1.0,  //
      -1.0, 1.5, -1.0, 1.5, -1.0,         //
      -1.0, -1.0, 1.5, -1.0, 1.5,         //
      -1.0, 1.5, -1.0, 1.5, -1.0,         //
      -1.0, -1.0, 1.5, -1.0, 1.5;
  return omega;
}

Eigen::MatrixXd block(const Eigen::MatrixXd& m, const std::vector<int>& rows, const std::vector<int>& cols) {
  Eigen::MatrixXd out(rows.size(), cols.size());
  for (std::size_t r = 0; r < rows.size(); ++r) {
    for (std::size_t c = 0; c < cols.size(); ++c) out(r, c) = m(rows[r], cols[c]);
  }
  return out;
}

UndirectedGraph spokes_and_diagonals() {
  UndirectedGraph graph(5);
  for (int corner = 1; corner <= 4; ++corner) graph.add_edge(kL, corner);
  graph.add_edge(kFL, kRR);
  graph.add_edge(kFR, kRL);
  return graph;
}

Eigen::Matrix2Xd random_configuration(Rng& rng, int n) {
  Eigen::Matrix2Xd r(2, n);
  for (int i = 0; i < n; ++i) r.col(i) << rng.uniform(-1, 1), rng.uniform(-1, 1);
  return r;
}

}  // namespace

TEST_CASE("complete-graph stress of the box equals the note's matrix for every box size", "[control][stress]") {
  for (auto [a, b] : {std::pair{0.3, 0.25}, std::pair{0.25, 0.25}, std::pair{0.5, 0.1}}) {
    const Eigen::Matrix2Xd r = box_nominal(a, b);
    CHECK((complete_graph_stress(r, 5.0) - note_stress()).cwiseAbs().maxCoeff() < 1e-12);
    const StressDesign design = design_stress(r, UndirectedGraph::complete(5));
    CHECK(design.method == StressDesignMethod::kClosedForm);
    CHECK((design.omega - note_stress() / 5.0).cwiseAbs().maxCoeff() < 1e-12);
  }
}

TEST_CASE("the §4.3 check list on the box with K5 and leaders {L, FL, FR}", "[control][stress]") {
  const Eigen::Matrix2Xd r = box_nominal();
  const UndirectedGraph k5 = UndirectedGraph::complete(5);
  const Eigen::MatrixXd omega = design_stress_matrix(r, k5);
  const std::vector<int> leaders{kL, kFL, kFR};
  // 1. symmetric  2. Omega Pbar = 0  3. (no non-edges in K5)
  CHECK((omega - omega.transpose()).cwiseAbs().maxCoeff() < 1e-15);
  CHECK((omega * augmented_configuration(r)).cwiseAbs().maxCoeff() < 1e-14);
  // 4. eigenvalues {0, 0, 0, 1, 1}: PSD with rank n - d - 1 = 2
  const Eigen::VectorXd lambda = symmetric_eigenvalues(omega);
  for (int i = 0; i < 3; ++i) CHECK(std::abs(lambda(i)) < 1e-14);
  CHECK(lambda(3) == Approx(1.0));
  CHECK(lambda(4) == Approx(1.0));
  // 5. leaders span  6. Omega_ff PD with eigenvalues {0.5, 2.5} / 5, gamma = 1.5 / 5
  const Eigen::MatrixXd omega_ff = block(omega, {kRR, kRL}, {kRR, kRL});
  const Eigen::VectorXd ff = symmetric_eigenvalues(omega_ff);
  CHECK(ff(0) == Approx(0.1));
  CHECK(ff(1) == Approx(0.5));
  CHECK(omega(kRR, kRR) == Approx(0.3));
  CHECK(omega(kRL, kRL) == Approx(0.3));
  const StressCheckResult result = check_stress_matrix(omega, r, k5, leaders);
  CHECK(result.ok());
  CHECK(result.message.empty());
  // The exact targets p_RR = 2 p_L - p_FL, p_RL = 2 p_L - p_FR.
  Eigen::MatrixXd expected(2, 3);
  expected << 2.0, -1.0, 0.0,  //
      2.0, 0.0, -1.0;
  CHECK((follower_target_map(omega, leaders) - expected).cwiseAbs().maxCoeff() < 1e-13);
  CHECK(follower_nodes(5, leaders) == std::vector<int>{kRR, kRL});
}

TEST_CASE("followers are recovered exactly for random affine images of the leaders", "[control][stress]") {
  Rng rng(21);
  for (int n = 5; n <= 8; ++n) {
    const Eigen::Matrix2Xd r = n == 5 ? box_nominal() : random_configuration(rng, n);
    const std::vector<int> leaders{0, 1, 2};
    const Eigen::MatrixXd omega = design_stress_matrix(r, UndirectedGraph::complete(n));
    REQUIRE(check_stress_matrix(omega, r, UndirectedGraph::complete(n), leaders).ok());
    const Eigen::MatrixXd g = follower_target_map(omega, leaders);
    const std::vector<int> followers = follower_nodes(n, leaders);
    for (int trial = 0; trial < 5; ++trial) {
      Eigen::Matrix2d a;
      a << rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-2, 2);
      const Vec2 b(rng.uniform(-1, 1), rng.uniform(-1, 1));
      Eigen::Matrix2Xd q = a * r;
      q.colwise() += b;
      Eigen::Matrix2Xd q_leaders(2, 3);
      for (int l = 0; l < 3; ++l) q_leaders.col(l) = q.col(leaders[l]);
      const Eigen::Matrix2Xd q_followers = q_leaders * g.transpose();
      for (std::size_t f = 0; f < followers.size(); ++f) {
        CHECK((q_followers.col(f) - q.col(followers[f])).norm() < 1e-11);
      }
    }
  }
}

TEST_CASE("alternative box graphs of §5.2 pass every check", "[control][stress]") {
  const Eigen::Matrix2Xd r = box_nominal();
  const std::vector<int> leaders{kL, kFL, kFR};
  Eigen::MatrixXd expected_map(2, 3);
  expected_map << 2.0, -1.0, 0.0, 2.0, 0.0, -1.0;

  SECTION("K5 with C = [[1, -1/2], [-1/2, 1]]: spokes 1, sides 1/2, diagonals -1") {
    const UndirectedGraph k5 = UndirectedGraph::complete(5);
    std::vector<double> weights;
    for (const auto& [i, j] : k5.edges()) {
      const bool spoke = i == kL;
      const bool diagonal = (i == kFL && j == kRR) || (i == kFR && j == kRL);
      weights.push_back(spoke ? 1.0 : diagonal ? -1.0 : 0.5);
    }
    const Eigen::MatrixXd omega = stress_from_edge_weights(k5, weights);
    CHECK(check_stress_matrix(omega, r, k5, leaders).ok());
    const Eigen::VectorXd lambda = symmetric_eigenvalues(omega);
    CHECK(lambda(3) == Approx(3.0));
    CHECK(lambda(4) == Approx(5.0));
    const Eigen::VectorXd ff = symmetric_eigenvalues(block(omega, {kRR, kRL}, {kRR, kRL}));
    CHECK(ff(0) == Approx(0.5));
    CHECK(ff(1) == Approx(1.5));
    CHECK((follower_target_map(omega, leaders) - expected_map).cwiseAbs().maxCoeff() < 1e-13);
  }
  SECTION("spokes + diagonals (6 edges)") {
    const UndirectedGraph graph = spokes_and_diagonals();
    const StressDesign design = design_stress(r, graph);
    CHECK(design.method == StressDesignMethod::kIdentityProjection);
    const Eigen::MatrixXd& omega = design.omega;
    CHECK(check_stress_matrix(omega, r, graph, leaders).ok());
    CHECK(omega(kFL, kFR) == 0.0);
    CHECK(omega(kRR, kRL) == 0.0);
    CHECK((follower_target_map(omega, leaders) - expected_map).cwiseAbs().maxCoeff() < 1e-12);
  }
  SECTION("K5 without the spokes L-FL and L-RR") {
    UndirectedGraph graph = UndirectedGraph::complete(5);
    graph.remove_edge(kL, kFL);
    graph.remove_edge(kL, kRR);
    REQUIRE(graph.num_edges() == 8);
    const Eigen::MatrixXd omega = design_stress_matrix(r, graph);
    CHECK(check_stress_matrix(omega, r, graph, leaders).ok());
    CHECK(omega(kL, kFL) == 0.0);
    CHECK((follower_target_map(omega, leaders) - expected_map).cwiseAbs().maxCoeff() < 1e-12);
  }
}

TEST_CASE("the wheel graph is rejected with a clear message", "[control][stress]") {
  const Eigen::Matrix2Xd r = box_nominal();
  const UndirectedGraph wheel = UndirectedGraph::box_wheel();
  REQUIRE(wheel.num_edges() == 8);
  REQUIRE_FALSE(wheel.has_edge(kFL, kRR));
  CHECK_THROWS_WITH(design_stress_matrix(r, wheel),
                    Catch::Contains("'psd_rank' failed") && Catch::Contains("diagonals"));
  // Its only equilibrium stress (spokes s, sides -s/2) is balanced but indefinite: on the
  // dependency basis it acts as [[2, 3], [3, 2]], eigenvalues {-1, 5} (the note's {-1.25, 0.25}
  // is the same up to the factor -1/4).
  std::vector<double> weights;
  for (const auto& [i, j] : wheel.edges()) weights.push_back(i == kL ? 1.0 : -0.5);
  const Eigen::MatrixXd omega = stress_from_edge_weights(wheel, weights);
  CHECK((omega * augmented_configuration(r)).cwiseAbs().maxCoeff() < 1e-14);
  const Eigen::VectorXd lambda = symmetric_eigenvalues(omega);
  CHECK(lambda(0) == Approx(-1.0));
  CHECK(lambda(4) == Approx(5.0));
  const StressCheckResult result = check_stress_matrix(omega, r, wheel, {kL, kFL, kFR});
  CHECK(result.failed == StressCheck::kPsdRank);
  CHECK_THAT(result.message, Catch::Contains("psd_rank") && Catch::Contains("eigenvalues"));
}

TEST_CASE("leader sets: adjacent corners pass, L alone or opposite corners fail", "[control][stress]") {
  const Eigen::Matrix2Xd r = box_nominal();
  const UndirectedGraph k5 = UndirectedGraph::complete(5);
  const Eigen::MatrixXd omega = complete_graph_stress(r);
  for (const std::vector<int>& leaders : {std::vector<int>{kL, kFL, kFR}, std::vector<int>{kL, kFL, kRL},
                                          std::vector<int>{kL, kRR, kRL}}) {
    CHECK(check_stress_matrix(omega, r, k5, leaders).ok());
    const std::vector<int> followers = follower_nodes(5, leaders);
    const Eigen::VectorXd ff = symmetric_eigenvalues(block(omega, followers, followers));
    CHECK(ff(0) == Approx(0.1));
    CHECK(ff(1) == Approx(0.5));
  }
  // L alone: Omega_ff eigenvalues {0, 0, 1, 5} / 5 (singular).
  const Eigen::VectorXd alone = symmetric_eigenvalues(block(omega, {1, 2, 3, 4}, {1, 2, 3, 4}));
  CHECK(std::abs(alone(1)) < 1e-14);
  CHECK(alone(2) == Approx(0.2));
  CHECK(alone(3) == Approx(1.0));
  CHECK(check_stress_matrix(omega, r, k5, {kL}).failed == StressCheck::kLeadersSpan);
  // Opposite corners are collinear with L: Omega_ff eigenvalues {0, 3} / 5.
  for (const std::vector<int>& leaders : {std::vector<int>{kL, kFL, kRR}, std::vector<int>{kL, kFR, kRL}}) {
    const StressCheckResult result = check_stress_matrix(omega, r, k5, leaders);
    CHECK(result.failed == StressCheck::kLeadersSpan);
    CHECK_THAT(result.message, Catch::Contains("affinely span"));
    const std::vector<int> followers = follower_nodes(5, leaders);
    const Eigen::VectorXd ff = symmetric_eigenvalues(block(omega, followers, followers));
    CHECK(std::abs(ff(0)) < 1e-14);
    CHECK(ff(1) == Approx(0.6));
  }
  CHECK(check_stress_matrix(omega, r, k5, {kL, kFL, kFL}).failed == StressCheck::kLeadersSpan);
}

TEST_CASE("each stress check can fail and names itself", "[control][stress]") {
  const Eigen::Matrix2Xd r = box_nominal();
  const UndirectedGraph k5 = UndirectedGraph::complete(5);
  const Eigen::MatrixXd omega = complete_graph_stress(r);
  const std::vector<int> leaders{kL, kFL, kFR};

  Eigen::MatrixXd asymmetric = omega;
  asymmetric(kFL, kFR) += 1e-3;
  CHECK(check_stress_matrix(asymmetric, r, k5, leaders).failed == StressCheck::kSymmetric);

  Eigen::MatrixXd unbalanced = omega;
  unbalanced(kRR, kRR) += 1e-3;
  const StressCheckResult unbalanced_result = check_stress_matrix(unbalanced, r, k5, leaders);
  CHECK(unbalanced_result.failed == StressCheck::kBalanced);
  CHECK_THROWS_WITH(require_valid_stress_matrix(unbalanced, r, k5, leaders),
                    Catch::StartsWith("stress matrix check 'balanced' failed"));

  // The K5 stress has nonzero sides, which are non-edges of spokes + diagonals.
  CHECK(check_stress_matrix(omega, r, spokes_and_diagonals(), leaders).failed == StressCheck::kNonEdgesZero);
  CHECK(check_stress_matrix(-omega, r, k5, leaders).failed == StressCheck::kPsdRank);
  CHECK(check_stress_matrix(Eigen::MatrixXd::Zero(5, 5), r, k5, leaders).failed == StressCheck::kPsdRank);

  Eigen::Matrix2Xd collinear(2, 5);
  collinear << 0.0, 1.0, 2.0, 3.0, 4.0, 0.0, 1.0, 2.0, 3.0, 4.0;
  CHECK(check_stress_matrix(omega, collinear, k5, leaders).failed == StressCheck::kNominalSpans);
  CHECK_THROWS_WITH(design_stress_matrix(collinear, k5), Catch::Contains("nominal_spans"));
  CHECK(check_stress_matrix(omega, r, UndirectedGraph::complete(4), leaders).failed == StressCheck::kDimensions);
  CHECK(std::string(to_string(StressCheck::kFollowerBlockPd)) == "follower_block_pd");
}

TEST_CASE("sparse designs on random configurations are valid stresses", "[control][stress]") {
  // Complete graphs minus random edges on 5-8 generic points. Whichever step produced a design,
  // it must pass every check; a rejection must name psd_rank. Every step must be exercised.
  Rng rng(22);
  int closed_form = 0, projection = 0, search = 0, rejected = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const int n = 5 + static_cast<int>(rng.below(4));
    const Eigen::Matrix2Xd r = random_configuration(rng, n);
    UndirectedGraph graph = UndirectedGraph::complete(n);
    const int removals = static_cast<int>(rng.below(static_cast<std::uint64_t>(n) + 1));
    for (int k = 0; k < removals; ++k) {
      const auto edge = graph.edges()[rng.below(static_cast<std::uint64_t>(graph.num_edges()))];
      graph.remove_edge(edge.first, edge.second);
    }
    try {
      const StressDesign design = design_stress(r, graph);
      CHECK(check_stress_matrix(design.omega, r, graph, {}).ok());
      CHECK(symmetric_eigenvalues(design.omega)(n - 1) == Approx(1.0));
      switch (design.method) {
        case StressDesignMethod::kClosedForm:
          ++closed_form;
          CHECK(removals == 0);
          CHECK((design.omega - complete_graph_stress(r)).cwiseAbs().maxCoeff() < 1e-12);
          break;
        case StressDesignMethod::kIdentityProjection: ++projection; break;
        case StressDesignMethod::kMinEigenvalueSearch: ++search; break;
      }
    } catch (const std::invalid_argument& error) {
      ++rejected;
      CHECK_THAT(error.what(), Catch::Contains("'psd_rank' failed"));
    }
  }
  CHECK(closed_form >= 10);
  CHECK(projection >= 10);
  CHECK(search >= 10);
  CHECK(rejected >= 10);
}

TEST_CASE("min-eigenvalue maximiser agrees with a grid search on 2-D subspaces", "[control][stress]") {
  Rng rng(23);
  const auto random_symmetric = [&](int k) {
    Eigen::MatrixXd m(k, k);
    for (int i = 0; i < k; ++i) {
      for (int j = 0; j < k; ++j) m(i, j) = rng.normal();
    }
    return Eigen::MatrixXd(0.5 * (m + m.transpose()));
  };
  int feasible = 0;
  int infeasible = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const int k = 3;
    Eigen::MatrixXd n1 = random_symmetric(k);
    if (trial % 2 == 0) n1 = n1 * n1.transpose() + 0.1 * Eigen::MatrixXd::Identity(k, k);  // PD in the span
    Eigen::MatrixXd n2 = random_symmetric(k);
    // Frobenius-orthonormal basis.
    n1 /= n1.norm();
    n2 -= (n2.cwiseProduct(n1)).sum() * n1;
    n2 /= n2.norm();
    double grid_max = -1e300;
    for (int s = 0; s < 20000; ++s) {
      const double theta = 2.0 * std::numbers::pi * s / 20000.0;
      grid_max = std::max(grid_max, symmetric_eigenvalues(std::cos(theta) * n1 + std::sin(theta) * n2)(0));
    }
    const MinEigenvalueMaximum best = maximise_min_eigenvalue({n1, n2}, Eigen::Vector2d(1.0, 1.0));
    CHECK(best.coefficients.norm() <= 1.0 + 1e-12);
    CHECK(best.min_eigenvalue == Approx(symmetric_eigenvalues(best.coefficients(0) * n1 + best.coefficients(1) * n2)(0)));
    if (grid_max > 0.0) {
      ++feasible;
      CHECK(best.min_eigenvalue <= grid_max + 1e-6);
      CHECK(best.min_eigenvalue >= grid_max - 2e-3);
    } else {
      ++infeasible;  // the maximum over the ball is 0, at c = 0
      CHECK(best.min_eigenvalue <= 1e-12);
      CHECK(best.min_eigenvalue >= -2e-2);
    }
  }
  CHECK(feasible >= 20);
  CHECK(infeasible >= 5);
}

}  // namespace formbench
