// exp4 against std::exp, and the lane sums of the Gaussian bases (GaussianSums, used from
// kGaussianLanesMinAgents agents on) against the dense pair-by-pair sums with std::exp on random
// teams of 5 to 50 agents: the same function up to rounding. Their gradients are also checked
// against finite differences in basis_functions_test.cpp (teams of up to 5 agents there).
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <vector>

#include "formbench/core/allocation_counter.hpp"
#include "formbench/core/random.hpp"
#include "formbench/costs/basis_function.hpp"
#include "formbench/costs/gaussian_sums.hpp"
#include "formbench/costs/lane_exp.hpp"

using namespace formbench;

namespace {

// |a - b| in units of b's ulp.
double ulps(double a, double b) {
  const double ulp = std::nextafter(b, INFINITY) - b;
  return std::abs(a - b) / ulp;
}

Eigen::Matrix2Xd random_team(Rng& rng, int agents) {
  Eigen::Matrix2Xd x(2, agents);
  for (int i = 0; i < agents; ++i) x.col(i) = Vec2(rng.uniform(-1.6, 1.6), rng.uniform(-1.0, 1.0));
  return x;
}

// Terms below exp(-708) are 0 in exp4 but subnormal in std::exp: an absolute difference of at
// most ~1e-300 per term, so the relative tolerances below have this floor.
constexpr double kFloor = 1e-250;

// The dense computations, pair by pair with std::exp. *scale gets the sum of |term| and of
// |gradient term| so the tolerances below are relative to what was summed.
double dense_agent_pairs(const Eigen::Matrix2Xd& x, double zeta, Eigen::Matrix2Xd& grad, double* scale) {
  grad.setZero(2, x.cols());
  double sum = 0.0;
  *scale = 0.0;
  for (Eigen::Index i = 0; i < x.cols(); ++i)
    for (Eigen::Index k = 0; k < x.cols(); ++k) {
      if (k == i) continue;
      const Vec2 r = x.col(i) - x.col(k);
      const double e = std::exp(-zeta * r.squaredNorm());
      sum += e;
      grad.col(i) += -2.0 * zeta * e * r;
      grad.col(k) -= -2.0 * zeta * e * r;
      *scale += e + 2.0 * zeta * e * r.norm();
    }
  return sum;
}

double dense_agent_entities(const Eigen::Matrix2Xd& x, const std::vector<Vec2>& entities, double zeta,
                            Eigen::Matrix2Xd& grad, double* scale) {
  grad.setZero(2, x.cols());
  double sum = 0.0;
  *scale = 0.0;
  for (Eigen::Index i = 0; i < x.cols(); ++i)
    for (const Vec2& q : entities) {
      const Vec2 r = x.col(i) - q;
      const double e = std::exp(-zeta * r.squaredNorm());
      sum += e;
      grad.col(i) += -2.0 * zeta * e * r;
      *scale += e + 2.0 * zeta * e * r.norm();
    }
  return sum;
}

}  // namespace

TEST_CASE("exp4 is within 1 ulp of std::exp and 0 below -708", "[basis][lanes]") {
  Rng rng(derive_seed(15, {"costs", "lane-exp"}));
  double worst = 0.0;
  for (int n = 0; n < 250000; ++n) {
    // Mostly the Gaussians' range, [-60, 0]; also the whole normal range and tiny arguments.
    const int kind = n % 4;
    const double x = kind == 0   ? rng.uniform(-60.0, 0.0)
                     : kind == 1 ? rng.uniform(-708.0, 709.0)
                     : kind == 2 ? rng.uniform(-1e-6, 1e-6)
                                 : rng.uniform(-1.0, 1.0);
    const double lanes[4] = {x, -x * 0.5, x * 0.25, x * 0.75};
    const Double4 v = exp4(Double4{lanes[0], lanes[1], lanes[2], lanes[3]});
    for (int l = 0; l < kLanes; ++l) worst = std::max(worst, ulps(v[l], std::exp(lanes[l])));
  }
  std::printf("[lanes] exp4 vs std::exp: max error %.2f ulp over 1,000,000 arguments\n", worst);
  CHECK(worst <= 1.0);
  const Double4 zero = exp4(Double4{0.0, -708.5, -745.0, -1e300});
  CHECK(zero[0] == 1.0);
  CHECK(zero[1] == 0.0);
  CHECK(zero[2] == 0.0);
  CHECK(zero[3] == 0.0);
  CHECK(exp4(splat4(-708.0))[0] > 0.0);
  // A NaN stays NaN (a non-finite position must show in the bases' values); -inf gives 0.
  const Double4 special = exp4(Double4{NAN, -INFINITY, -1.0, NAN});
  CHECK(std::isnan(special[0]));
  CHECK(special[1] == 0.0);
  CHECK(special[2] == std::exp(-1.0));
  CHECK(std::isnan(special[3]));
}

