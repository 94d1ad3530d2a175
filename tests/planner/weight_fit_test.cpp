// Tests of RankOneStatistics and WeightFitter: the statistics against explicit weighted sums
// over stored samples, the exact solver against Ipopt on many random problems, recovery of
// known weights, and the constrained least-squares optimum checked by its KKT conditions,
// closed forms and a brute-force grid.
#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <vector>

#include "formbench/core/random.hpp"
#include "formbench/planner/rank_one_statistics.hpp"
#include "formbench/planner/weight_fit.hpp"

using formbench::FitMode;
using formbench::RankOneStatistics;
using formbench::Rng;
using formbench::WeightFitConfig;
using formbench::WeightFitResult;
using formbench::WeightFitStatus;
using formbench::WeightFitter;
using formbench::WeightsSolverKind;

namespace {

// Samples kept explicitly so the tests can form F, c* and W directly.
struct Samples {
  std::vector<Eigen::VectorXd> f;
  std::vector<double> c;
  std::vector<double> forgetting;

  void add(const Eigen::VectorXd& fi, double ci, double wi) {
    f.push_back(fi);
    c.push_back(ci);
    forgetting.push_back(wi);
  }
  int size() const { return static_cast<int>(c.size()); }
  Eigen::MatrixXd matrix() const {
    Eigen::MatrixXd F(size(), f.front().size());
    for (int i = 0; i < size(); ++i) F.row(i) = f[i].transpose();
    return F;
  }
  Eigen::VectorXd costs() const { return Eigen::Map<const Eigen::VectorXd>(c.data(), size()); }
  // W_jj = prod_{k=j}^{t} w_k: the weight the recursion R_t = w_t (R_{t-1} + f f^T) implies.
  Eigen::VectorXd data_weights() const {
    Eigen::VectorXd w(size());
    double product = 1.0;
    for (int j = size() - 1; j >= 0; --j) {
      product *= forgetting[j];
      w[j] = product;
    }
    return w;
  }
  RankOneStatistics statistics() const {
    RankOneStatistics s(static_cast<int>(f.front().size()));
    for (int i = 0; i < size(); ++i) s.add(f[i], c[i], forgetting[i]);
    return s;
  }
};

// ||F x + k 1 - c||_W^2 from the stored samples.
double explicit_residual(const Samples& s, const Eigen::VectorXd& b, double k) {
  const Eigen::VectorXd e = s.matrix() * b + Eigen::VectorXd::Constant(s.size(), k) - s.costs();
  return e.dot(s.data_weights().asDiagonal() * e);
}

// Uniform point on {a : sum a = 1, a_i >= floor}.
Eigen::VectorXd random_simplex(Rng& rng, int n, double floor) {
  Eigen::VectorXd a(n);
  for (int i = 0; i < n; ++i) a[i] = -std::log(1.0 - rng.uniform01());
  a /= a.sum();
  return Eigen::VectorXd::Constant(n, floor) + (1.0 - n * floor) * a;
}

Eigen::VectorXd random_vector(Rng& rng, int n, double lo, double hi) {
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) v[i] = rng.uniform(lo, hi);
  return v;
}

WeightFitConfig config_for(FitMode mode, WeightsSolverKind solver) {
  WeightFitConfig c;
  c.fit = mode;
  c.solver = solver;
  return c;
}

