// The per-plan neighbour readings: the min-cost assignment solver against brute force on many
// random small cases (ties included), the capacity rule for more entities than agents, the
// nearest-k choice, and the hysteresis that keeps a choice unless a new one is better by a margin.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numeric>
#include <vector>

#include "formbench/core/allocation_counter.hpp"
#include "formbench/core/random.hpp"
#include "formbench/costs/min_cost_assignment.hpp"
#include "formbench/costs/neighbour_selection.hpp"

using namespace formbench;

namespace {

constexpr double kForbidden = std::numeric_limits<double>::infinity();

// Lowest total of owner maps entity -> agent with at most `capacity` entities per agent, over
// allowed (finite) pairs; +inf when there is none.
double brute_force_capacitated(const Eigen::MatrixXd& cost, int capacity) {
  const int m = static_cast<int>(cost.rows());
  const int e = static_cast<int>(cost.cols());
  std::vector<int> load(static_cast<size_t>(m), 0);
  double best = std::numeric_limits<double>::infinity();
  std::function<void(int, double)> visit = [&](int j, double sum) {
    if (j == e) {
      best = std::min(best, sum);
      return;
    }
    for (int i = 0; i < m; ++i) {
      if (load[static_cast<size_t>(i)] == capacity || !std::isfinite(cost(i, j))) continue;
      ++load[static_cast<size_t>(i)];
      visit(j + 1, sum + cost(i, j));
      --load[static_cast<size_t>(i)];
    }
  };
  visit(0, 0.0);
  return best;
}

// Lowest sum_r cost(r, c(r)) over every injective map of rows to columns: the rows as entities
// owned by the columns, one each.
double brute_force_assignment(const Eigen::MatrixXd& cost) { return brute_force_capacitated(cost.transpose(), 1); }

NeighbourSpec spec_of(NeighbourKind kind, double hysteresis, int k = 1) {
  NeighbourSpec spec;
  spec.kind = kind;
  spec.hysteresis = hysteresis;
  spec.nearest_count = k;
  return spec;
}

// Owner of each entity from the pairs (-1 when none).
std::vector<int> owners(const NeighbourSelection& selection) {
  std::vector<int> owner(static_cast<size_t>(selection.entities()), -1);
  for (const NeighbourPair& pair : selection.pairs()) {
    REQUIRE(owner[static_cast<size_t>(pair.entity)] == -1);  // each entity at most once
    owner[static_cast<size_t>(pair.entity)] = pair.agent;
  }
  return owner;
}

double total_cost(const Eigen::MatrixXd& cost, const NeighbourSelection& selection) {
  double total = 0.0;
  for (const NeighbourPair& pair : selection.pairs()) total += cost(pair.agent, pair.entity);
  return total;
}

}  // namespace

TEST_CASE("min-cost assignment matches brute force on random small cases", "[assignment]") {
  Rng rng(derive_seed(4242, {"costs", "assignment-brute-force"}));
  MinCostAssignment solver;
  std::vector<int> column;
  int cases = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const int n = static_cast<int>(rng.below(6));
    const int m = n + static_cast<int>(rng.below(7 - static_cast<unsigned>(n)));
    Eigen::MatrixXd cost(n, m);
    // Half the cases on a coarse integer grid, so that ties are common.
    const bool coarse = trial % 2 == 0;
    for (int r = 0; r < n; ++r)
      for (int c = 0; c < m; ++c)
        cost(r, c) = coarse ? static_cast<double>(rng.below(4)) : rng.uniform(0.0, 10.0);
    const double total = solver.solve(cost, column);
    INFO("trial " << trial << ": " << n << " x " << m);
    REQUIRE(column.size() == static_cast<size_t>(n));
    std::vector<int> sorted = column;
    std::sort(sorted.begin(), sorted.end());
    CHECK(std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end());  // distinct columns
    double sum = 0.0;
    for (int r = 0; r < n; ++r) {
      REQUIRE(column[static_cast<size_t>(r)] >= 0);
      REQUIRE(column[static_cast<size_t>(r)] < m);
      sum += cost(r, column[static_cast<size_t>(r)]);
    }
    CHECK(total == Approx(sum).margin(1e-12));
    CHECK(total == Approx(brute_force_assignment(cost)).margin(1e-9));
    ++cases;
  }
  CHECK(cases == 2000);
}