TEST_CASE("lane Gaussian sums equal the dense pair-by-pair sums up to rounding", "[basis][lanes]") {
  Rng rng(derive_seed(15, {"costs", "gaussian-sums"}));
  GaussianSums sums;
  double worst_value = 0.0, worst_gradient = 0.0;
  int teams = 0;
  for (int agents : {5, 6, 7, 8, 13, 20, 33, 50}) {
    for (int repeat = 0; repeat < 20; ++repeat, ++teams) {
      const double zeta = std::vector<double>{10.0, 25.0, 50.0, 1e-3, 1e4}[repeat % 5];
      const Eigen::Matrix2Xd x = random_team(rng, agents);
      std::vector<Vec2> entities;
      const int count = static_cast<int>(rng.below(9));
      for (int j = 0; j < count; ++j) entities.push_back(random_team(rng, 1).col(0));

      double scale = 0.0;
      Eigen::Matrix2Xd dense_grad, grad(2, agents);
      Eigen::Ref<Eigen::Matrix2Xd> grad_ref(grad);
      const double dense = dense_agent_pairs(x, zeta, dense_grad, &scale);
      const double lanes = sums.agent_pairs(x, zeta, 2.0, &grad_ref);
      worst_value = std::max(worst_value, std::abs(lanes - dense) / (kFloor + scale));
      worst_gradient = std::max(worst_gradient, (grad - dense_grad).cwiseAbs().maxCoeff() / (kFloor + scale));
      CHECK(sums.agent_pairs(x, zeta, 2.0, nullptr) == lanes);  // value alone: the same sum

      const double dense_e = dense_agent_entities(x, entities, zeta, dense_grad, &scale);
      const double lanes_e = sums.agent_entities(x, entities, zeta, &grad_ref);
      worst_value = std::max(worst_value, std::abs(lanes_e - dense_e) / (kFloor + scale));
      worst_gradient = std::max(worst_gradient, (grad - dense_grad).cwiseAbs().maxCoeff() / (kFloor + scale));
      CHECK(sums.agent_entities(x, entities, zeta, nullptr) == lanes_e);
    }
  }
  std::printf("[lanes] %d teams of 5-50 agents: max |lanes - dense| / sum|terms| = %.2e (values), %.2e (gradients)\n",
              teams, worst_value, worst_gradient);
  // The bar is 1e-9; rounding alone stays near 1e-15.
  CHECK(worst_value < 1e-13);
  CHECK(worst_gradient < 1e-13);
}

TEST_CASE("the AVX2 and the baseline kernels give the same bits", "[basis][lanes]") {
  if (!GaussianSums::avx2_available()) {
    WARN("no AVX2 on this CPU or build: only the baseline kernels run");
    return;
  }
  GaussianSums avx2, baseline(LaneInstructions::baseline);
  REQUIRE(avx2.uses_avx2());
  REQUIRE_FALSE(baseline.uses_avx2());
  Rng rng(derive_seed(15, {"costs", "gaussian-sums-targets"}));
  for (int agents = 1; agents <= 50; ++agents) {
    const Eigen::Matrix2Xd x = random_team(rng, agents);
    const std::vector<Vec2> entities{random_team(rng, 1).col(0), random_team(rng, 1).col(0)};
    const double zeta = rng.uniform(5.0, 60.0);
    Eigen::Matrix2Xd g1(2, agents), g2(2, agents);
    Eigen::Ref<Eigen::Matrix2Xd> r1(g1), r2(g2);
    INFO(agents << " agents");
    CHECK(avx2.agent_pairs(x, zeta, 2.0, &r1) == baseline.agent_pairs(x, zeta, 2.0, &r2));
    CHECK(g1 == g2);
    CHECK(avx2.agent_entities(x, entities, zeta, &r1) == baseline.agent_entities(x, entities, zeta, &r2));
    CHECK(g1 == g2);
  }
}

TEST_CASE("lane sums do not depend on the padding or on an earlier larger team", "[basis][lanes]") {
  Rng rng(derive_seed(15, {"costs", "gaussian-sums-padding"}));
  const Eigen::Matrix2Xd big = random_team(rng, 50);
  const std::vector<Vec2> entities{Vec2(0.1, 0.2), Vec2(-0.5, 0.3)};
  for (int agents = kGaussianLanesMinAgents; agents <= 12; ++agents) {
    const Eigen::Matrix2Xd x = big.leftCols(agents);
    GaussianSums fresh, reused;
    Eigen::Matrix2Xd g_fresh(2, agents), g_reused(2, agents), g_big(2, 50);
    Eigen::Ref<Eigen::Matrix2Xd> r_fresh(g_fresh), r_reused(g_reused), r_big(g_big);
    reused.agent_pairs(big, 25.0, 2.0, &r_big);  // leaves 50 agents' data past the small team
    CHECK(fresh.agent_pairs(x, 25.0, 2.0, &r_fresh) == reused.agent_pairs(x, 25.0, 2.0, &r_reused));
    CHECK(g_fresh == g_reused);
    reused.agent_entities(big, entities, 10.0, &r_big);
    CHECK(fresh.agent_entities(x, entities, 10.0, &r_fresh) == reused.agent_entities(x, entities, 10.0, &r_reused));
    CHECK(g_fresh == g_reused);
  }
}