// A random fitting problem of one of several kinds (chosen by `kind`), for the cross-check.
Samples random_problem(Rng& rng, int kind, FitMode mode) {
  const int n = 2 + static_cast<int>(rng.below(5));  // 2..6 basis functions
  Samples s;
  const Eigen::VectorXd a_true = random_simplex(rng, n, 0.0);
  Eigen::VectorXd sparse = a_true;  // a few weights zero: lower bounds active
  for (int i = 0; i < n; ++i)
    if (rng.uniform01() < 0.4) sparse[i] = 0.0;
  if (sparse.sum() <= 0.0) sparse[0] = 1.0;
  sparse /= sparse.sum();
  const double scale = mode == FitMode::kSimplex ? 1.0 : rng.uniform(0.2, 20.0);
  const double intercept = mode == FitMode::kAffine ? rng.uniform(-3.0, 3.0) : 0.0;
  int m = 0;
  switch (kind) {
    case 0: m = n + 1 + static_cast<int>(rng.below(40)); break;  // well determined
    case 1: m = n + 1 + static_cast<int>(rng.below(20)); break;  // active bounds
    case 2: m = 1 + static_cast<int>(rng.below(n)); break;       // fewer samples than weights
    case 3: m = n + 1 + static_cast<int>(rng.below(30)); break;  // collinear basis values
    default: m = n + 1 + static_cast<int>(rng.below(30)); break; // cost outside the span
  }
  const bool forget = rng.uniform01() < 0.7;
  for (int i = 0; i < m; ++i) {
    Eigen::VectorXd f = random_vector(rng, n, 0.0, 1.0);
    if (kind == 3) f[n - 1] = f[0] + 1e-7 * rng.normal();
    double c = 0.0;
    switch (kind) {
      case 1: c = scale * f.dot(sparse) + intercept + 0.01 * rng.normal(); break;
      case 4: c = rng.uniform(-1.0, 2.0); break;
      default: c = scale * f.dot(a_true) + intercept + 0.05 * rng.normal(); break;
    }
    s.add(f, c, forget ? rng.uniform(0.6, 1.0) : 1.0);
  }
  return s;
}

}  // namespace

TEST_CASE("rank-one statistics equal the explicit weighted sums over stored samples",
          "[weights]") {
  Rng rng(11);
  const int n = 5;
  Samples s;
  for (int i = 0; i < 40; ++i) {
    // Forgetting factors vary, include 1 and (once) 0, so each product is distinguishable.
    const double w = i == 7 ? 0.0 : (i % 3 == 0 ? 1.0 : rng.uniform(0.5, 1.0));
    s.add(random_vector(rng, n, -1.0, 2.0), rng.uniform(-2.0, 3.0), w);
  }
  const RankOneStatistics stats = s.statistics();
  const Eigen::MatrixXd F = s.matrix();
  const Eigen::VectorXd c = s.costs();
  const Eigen::VectorXd w = s.data_weights();

  CHECK(stats.sample_count() == 40);
  CHECK((stats.gram() - F.transpose() * w.asDiagonal() * F).cwiseAbs().maxCoeff() < 1e-12);
  CHECK((stats.cross() - F.transpose() * w.asDiagonal() * c).cwiseAbs().maxCoeff() < 1e-12);
  CHECK(stats.cost_energy() == Approx(c.dot(w.asDiagonal() * c)).epsilon(1e-13));
  CHECK(stats.weight_sum() == Approx(w.sum()).epsilon(1e-13));
  CHECK((stats.basis_sum() - F.transpose() * w).cwiseAbs().maxCoeff() < 1e-12);
  CHECK(stats.cost_sum() == Approx(c.dot(w)).epsilon(1e-13));
  // Samples up to and including the zero factor carry no weight.
  CHECK(w.head(8).cwiseAbs().maxCoeff() == 0.0);

  // The sample's own factor is part of its weight: excluding it gives a different Gram matrix.
  Eigen::VectorXd excluding_own(s.size());
  double product = 1.0;
  for (int j = s.size() - 1; j >= 0; --j) {
    excluding_own[j] = product;
    product *= s.forgetting[j];
  }
  CHECK((stats.gram() - F.transpose() * excluding_own.asDiagonal() * F).cwiseAbs().maxCoeff() >
        1e-3);

  // The expanded residual (with -2 b^T p) equals the explicit weighted residual.
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd a = random_simplex(rng, n, 0.0);
    const double scale = rng.uniform(0.1, 5.0);
    const double k = rng.uniform(-2.0, 2.0);
    const double expected = explicit_residual(s, scale * a, k);
    CHECK(stats.residual(a, scale, k) == Approx(expected).epsilon(1e-10).margin(1e-12));
    CHECK(stats.mean_residual(a, scale, k) ==
          Approx(expected / w.sum()).epsilon(1e-10).margin(1e-12));
    CHECK(stats.residual(a) == Approx(explicit_residual(s, a, 0.0)).epsilon(1e-10).margin(1e-12));
  }

  RankOneStatistics copy = stats;
  copy.reset();
  CHECK(copy.sample_count() == 0);
  CHECK(copy.gram().cwiseAbs().maxCoeff() == 0.0);
  CHECK(copy.weight_sum() == 0.0);

  RankOneStatistics bad(3);
  CHECK_THROWS_AS(bad.add(Eigen::VectorXd::Ones(2), 1.0, 1.0), std::invalid_argument);
  CHECK_THROWS_AS(bad.add(Eigen::VectorXd::Ones(3), 1.0, 1.5), std::invalid_argument);
  CHECK_THROWS_AS(bad.add(Eigen::VectorXd::Ones(3), 1.0, -0.1), std::invalid_argument);
  CHECK_THROWS_AS(bad.add(Eigen::VectorXd::Ones(3), std::nan(""), 1.0), std::invalid_argument);
  CHECK_THROWS_AS(RankOneStatistics(0), std::invalid_argument);
}