TEST_CASE("min-cost assignment: hand case, sizes and bad input", "[assignment]") {
  MinCostAssignment solver;
  std::vector<int> column;
  Eigen::MatrixXd cost(3, 3);
  cost << 4, 1, 3,
          2, 0, 5,
          3, 2, 2;
  // Row 1 wants column 1 (0) but row 0 needs it more: 1 + 2 + 2 = 5 is the optimum.
  CHECK(solver.solve(cost, column) == 5.0);
  CHECK(column == std::vector<int>{1, 0, 2});
  CHECK(solver.solve(Eigen::MatrixXd(0, 3), column) == 0.0);
  CHECK(column.empty());
  CHECK_THROWS_WITH(solver.solve(Eigen::MatrixXd::Zero(3, 2), column), Catch::Contains("rows <= columns"));
  cost(1, 1) = NAN;
  CHECK_THROWS_WITH(solver.solve(cost, column), Catch::Contains("finite"));
}

TEST_CASE("assigned: every entity to one agent, at most ceil(E/M) each, minimal total",
          "[assignment][neighbours]") {
  Rng rng(derive_seed(4242, {"costs", "assigned-capacity"}));
  for (int trial = 0; trial < 500; ++trial) {
    const int m = 1 + static_cast<int>(rng.below(4));
    const int e = static_cast<int>(rng.below(8));
    Eigen::MatrixXd cost(m, e);
    for (int i = 0; i < m; ++i)
      for (int j = 0; j < e; ++j) cost(i, j) = rng.uniform(0.0, 2.0);
    NeighbourSelection selection(spec_of(NeighbourKind::assigned, 0.05));
    selection.update(cost);
    INFO("trial " << trial << ": " << m << " agents, " << e << " entities");
    const std::vector<int> owner = owners(selection);
    const int capacity = e == 0 ? 0 : (e + m - 1) / m;
    std::vector<int> load(static_cast<size_t>(m), 0);
    for (int j = 0; j < e; ++j) {
      REQUIRE(owner[static_cast<size_t>(j)] >= 0);  // every entity is covered
      ++load[static_cast<size_t>(owner[static_cast<size_t>(j)])];
    }
    for (int i = 0; i < m; ++i) CHECK(load[static_cast<size_t>(i)] <= capacity);
    if (e > 0) CHECK(total_cost(cost, selection) == Approx(brute_force_capacitated(cost, capacity)).margin(1e-9));
    // The pairs come ordered by agent, then entity.
    CHECK(std::is_sorted(selection.pairs().begin(), selection.pairs().end(),
                         [](const NeighbourPair& a, const NeighbourPair& b) {
                           return a.agent < b.agent || (a.agent == b.agent && a.entity < b.entity);
                         }));
  }
}

TEST_CASE("assigned: forbidden pairs are avoided, and dropped when unavoidable",
          "[assignment][neighbours]") {
  // Agents watching agents: the diagonal is forbidden.
  Eigen::MatrixXd cost(3, 3);
  cost << kForbidden, 1.0, 5.0,
          1.0, kForbidden, 2.0,
          5.0, 2.0, kForbidden;
  NeighbourSelection selection(spec_of(NeighbourKind::assigned, 0.0));
  selection.update(cost);
  for (const NeighbourPair& pair : selection.pairs()) CHECK(pair.agent != pair.entity);
  CHECK(selection.pairs().size() == 3);
  CHECK(total_cost(cost, selection) == Approx(brute_force_capacitated(cost, 1)));
  // One agent, itself the only entity: no allowed pair, so none.
  NeighbourSelection alone(spec_of(NeighbourKind::assigned, 0.0));
  alone.update(Eigen::MatrixXd::Constant(1, 1, kForbidden));
  CHECK(alone.ready());
  CHECK(alone.pairs().empty());
  // No entities, or no agents: nothing to choose, but ready.
  NeighbourSelection empty(spec_of(NeighbourKind::assigned, 0.0));
  empty.update(Eigen::MatrixXd(4, 0));
  CHECK(empty.ready());
  CHECK(empty.pairs().empty());
  empty.update(Eigen::MatrixXd(0, 3));
  CHECK(empty.pairs().empty());
  CHECK_THROWS_WITH(empty.update(Eigen::MatrixXd::Constant(2, 2, -1.0)), Catch::Contains(">= 0 or +inf"));
  CHECK_THROWS_WITH(empty.update(Eigen::MatrixXd::Constant(2, 2, NAN)), Catch::Contains(">= 0 or +inf"));
  CHECK_THROWS_AS(NeighbourSelection(spec_of(NeighbourKind::all, 0.0)), std::invalid_argument);
}