TEST_CASE("the Gaussian bases of a large team sum in lanes, a team of 4 pair by pair", "[basis][lanes]") {
  Rng rng(derive_seed(15, {"costs", "gaussian-bases"}));
  const std::vector<Vec2> threats{Vec2(1.0, 0.5)};
  const std::vector<Vec2> obstacles{Vec2(0.3, -0.2), Vec2(-0.8, 0.4), Vec2(1.2, -0.7)};
  const double zeta = 25.0;
  for (int agents : {4, 50}) {
    const Eigen::Matrix2Xd x = random_team(rng, agents);
    const CostContext context{Vec2(0.05, -0.1), &threats, &obstacles};
    const std::vector<Vec2> payload{context.payload};
    for (const char* name : {"obstacle", "agent_avoidance", "payload_avoidance"}) {
      BasisSpec spec;
      spec.name = name;
      spec.zeta_per_m2 = zeta;
      const auto f = make_basis_function(spec);
      Eigen::Matrix2Xd grad(2, agents), lane_grad(2, agents);
      Eigen::Ref<Eigen::Matrix2Xd> lane_ref(lane_grad);
      const double value = f->value_and_gradient(x, context, grad);
      // The lane sum, and the pair-by-pair loop of the bases written out (agent by agent, in
      // the bases' order, w = 1).
      GaussianSums sums;
      double lanes = 0.0, loop = 0.0;
      Eigen::Matrix2Xd loop_grad = Eigen::Matrix2Xd::Zero(2, agents);
      const std::string basis = name;
      if (basis == "agent_avoidance") {
        lanes = sums.agent_pairs(x, zeta, 2.0, &lane_ref);
        for (Eigen::Index i = 0; i < agents; ++i)
          for (Eigen::Index k = i + 1; k < agents; ++k) {
            const Vec2 r = x.col(i) - x.col(k);
            const double e = std::exp(-zeta * r.squaredNorm());
            const Vec2 d = (-2.0 * zeta * e) * r;
            loop += 2.0 * e;
            loop_grad.col(i) += 2.0 * d;
            loop_grad.col(k) -= 2.0 * d;
          }
      } else {
        const std::vector<Vec2>& entities = basis == "obstacle" ? obstacles : payload;
        lanes = sums.agent_entities(x, entities, zeta, &lane_ref);
        for (Eigen::Index i = 0; i < agents; ++i) {
          Vec2 g = Vec2::Zero();
          for (const Vec2& q : entities) {
            const Vec2 r = x.col(i) - q;
            const double e = std::exp(-zeta * r.squaredNorm());
            loop += e;
            g += (-2.0 * zeta * e) * r;
          }
          loop_grad.col(i) = g;
        }
      }
      INFO(name << " with " << agents << " agents");
      if (agents >= kGaussianLanesMinAgents) {
        CHECK(value == lanes);
        CHECK(grad == lane_grad);
      } else {
        CHECK(value == loop);
        CHECK(grad == loop_grad);
      }
      // Either way the two agree to rounding.
      CHECK(std::abs(lanes - loop) <= 1e-14 * (1.0 + loop));
    }
  }
}

TEST_CASE("the lane sums allocate only when the team grows", "[basis][lanes][allocation]") {
  if (!allocation_counter_linked()) {
    WARN("allocation counting is off in this build (sanitizer)");
    return;
  }
  Rng rng(derive_seed(15, {"costs", "gaussian-allocation"}));
  const std::vector<Vec2> threats{Vec2(1.0, 0.5)};
  const std::vector<Vec2> obstacles{Vec2(0.3, -0.2), Vec2(-0.8, 0.4)};
  const CostContext context{Vec2(0.05, -0.1), &threats, &obstacles};
  const Eigen::Matrix2Xd big = random_team(rng, 50);
  for (const char* name : {"obstacle", "agent_avoidance", "payload_avoidance"}) {
    BasisSpec spec;
    spec.name = name;
    const auto f = make_basis_function(spec);
    Eigen::Matrix2Xd grad(2, 50);
    f->value_and_gradient(big, context, grad);  // sizes the scratch for 50
    const AllocationCounter counter;
    double sum = f->value(big, context) + f->value_and_gradient(big, context, grad);
    Eigen::Ref<Eigen::Matrix2Xd> smaller(grad.leftCols(20));
    sum += f->value_and_gradient(big.leftCols(20), context, smaller);
    const std::size_t allocations = counter.calls();  // before INFO, whose message allocates
    INFO(name);
    CHECK(allocations == 0);
    CHECK(std::isfinite(sum));
  }
}