namespace {

// Problems per fit mode in the cross-check: 1000, or FORMBENCH_WEIGHT_CROSS_CHECK_PROBLEMS
// (Ipopt takes ~10 ms per solve here, so 3 x 1000 solves cost ~30 s of CPU).
int cross_check_problems() {
  const char* text = std::getenv("FORMBENCH_WEIGHT_CROSS_CHECK_PROBLEMS");
  return text != nullptr && std::atoi(text) > 0 ? std::atoi(text) : 1000;
}

// Exact vs Ipopt on random problems of one fit mode. The QP variables x = (b, k) and the
// objective are compared directly; the weights as |da| * min(1, s) / (1 + |k|), because
// a = b / s inherits the solvers' error on b amplified by 1 / s, and the intercept k can
// dominate the size of the solution (and so Ipopt's absolute error on b).
void cross_check(FitMode mode) {
  WeightFitter exact(config_for(mode, WeightsSolverKind::kExact));
  // The reference uses Ipopt's monotone barrier update: on these problems it lands closer to the
  // exact optimum than the adaptive default and takes about 30% less time (fewer of Ipopt's
  // getrusage timer calls per solve). The default options are exercised by the tests below.
  WeightFitConfig reference = config_for(mode, WeightsSolverKind::kIpopt);
  reference.ipopt["mu_strategy"] = std::string("monotone");
  WeightFitter ipopt(reference);
  Rng rng(formbench::derive_seed(2024, {"weight-fit-cross-check", formbench::to_string(mode)}));
  const int kProblems = cross_check_problems();
  double max_weight = 0.0, max_scaled_weight = 0.0, max_x = 0.0, max_objective = 0.0;
  int active_bound = 0, at_minimum_scale = 0, rank_deficient = 0;
  double exact_s = 0.0, ipopt_s = 0.0;
  const double lb = exact.config().weight_lower_bound;
  for (int i = 0; i < kProblems; ++i) {
    const int kind = i % 5;
    const Samples s = random_problem(rng, kind, mode);
    const RankOneStatistics stats = s.statistics();
    if (kind == 2 || kind == 3) ++rank_deficient;
    const auto t0 = std::chrono::steady_clock::now();
    const WeightFitResult re = exact.fit(stats);
    const auto t1 = std::chrono::steady_clock::now();
    const WeightFitResult ri = ipopt.fit(stats);
    const auto t2 = std::chrono::steady_clock::now();
    exact_s += std::chrono::duration<double>(t1 - t0).count();
    ipopt_s += std::chrono::duration<double>(t2 - t1).count();
    INFO("mode " << formbench::to_string(mode) << " problem " << i << " kind " << kind
                 << " ipopt: " << ri.solver_message << " exact: " << re.solver_message);
    REQUIRE((re.ok() || re.status == WeightFitStatus::kScaleAtMinimum));
    REQUIRE(re.status == ri.status);
    CHECK(std::abs(re.weights.sum() - 1.0) < 1e-12);
    CHECK(re.weights.minCoeff() >= lb - 1e-12);
    CHECK(ri.weights.minCoeff() >= lb - 1e-9);
    if (re.weights.minCoeff() < lb + 1e-9) ++active_bound;
    if (!re.ok()) ++at_minimum_scale;

    const int n = static_cast<int>(re.weights.size());
    Eigen::VectorXd xe(n + 1), xi(n + 1);
    xe << re.scale * re.weights, re.intercept;
    xi << ri.scale * ri.weights, ri.intercept;
    const double dx = (xe - xi).cwiseAbs().maxCoeff() / (1.0 + xe.cwiseAbs().maxCoeff());
    const double dobj = std::abs(re.objective - ri.objective) / (1.0 + stats.cost_energy());
    max_x = std::max(max_x, dx);
    max_objective = std::max(max_objective, dobj);
    CHECK(dx < 1e-6);
    CHECK(dobj < 1e-9);
    // The exact optimum is never worse than Ipopt's (up to round-off).
    CHECK(re.objective <= ri.objective + 1e-12 * (1.0 + stats.cost_energy()));
    if (re.ok()) {
      // Weights in units of the fitted surrogate (s a per unit basis value), relative to the
      // size of the QP solution like dx: the intercept can dwarf b.
      const double dw = (re.weights - ri.weights).cwiseAbs().maxCoeff();
      const double dw_surrogate = dw * std::min(1.0, re.scale) / (1.0 + std::abs(re.intercept));
      max_weight = std::max(max_weight, dw);
      max_scaled_weight = std::max(max_scaled_weight, dw_surrogate);
      CHECK(dw_surrogate < 1e-6);
    }
  }
  std::printf(
      "[weights] %-7s exact vs ipopt, %d problems (%d rank-deficient or collinear, %d with an "
      "active lower bound, %d at the minimum scale): max |da| %.2e, max |da|*min(1,s)/(1+|k|) %.2e, "
      "max rel |dx| %.2e, max rel |dobjective| %.2e; mean time exact %.1f us, ipopt %.0f us "
      "(ratio %.0f)\n",
      formbench::to_string(mode), kProblems, rank_deficient, active_bound, at_minimum_scale,
      max_weight, max_scaled_weight, max_x, max_objective, 1e6 * exact_s / kProblems,
      1e6 * ipopt_s / kProblems, ipopt_s / exact_s);
  CHECK(active_bound > kProblems / 10);
}

}  // namespace