TEST_CASE("assigned: hysteresis keeps the choice unless the new one wins by the margin",
          "[assignment][neighbours][hysteresis]") {
  NeighbourSelection selection(spec_of(NeighbourKind::assigned, 0.05));
  Eigen::MatrixXd cost(2, 2);
  cost << 0.0, 1.0,
          1.0, 0.0;
  CHECK(selection.update(cost));  // the first choice is always taken
  CHECK(owners(selection) == std::vector<int>{0, 1});
  CHECK(selection.changes() == 1);
  CHECK_FALSE(selection.update(cost));  // same costs: no change (prepare is idempotent)
  // Swapping would cost 0.96 against 1.0 now: better by 0.04 < 0.05, so keep.
  cost << 0.5, 0.48,
          0.48, 0.5;
  CHECK_FALSE(selection.update(cost));
  CHECK(owners(selection) == std::vector<int>{0, 1});
  // Better by 0.2 > 0.05: swap.
  cost << 0.5, 0.4,
          0.4, 0.5;
  CHECK(selection.update(cost));
  CHECK(owners(selection) == std::vector<int>{1, 0});
  CHECK(selection.changes() == 2);
  // Swapping back must again win by the margin: a tie does not switch, even with no margin.
  NeighbourSelection eager(spec_of(NeighbourKind::assigned, 0.0));
  cost << 0.0, 1.0,
          1.0, 0.0;
  eager.update(cost);
  cost << 0.5, 0.5,
          0.5, 0.5;
  CHECK_FALSE(eager.update(cost));
  CHECK(owners(eager) == std::vector<int>{0, 1});
  cost << 0.5, 0.5 - 1e-9,
          0.5, 0.5;
  CHECK(eager.update(cost));  // any strict improvement switches at hysteresis 0
  CHECK(owners(eager) == std::vector<int>{1, 0});
  // New sizes reset the choice, whatever the margin.
  NeighbourSelection sticky(spec_of(NeighbourKind::assigned, 100.0));
  sticky.update(cost);
  Eigen::MatrixXd bigger(3, 2);
  bigger << 1.0, 1.0,
            1.0, 1.0,
            0.0, 1.0;
  CHECK(sticky.update(bigger));
  CHECK(owners(sticky)[0] == 2);
}

TEST_CASE("nearest: each agent's k cheapest entities, with per-agent hysteresis",
          "[neighbours][hysteresis]") {
  Eigen::MatrixXd cost(2, 4);
  cost << 0.3, 0.1, 0.2, kForbidden,
          0.5, 0.5, 0.1, 0.4;
  NeighbourSelection two(spec_of(NeighbourKind::nearest, 0.05, 2));
  two.update(cost);
  const std::vector<NeighbourPair> expected{{0, 1}, {0, 2}, {1, 2}, {1, 3}};
  CHECK(std::vector<NeighbourPair>(two.pairs().begin(), two.pairs().end()) == expected);
  // k above the allowed entities takes what there is (agent 0 may not take entity 3).
  NeighbourSelection many(spec_of(NeighbourKind::nearest, 0.05, 10));
  many.update(cost);
  CHECK(many.pairs().size() == 3 + 4);
  // Ties go to the lower index.
  NeighbourSelection one(spec_of(NeighbourKind::nearest, 0.05, 1));
  Eigen::MatrixXd tie = Eigen::MatrixXd::Constant(1, 3, 0.7);
  one.update(tie);
  CHECK(one.pairs()[0] == NeighbourPair{0, 0});
  // Hysteresis per agent: entity 2 becomes nearer to agent 0 by 0.03 (< 0.05): kept; by 0.2:
  // switched. Agent 1's set is judged on its own.
  Eigen::MatrixXd c(2, 3);
  c << 0.1, 0.5, 0.5,
       0.5, 0.1, 0.5;
  one = NeighbourSelection(spec_of(NeighbourKind::nearest, 0.05, 1));
  one.update(c);
  c << 0.1, 0.5, 0.07,
       0.5, 0.1, 0.5;
  CHECK_FALSE(one.update(c));
  CHECK(one.pairs()[0] == NeighbourPair{0, 0});
  c << 0.3, 0.5, 0.1,
       0.5, 0.1, 0.5;
  CHECK(one.update(c));
  CHECK(one.pairs()[0] == NeighbourPair{0, 2});
  CHECK(one.pairs()[1] == NeighbourPair{1, 1});
}

TEST_CASE("neighbour selection does not allocate once sized", "[neighbours][allocation]") {
  if (!allocation_counter_linked()) {
    WARN("allocation counting is off in this build (sanitizer)");
    return;
  }
  Eigen::MatrixXd cost(4, 7);
  Rng rng(3);
  for (Eigen::Index i = 0; i < cost.size(); ++i) cost(i) = rng.uniform(0.0, 1.0);
  NeighbourSelection assigned(spec_of(NeighbourKind::assigned, 0.0));
  NeighbourSelection nearest(spec_of(NeighbourKind::nearest, 0.0, 3));
  assigned.update(cost);
  nearest.update(cost);
  cost = cost.reverse().eval();
  const AllocationCounter counter;
  assigned.update(cost);
  nearest.update(cost);
  CHECK(counter.calls() == 0);
}