TEST_CASE("exact simplex weight fit matches Ipopt on random problems", "[weights][ipopt]") {
  cross_check(FitMode::kSimplex);
}

TEST_CASE("exact scaled weight fit matches Ipopt on random problems", "[weights][ipopt]") {
  cross_check(FitMode::kScaled);
}

TEST_CASE("exact affine weight fit matches Ipopt on random problems", "[weights][ipopt]") {
  cross_check(FitMode::kAffine);
}

TEST_CASE("simplex fit converges to the true weights when the cost is in the span",
          "[weights][ipopt]") {
  Rng rng(7);
  for (int trial = 0; trial < 5; ++trial) {
    const int n = 5;
    const Eigen::VectorXd a_true = random_simplex(rng, n, 0.02);
    // The Tikhonov bias is about regularization / (lambda_min(R) / mean diag R): make it
    // negligible here; the default's bias is checked below.
    WeightFitConfig config = config_for(FitMode::kSimplex, WeightsSolverKind::kExact);
    config.regularization = 1e-12;
    WeightFitter exact(config);
    config.solver = WeightsSolverKind::kIpopt;
    WeightFitter ipopt(config);
    WeightFitter exact_default(config_for(FitMode::kSimplex, WeightsSolverKind::kExact));
    RankOneStatistics stats(n);
    std::vector<double> errors;
    for (int i = 0; i < 60; ++i) {
      const Eigen::VectorXd f = random_vector(rng, n, 0.0, 1.0);
      stats.add(f, f.dot(a_true), 0.97);
      if (i == 0) continue;
      const WeightFitResult r = exact.fit(stats);
      REQUIRE(r.ok());
      errors.push_back((r.weights - a_true).cwiseAbs().maxCoeff());
    }
    INFO("trial " << trial << " errors after 2, 3, 4, 60 samples: " << errors[0] << " "
                  << errors[1] << " " << errors[2] << " " << errors.back());
    // On the simplex N - 1 = 4 samples determine the weights (the sum is the N-th equation):
    // three do not, four do (noise-free), and more keep them.
    CHECK(errors[0] > 1e-4);
    CHECK(errors[1] > 1e-4);
    CHECK(errors[2] < 1e-7);
    CHECK(errors.back() < 1e-7);
    const WeightFitResult ri = ipopt.fit(stats);
    REQUIRE(ri.ok());
    CHECK((ri.weights - a_true).cwiseAbs().maxCoeff() < 1e-7);
    const WeightFitResult rd = exact_default.fit(stats);
    REQUIRE(rd.ok());
    CHECK((rd.weights - a_true).cwiseAbs().maxCoeff() < 1e-3);
  }
}

TEST_CASE("scaled and affine fits recover weights, scale and intercept", "[weights][ipopt]") {
  Rng rng(8);
  for (FitMode mode : {FitMode::kScaled, FitMode::kAffine}) {
    for (WeightsSolverKind solver : {WeightsSolverKind::kExact, WeightsSolverKind::kIpopt}) {
      for (int trial = 0; trial < 5; ++trial) {
        const int n = 5;
        const Eigen::VectorXd a_true = random_simplex(rng, n, 0.02);
        const double s_true = rng.uniform(0.5, 10.0);
        const double k_true = mode == FitMode::kAffine ? rng.uniform(-5.0, 5.0) : 0.0;
        WeightFitConfig config = config_for(mode, solver);
        config.regularization = 1e-12;
        WeightFitter fitter(config);
        RankOneStatistics stats(n);
        for (int i = 0; i < 40; ++i) {
          const Eigen::VectorXd f = random_vector(rng, n, 0.0, 1.0);
          stats.add(f, s_true * f.dot(a_true) + k_true, 0.98);
        }
        const WeightFitResult r = fitter.fit(stats);
        INFO(formbench::to_string(mode) << " " << formbench::to_string(solver));
        REQUIRE(r.ok());
        CHECK((r.weights - a_true).cwiseAbs().maxCoeff() < 1e-7);
        CHECK(r.scale == Approx(s_true).epsilon(1e-7));
        CHECK(r.intercept == Approx(k_true).margin(1e-6));
        CHECK(r.residual < 1e-10 * stats.cost_energy());
      }
    }
  }
}

TEST_CASE("simplex fit of a cost outside the span is the constrained least-squares optimum",
          "[weights]") {
  Rng rng(9);
  WeightFitter fitter(config_for(FitMode::kSimplex, WeightsSolverKind::kExact));
  const double lb = fitter.config().weight_lower_bound;
  int with_active_bound = 0, interior = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 2 + trial % 5;
    Samples s;
    for (int i = 0; i < 25; ++i)
      s.add(random_vector(rng, n, 0.0, 1.0), rng.uniform(-1.0, 2.0), rng.uniform(0.8, 1.0));
    const WeightFitResult r = fitter.fit(s.statistics());
    REQUIRE(r.ok());
    // KKT from the stored samples: g = grad of ||F a - c||_W^2 + delta ||a||^2. Free weights
    // share one gradient value -lambda; a weight at its bound has a gradient no smaller.
    const Eigen::MatrixXd F = s.matrix();
    const Eigen::VectorXd w = s.data_weights();
    const Eigen::VectorXd g =
        2.0 * F.transpose() * (w.asDiagonal() * (F * r.weights - s.costs())) +
        2.0 * r.tikhonov * r.weights;
    const double tol = 1e-9 * (1.0 + g.cwiseAbs().maxCoeff());
    double free_sum = 0.0;
    int free_count = 0;
    for (int i = 0; i < n; ++i)
      if (r.weights[i] > lb + 1e-9) {
        free_sum += g[i];
        ++free_count;
      }
    REQUIRE(free_count > 0);
    const double common = free_sum / free_count;
    for (int i = 0; i < n; ++i) {
      if (r.weights[i] > lb + 1e-9) CHECK(std::abs(g[i] - common) < tol);
      else CHECK(g[i] >= common - tol);
    }
    if (free_count < n) ++with_active_bound;
    else {
      // No bound active: the equality-constrained least-squares closed form.
      ++interior;
      Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n + 1, n + 1);
      K.topLeftCorner(n, n) = 2.0 * (F.transpose() * w.asDiagonal() * F +
                                     r.tikhonov * Eigen::MatrixXd::Identity(n, n));
      K.block(0, n, n, 1).setOnes();
      K.block(n, 0, 1, n).setOnes();
      Eigen::VectorXd rhs(n + 1);
      rhs << 2.0 * F.transpose() * (w.asDiagonal() * s.costs()), 1.0;
      const Eigen::VectorXd closed = K.fullPivLu().solve(rhs).head(n);
      CHECK((closed - r.weights).cwiseAbs().maxCoeff() < 1e-9);
    }
  }
  CHECK(with_active_bound > 20);
  CHECK(interior > 20);

  // Brute force for N = 3: no point of a fine grid on the simplex beats the fit.
  for (int trial = 0; trial < 5; ++trial) {
    Samples s;
    for (int i = 0; i < 15; ++i)
      s.add(random_vector(rng, 3, 0.0, 1.0), rng.uniform(-1.0, 2.0), 0.9);
    const WeightFitResult r = fitter.fit(s.statistics());
    REQUIRE(r.ok());
    const int steps = 400;
    double best = std::numeric_limits<double>::infinity();
    Eigen::VectorXd best_a(3);
    for (int i = 0; i <= steps; ++i)
      for (int j = 0; i + j <= steps; ++j) {
        Eigen::VectorXd a(3);
        a << lb + (1.0 - 3 * lb) * i / steps, lb + (1.0 - 3 * lb) * j / steps, 0.0;
        a[2] = 1.0 - a[0] - a[1];
        const double value = explicit_residual(s, a, 0.0) + r.tikhonov * a.squaredNorm();
        if (value < best) {
          best = value;
          best_a = a;
        }
      }
    CHECK(r.objective <= best + 1e-12);
    CHECK(r.objective == Approx(explicit_residual(s, r.weights, 0.0) +
                                r.tikhonov * r.weights.squaredNorm())
                             .epsilon(1e-10));
    CHECK((best_a - r.weights).cwiseAbs().maxCoeff() < 0.05);
  }
}

TEST_CASE("scaled and affine fits with an interior optimum equal regularised least squares",
          "[weights]") {
  Rng rng(10);
  for (FitMode mode : {FitMode::kScaled, FitMode::kAffine}) {
    WeightFitter fitter(config_for(mode, WeightsSolverKind::kExact));
    int checked = 0;
    for (int trial = 0; trial < 100; ++trial) {
      const int n = 2 + trial % 5;
      const Eigen::VectorXd a_true = random_simplex(rng, n, 0.1);
      const double s_true = rng.uniform(1.0, 5.0);
      const double k_true = mode == FitMode::kAffine ? rng.uniform(-2.0, 2.0) : 0.0;
      Samples s;
      for (int i = 0; i < 30; ++i) {
        const Eigen::VectorXd f = random_vector(rng, n, 0.0, 1.0);
        s.add(f, s_true * f.dot(a_true) + k_true + 0.1 * rng.normal(), 0.95);
      }
      const WeightFitResult r = fitter.fit(s.statistics());
      REQUIRE(r.ok());
      if (r.weights.minCoeff() < fitter.config().weight_lower_bound + 1e-6) continue;
      // Closed form: (Ft^T W Ft + delta I) x = Ft^T W c with Ft = F (scaled) or [F 1] (affine).
      const int nv = mode == FitMode::kAffine ? n + 1 : n;
      Eigen::MatrixXd Ft(s.size(), nv);
      Ft.leftCols(n) = s.matrix();
      if (mode == FitMode::kAffine) Ft.col(n).setOnes();
      const Eigen::VectorXd w = s.data_weights();
      const Eigen::MatrixXd normal = Ft.transpose() * w.asDiagonal() * Ft +
                                     r.tikhonov * Eigen::MatrixXd::Identity(nv, nv);
      const Eigen::VectorXd x = normal.ldlt().solve(Ft.transpose() * (w.asDiagonal() * s.costs()));
      const double sum = x.head(n).sum();
      CHECK((x.head(n) / sum - r.weights).cwiseAbs().maxCoeff() < 1e-9);
      CHECK(r.scale == Approx(sum).epsilon(1e-9));
      if (mode == FitMode::kAffine) CHECK(r.intercept == Approx(x[n]).margin(1e-9));
      ++checked;
    }
    CHECK(checked > 50);
  }
}

TEST_CASE("scaled fit of a cost that no positive scale explains sits at the minimum scale",
          "[weights]") {
  // Negative costs against non-negative basis values: the best scale is the smallest allowed.
  Rng rng(12);
  WeightFitter fitter(config_for(FitMode::kScaled, WeightsSolverKind::kExact));
  WeightFitter ipopt(config_for(FitMode::kScaled, WeightsSolverKind::kIpopt));
  RankOneStatistics stats(4);
  for (int i = 0; i < 20; ++i) stats.add(random_vector(rng, 4, 0.0, 1.0), -rng.uniform(0.5, 1.0), 1.0);
  const WeightFitResult r = fitter.fit(stats);
  const WeightFitResult ri = ipopt.fit(stats);
  CHECK(r.status == WeightFitStatus::kScaleAtMinimum);
  CHECK(ri.status == WeightFitStatus::kScaleAtMinimum);
  CHECK_FALSE(r.ok());
  CHECK(r.scale == Approx(fitter.config().min_scale).epsilon(1e-9));
  CHECK(std::abs(r.weights.sum() - 1.0) < 1e-12);
  // The same positively correlated data give an ordinary optimum.
  RankOneStatistics positive(4);
  const Eigen::VectorXd a_true = random_simplex(rng, 4, 0.05);
  for (int i = 0; i < 20; ++i) {
    const Eigen::VectorXd f = random_vector(rng, 4, 0.0, 1.0);
    positive.add(f, 3.0 * f.dot(a_true), 1.0);
  }
  CHECK(fitter.fit(positive).ok());
}

TEST_CASE("warm-started sequential fits equal cold fits", "[weights]") {
  Rng rng(13);
  for (FitMode mode : {FitMode::kSimplex, FitMode::kScaled, FitMode::kAffine}) {
    WeightFitter warm(config_for(mode, WeightsSolverKind::kExact));
    RankOneStatistics stats(5);
    const Eigen::VectorXd a_true = random_simplex(rng, 5, 0.0);
    int total_examined = 0, fits = 0;
    WeightFitResult r;
    for (int i = 0; i < 200; ++i) {
      const Eigen::VectorXd f = random_vector(rng, 5, 0.0, 1.0);
      stats.add(f, 2.0 * f.dot(a_true) + 0.3 * std::sin(0.05 * i) + 0.02 * rng.normal(), 0.95);
      warm.fit(stats, r);
      WeightFitter cold(config_for(mode, WeightsSolverKind::kExact));
      const WeightFitResult rc = cold.fit(stats);
      REQUIRE(r.ok());
      REQUIRE(rc.ok());
      CHECK((r.weights - rc.weights).cwiseAbs().maxCoeff() < 1e-12);
      CHECK(std::abs(r.scale - rc.scale) < 1e-12 * (1.0 + rc.scale));
      total_examined += r.iterations;
      ++fits;
    }
    INFO(formbench::to_string(mode) << " mean active sets examined "
                                    << double(total_examined) / fits);
    // The last set or a neighbour of it is usually right: far fewer than the 2^(N+1) sets.
    CHECK(total_examined < 4 * fits);
  }
}

TEST_CASE("weight fit statuses, config validation and names", "[weights]") {
  WeightFitter fitter(WeightFitConfig{});
  RankOneStatistics empty(4);
  WeightFitResult r = fitter.fit(empty);
  CHECK(r.status == WeightFitStatus::kInsufficientData);
  CHECK(r.weights.size() == 4);
  CHECK(r.weights.sum() == Approx(1.0));

  RankOneStatistics forgotten(4);
  forgotten.add(Eigen::VectorXd::Ones(4), 1.0, 0.0);
  CHECK(fitter.fit(forgotten).status == WeightFitStatus::kInsufficientData);

  RankOneStatistics zero_basis(4);
  zero_basis.add(Eigen::VectorXd::Zero(4), 1.0, 1.0);
  CHECK(fitter.fit(zero_basis).status == WeightFitStatus::kInsufficientData);
  // An intercept alone can still be fitted.
  WeightFitter affine(config_for(FitMode::kAffine, WeightsSolverKind::kExact));
  const WeightFitResult ra = affine.fit(zero_basis);
  CHECK(ra.status == WeightFitStatus::kScaleAtMinimum);  // nothing for the basis to explain
  CHECK(ra.intercept == Approx(1.0).epsilon(1e-4));  // up to the Tikhonov shrinkage

  // Rank-deficient data without regularisation: the exact solver reports it.
  WeightFitConfig unregularised;
  unregularised.regularization = 0.0;
  WeightFitter strict(unregularised);
  RankOneStatistics one_sample(4);
  one_sample.add(Eigen::Vector4d(1.0, 0.5, 0.2, 0.1), 1.0, 1.0);
  const WeightFitResult rs = strict.fit(one_sample);
  CHECK(rs.status == WeightFitStatus::kSolverFailed);
  CHECK(rs.weights.sum() == Approx(1.0));
  // With the default regularisation the same data fit.
  CHECK(fitter.fit(one_sample).ok());

  WeightFitConfig c;
  c.weight_lower_bound = 0.0;
  CHECK_THROWS_AS(c.validate(), std::invalid_argument);
  c = WeightFitConfig{};
  c.min_scale = 0.0;
  CHECK_THROWS_AS(c.validate(), std::invalid_argument);
  c = WeightFitConfig{};
  c.regularization = -1e-3;
  CHECK_THROWS_AS(WeightFitter(c), std::invalid_argument);
  c = WeightFitConfig{};
  c.weight_lower_bound = 0.25;
  CHECK_NOTHROW(c.validate_for(3));
  CHECK_THROWS_AS(c.validate_for(4), std::invalid_argument);
  CHECK_THROWS_AS(c.validate_for(formbench::kMaxWeightBasis + 1), std::invalid_argument);
  WeightFitter quarter(c);
  CHECK_THROWS_AS(quarter.fit(empty), std::invalid_argument);

  for (FitMode m : {FitMode::kSimplex, FitMode::kScaled, FitMode::kAffine})
    CHECK(formbench::enum_from_string<formbench::FitMode>(formbench::to_string(m)) == m);
  for (WeightsSolverKind k : {WeightsSolverKind::kIpopt, WeightsSolverKind::kExact})
    CHECK(formbench::enum_from_string<formbench::WeightsSolverKind>(formbench::to_string(k)) == k);
  CHECK_FALSE(formbench::enum_from_string<formbench::FitMode>("Simplex").has_value());
  CHECK_FALSE(formbench::enum_from_string<formbench::WeightsSolverKind>("gurobi").has_value());
  CHECK(std::string(formbench::to_string(WeightFitStatus::kSolverFailed)) == "solver_failed");

  WeightFitConfig bad_ipopt = config_for(FitMode::kSimplex, WeightsSolverKind::kIpopt);
  bad_ipopt.ipopt["no_such_option"] = 1;
  WeightFitter broken(bad_ipopt);
  RankOneStatistics some(2);
  some.add(Eigen::Vector2d(1.0, 0.0), 1.0, 1.0);
  some.add(Eigen::Vector2d(0.0, 1.0), 0.0, 1.0);
  const WeightFitResult rb = broken.fit(some);
  CHECK(rb.status == WeightFitStatus::kSolverFailed);
  CHECK(rb.solver_message.find("no_such_option") != std::string::npos);
}
