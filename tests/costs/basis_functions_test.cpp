// Basis functions, eqs. (surr_proximity_cost) .. (surr_collision_avoidance_cost), and the
// protection_softmin extension: every registered function's analytic gradient, with every
// neighbour reading, against (fourth-order) central finite differences on hundreds of random and
// near-degenerate configurations, hand-computed values, the neighbour cutoff, the softmin's
// limit, the registry, and no allocation per call.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <string>

#include "formbench/core/allocation_counter.hpp"
#include "formbench/core/random.hpp"
#include "formbench/costs/basis_function.hpp"
#include "formbench/costs/true_costs.hpp"

using namespace formbench;

namespace {

struct Configuration {
  std::string kind;
  Eigen::Matrix2Xd agents;
  Vec2 payload;
  std::vector<Vec2> threats;
  std::vector<Vec2> obstacles;
  CostContext context() const { return CostContext{payload, &threats, &obstacles}; }
};

Vec2 uniform_in_arena(Rng& rng) {
  const double x = rng.uniform(-1.6, 1.6);
  const double y = rng.uniform(-1.0, 1.0);
  return Vec2(x, y);
}

Vec2 random_offset(Rng& rng, double log10_min, double log10_max) {
  const double length = std::pow(10.0, rng.uniform(log10_min, log10_max));
  const double angle = rng.uniform(0.0, 2.0 * std::numbers::pi);
  return length * Vec2(std::cos(angle), std::sin(angle));
}

Configuration random_configuration(Rng& rng) {
  Configuration c;
  c.kind = "random";
  c.payload = uniform_in_arena(rng);
  const int agents = 1 + static_cast<int>(rng.below(5));
  const int threats = static_cast<int>(rng.below(5));
  const int obstacles = static_cast<int>(rng.below(5));
  c.agents.resize(2, agents);
  for (int j = 0; j < agents; ++j) c.agents.col(j) = uniform_in_arena(rng);
  for (int i = 0; i < threats; ++i) c.threats.push_back(uniform_in_arena(rng));
  for (int k = 0; k < obstacles; ++k) c.obstacles.push_back(uniform_in_arena(rng));
  return c;
}

// Random configurations and, for each, one near-degenerate variant of a kind chosen in turn.
std::vector<Configuration> gradient_configurations() {
  Rng rng(derive_seed(4242, {"costs", "basis-gradients"}));
  std::vector<Configuration> all;
  for (int trial = 0; trial < 200; ++trial) {
    Configuration c = random_configuration(rng);
    all.push_back(c);
    // Ensure the entities the variant needs exist.
    if (c.threats.empty()) c.threats.push_back(uniform_in_arena(rng));
    if (c.obstacles.empty()) c.obstacles.push_back(uniform_in_arena(rng));
    if (c.agents.cols() < 2) {
      c.agents.conservativeResize(2, 2);
      c.agents.col(1) = uniform_in_arena(rng);
    }
    const Vec2 threat = c.threats[0];
    const Vec2 to_threat = threat - c.payload;
    switch (trial % 10) {
      case 0:
        c.kind = "agent near payload";
        c.agents.col(0) = c.payload + random_offset(rng, -4, -2);
        break;
      case 1:
        c.kind = "agent on payload";
        c.agents.col(0) = c.payload;
        break;
      case 2:
        c.kind = "agent near threat";
        c.agents.col(0) = threat + random_offset(rng, -4, -2);
        break;
      case 3:
        c.kind = "agents almost coincident";
        c.agents.col(1) = c.agents.col(0) + random_offset(rng, -5, -2);
        break;
      case 4:
        c.kind = "agents coincident";
        c.agents.col(1) = c.agents.col(0);
        break;
      case 5:
        c.kind = "colinear between";
        c.agents.col(0) = c.payload + rng.uniform(0.05, 0.95) * to_threat;
        break;
      case 6:
        c.kind = "colinear beyond threat";
        c.agents.col(0) = c.payload + rng.uniform(1.05, 2.0) * to_threat;
        break;
      case 7:
        c.kind = "colinear behind payload";
        c.agents.col(0) = c.payload - rng.uniform(0.05, 1.0) * to_threat;
        break;
      case 8:
        c.kind = "agent near obstacle";
        c.agents.col(0) = c.obstacles[0] + random_offset(rng, -4, -1);
        break;
      case 9: {
        // Inside the default cutoff band (radius 0.6 m, width 0.2 m) of a threat, an obstacle
        // and another agent at once.
        c.kind = "in cutoff band";
        const Vec2 base = c.agents.col(0);
        c.threats[0] = base + random_offset(rng, std::log10(0.41), std::log10(0.59));
        c.obstacles[0] = base + random_offset(rng, std::log10(0.41), std::log10(0.59));
        c.agents.col(1) = base + random_offset(rng, std::log10(0.41), std::log10(0.59));
        break;
      }
    }
    all.push_back(c);
  }
  return all;
}

// max_k |g_k - fd_k| / max(max_k |fd_k|, floor): relative, with an absolute floor so that an
// exactly flat function (no obstacles, say) does not divide by zero.
double gradient_error(const BasisFunction& f, const Configuration& c, std::string* worst_kind) {
  const CostContext context = c.context();
  Eigen::Matrix2Xd grad(2, c.agents.cols());
  const double value = f.value_and_gradient(c.agents, context, grad);
  REQUIRE(value == Approx(f.value(c.agents, context)).epsilon(1e-14).margin(1e-300));
  // Fourth-order central differences: the protection basis bends on the scale eps = 1 mm near
  // the payload, where the second-order stencil's h^2 error would dominate.
  const double h = 1e-6;
  Eigen::Matrix2Xd fd(2, c.agents.cols());
  Eigen::Matrix2Xd shifted = c.agents;
  const auto shifted_value = [&](Eigen::Index j, int k, double offset) {
    shifted(k, j) = c.agents(k, j) + offset;
    const double result = f.value(shifted, context);
    shifted(k, j) = c.agents(k, j);
    return result;
  };
  for (Eigen::Index j = 0; j < c.agents.cols(); ++j) {
    for (int k = 0; k < 2; ++k) {
      fd(k, j) = (8.0 * (shifted_value(j, k, h) - shifted_value(j, k, -h)) -
                  (shifted_value(j, k, 2 * h) - shifted_value(j, k, -2 * h))) /
                 (12.0 * h);
    }
  }
  const double error = (grad - fd).cwiseAbs().maxCoeff() / std::max(fd.cwiseAbs().maxCoeff(), 1e-3);
  if (worst_kind) *worst_kind = c.kind;
  return error;
}

BasisSpec spec_named(const std::string& name, NeighbourKind kind) {
  BasisSpec spec;
  spec.name = name;
  spec.neighbours.kind = kind;
  return spec;
}

// One basis function under one reading, for the gradient check.
struct GradientCase {
  std::string name;
  NeighbourKind kind;
  int nearest_count = 1;
  double temperature = kDefaultSoftminTemperature;
  std::string label() const {
    std::string text = to_string(kind);
    if (kind == NeighbourKind::nearest) text += " k=" + std::to_string(nearest_count);
    if (name == "protection_softmin") {
      char buffer[32];
      std::snprintf(buffer, sizeof buffer, "T=%g", temperature);
      text = buffer;
    }
    return text;
  }
};

std::vector<GradientCase> gradient_cases() {
  std::vector<GradientCase> cases;
  for (const std::string& name : paper_basis_function_names()) {
    cases.push_back({name, NeighbourKind::all});
    // Proximity and payload avoidance have no neighbour set.
    if (name == "proximity" || name == "payload_avoidance") continue;
    for (NeighbourKind kind :
         {NeighbourKind::within_radius, NeighbourKind::assigned, NeighbourKind::nearest}) {
      cases.push_back({name, kind});
    }
    cases.push_back({name, NeighbourKind::nearest, 2});
  }
  for (double temperature : {0.01, kDefaultSoftminTemperature, 1.0})
    cases.push_back({"protection_softmin", NeighbourKind::all, 1, temperature});
  return cases;
}

}  // namespace

TEST_CASE("basis gradients match central finite differences", "[basis][gradient]") {
  const GradientCase gc = GENERATE(from_range(gradient_cases()));
  BasisSpec spec = spec_named(gc.name, gc.kind);
  spec.neighbours.nearest_count = gc.nearest_count;
  spec.temperature = gc.temperature;
  const auto f = make_basis_function(spec);
  REQUIRE(f->name() == gc.name);
  static const std::vector<Configuration> configurations = gradient_configurations();
  double max_error = 0.0;
  std::string worst = "none";
  for (const Configuration& c : configurations) {
    // Sets chosen per plan are fixed here, at the configuration, and held while the finite
    // differences move the agents: the gradient is that of f with N_i fixed.
    f->prepare(c.agents, c.context());
    std::string kind_of_case;
    const double error = gradient_error(*f, c, &kind_of_case);
    if (error > max_error) {
      max_error = error;
      worst = kind_of_case;
    }
  }
  std::printf(
      "[gradient check] %-18s neighbours=%-17s configurations=%zu max_rel_error=%.2e (%s)\n",
      gc.name.c_str(), gc.label().c_str(), configurations.size(), max_error, worst.c_str());
  INFO(gc.name << " / " << gc.label() << ": worst case '" << worst << "'");
  CHECK(max_error < 1e-6);
}

TEST_CASE("basis values on hand-computed configurations", "[basis]") {
  const std::vector<Vec2> threats{Vec2(1.0, 0.0)};
  const std::vector<Vec2> obstacles{Vec2(0.0, 1.0)};
  const CostContext context{Vec2(0.0, 0.0), &threats, &obstacles};
  const double zeta = kDefaultZetaPerM2;
  Eigen::Matrix2Xd agents(2, 2);
  agents << 0.5, 0.0,
            0.0, 0.8;  // agent 1 at (0.5, 0) between threat and payload; agent 2 at (0, 0.8)
  const auto value = [&](const std::string& name) {
    return make_basis_function(spec_named(name, NeighbourKind::all))->value(agents, context);
  };
  CHECK(value("proximity") == Approx(0.25 + 0.64));
  // Agent 1: los = -1 (up to eps^2 / 2d^2); agent 2: to threat (1, -0.8), to payload (0, -0.8):
  // cos = 0.64 / (0.8 sqrt(1.64)).
  CHECK(value("protection") == Approx(-1.0 + 0.64 / (0.8 * std::sqrt(1.64))).margin(1e-5));
  CHECK(value("obstacle") == Approx(std::exp(-zeta * (0.25 + 1.0)) + std::exp(-zeta * 0.04)));
  CHECK(value("agent_avoidance") == Approx(2.0 * std::exp(-zeta * (0.25 + 0.64))));
  CHECK(value("payload_avoidance") == Approx(std::exp(-zeta * 0.25) + std::exp(-zeta * 0.64)));
  // An agent on the payload: exp(0) = 1 each.
  agents.setZero();
  CHECK(value("payload_avoidance") == Approx(2.0));
  CHECK(value("agent_avoidance") == Approx(2.0));
  CHECK(value("proximity") == 0.0);
}

TEST_CASE("zeta sets the decay of the exponential bases", "[basis]") {
  const std::vector<Vec2> obstacles{Vec2(0.3, 0.0)};
  const CostContext context{Vec2(0.0, 0.0), nullptr, &obstacles};
  Eigen::Matrix2Xd agents(2, 1);
  agents << 0.0, 0.0;
  for (double zeta : {1.0, 10.0, 100.0}) {
    BasisSpec spec = spec_named("obstacle", NeighbourKind::all);
    spec.zeta_per_m2 = zeta;
    CHECK(make_basis_function(spec)->value(agents, context) == Approx(std::exp(-zeta * 0.09)));
  }
}

TEST_CASE("within_radius neighbours: full weight inside, none outside, smooth between",
          "[basis][neighbours]") {
  NeighbourSpec spec;
  spec.kind = NeighbourKind::within_radius;
  spec.radius_m = 0.6;
  spec.cutoff_width_m = 0.2;
  CHECK(neighbour_weight(spec, 0.0).weight == 1.0);
  CHECK(neighbour_weight(spec, 0.39).weight == 1.0);
  CHECK(neighbour_weight(spec, 0.6).weight == 0.0);
  CHECK(neighbour_weight(spec, 2.0).weight == 0.0);
  CHECK(neighbour_weight(spec, 0.5).weight == Approx(0.5));
  // dw/dd against central differences across the band, and continuity at its ends.
  double max_error = 0.0;
  for (double d = 0.39; d <= 0.61; d += 0.001) {
    const double h = 1e-7;
    const double fd =
        (neighbour_weight(spec, d + h).weight - neighbour_weight(spec, d - h).weight) / (2 * h);
    max_error = std::max(max_error, std::abs(fd - neighbour_weight(spec, d).derivative_per_m));
  }
  CHECK(max_error < 1e-6);
  CHECK(neighbour_weight(spec, 0.4 + 1e-9).weight == Approx(1.0).margin(1e-12));
  CHECK(neighbour_weight(spec, 0.6 - 1e-9).weight == Approx(0.0).margin(1e-12));

  // A threat beyond the radius does not change the protection basis; one inside counts fully.
  const std::vector<Vec2> near_threat{Vec2(0.3, 0.0)};
  std::vector<Vec2> both_threats{Vec2(0.3, 0.0), Vec2(0.3, 0.9)};
  const Vec2 payload(-0.2, 0.0);
  Eigen::Matrix2Xd agents(2, 1);
  agents << 0.0, 0.0;
  BasisSpec protection = spec_named("protection", NeighbourKind::within_radius);
  protection.neighbours = spec;
  const auto f = make_basis_function(protection);
  const auto f_all = make_basis_function(spec_named("protection", NeighbourKind::all));
  const CostContext near_only{payload, &near_threat, nullptr};
  const CostContext both{payload, &both_threats, nullptr};
  CHECK(f->value(agents, both) == f->value(agents, near_only));
  CHECK(f->value(agents, near_only) == Approx(f_all->value(agents, near_only)));
  CHECK(f_all->value(agents, both) != Approx(f_all->value(agents, near_only)));
  // Moving the far threat through the band changes the value continuously.
  both_threats[1] = Vec2(0.3, 0.6);
  double previous = f->value(agents, both);
  double largest_jump = 0.0;
  // The far threat at (0.3, y) is 0.67 m away at y = 0.6 and 0.36 m at y = 0.2; a hard cut at
  // 0.6 m would jump by |los| = 0.5 there.
  for (double y = 0.6; y >= 0.2; y -= 0.0005) {
    both_threats[1] = Vec2(0.3, y);
    const double current = f->value(agents, both);
    largest_jump = std::max(largest_jump, std::abs(current - previous));
    previous = current;
  }
  CHECK(largest_jump < 0.01);
}

TEST_CASE("basis registry and spec validation", "[basis]") {
  const std::vector<std::string> paper{"proximity", "protection", "obstacle", "agent_avoidance",
                                       "payload_avoidance"};
  std::vector<std::string> expected = paper;
  expected.push_back("protection_softmin");
  REQUIRE(basis_function_names() == expected);
  REQUIRE(paper_basis_function_names() == paper);
  BasisDefinition unmade;
  unmade.name = "nothing";
  CHECK_THROWS_WITH(register_basis_function(unmade), "basis function 'nothing' has no make function");
  CHECK(basis_function_names() == expected);
  try {
    make_basis_function(spec_named("proximty", NeighbourKind::all));
    FAIL("an unknown name must throw");
  } catch (const std::invalid_argument& error) {
    const std::string message = error.what();
    CHECK(message.find("'proximty'") != std::string::npos);
    CHECK(message.find("proximity, protection, obstacle, agent_avoidance, payload_avoidance") !=
          std::string::npos);
  }
  BasisSpec spec = spec_named("obstacle", NeighbourKind::all);
  spec.zeta_per_m2 = 0.0;
  CHECK_THROWS_WITH(make_basis_function(spec), Catch::Contains("zeta_per_m2"));
  spec = spec_named("protection", NeighbourKind::all);
  spec.los_epsilon_m = 0.0;
  CHECK_THROWS_WITH(make_basis_function(spec), Catch::Contains("los_epsilon_m"));
  spec = spec_named("agent_avoidance", NeighbourKind::within_radius);
  spec.neighbours.cutoff_width_m = 0.0;
  CHECK_THROWS_WITH(make_basis_function(spec), Catch::Contains("cutoff_width_m"));
  spec.neighbours.cutoff_width_m = spec.neighbours.radius_m;
  CHECK_THROWS_WITH(make_basis_function(spec), Catch::Contains("cutoff_width_m"));
  CHECK(enum_names<NeighbourKind>() == std::vector<std::string>{"all", "within_radius", "assigned", "nearest"});
  spec = spec_named("protection", NeighbourKind::nearest);
  spec.neighbours.nearest_count = 0;
  CHECK_THROWS_WITH(make_basis_function(spec), Catch::Contains("neighbours.k"));
  for (NeighbourKind kind : {NeighbourKind::assigned, NeighbourKind::nearest}) {
    spec = spec_named("obstacle", kind);
    spec.neighbours.hysteresis = -0.1;
    CHECK_THROWS_WITH(make_basis_function(spec), Catch::Contains("neighbours.hysteresis"));
    spec.neighbours.hysteresis = NAN;
    CHECK_THROWS_WITH(make_basis_function(spec), Catch::Contains("neighbours.hysteresis"));
  }
  // Fields of other kinds are not checked: the default kind ignores k and the hysteresis.
  spec = spec_named("obstacle", NeighbourKind::all);
  spec.neighbours.nearest_count = 0;
  spec.neighbours.hysteresis = -1.0;
  CHECK_NOTHROW(make_basis_function(spec));
  spec = spec_named("protection_softmin", NeighbourKind::all);
  spec.temperature = 0.0;
  CHECK_THROWS_WITH(make_basis_function(spec), Catch::Contains("temperature"));
  spec.temperature = INFINITY;
  CHECK_THROWS_WITH(make_basis_function(spec), Catch::Contains("temperature"));
  spec = spec_named("protection_softmin", NeighbourKind::assigned);
  CHECK_THROWS_WITH(make_basis_function(spec), Catch::Contains("name protection_softmin takes neighbours.kind all"));
}

TEST_CASE("the allocation counter sees heap allocations", "[basis][allocation]") {
  if (!allocation_counter_linked()) {
    WARN("allocation counting is off in this build (sanitizer)");
    return;
  }
  const AllocationCounter counter;
  Eigen::VectorXd buffer(1000);
  buffer.setOnes();
  auto boxed = std::make_unique<double>(buffer.sum());
  CHECK(counter.calls() >= 2);
}

TEST_CASE("basis evaluation does not allocate", "[basis][allocation]") {
  if (!allocation_counter_linked()) {
    WARN("allocation counting is off in this build (sanitizer)");
    return;
  }
  const std::string name = GENERATE(from_range(basis_function_names()));
  const NeighbourKind kind = GENERATE(NeighbourKind::within_radius, NeighbourKind::assigned,
                                      NeighbourKind::nearest);
  Rng rng(9);
  const Configuration c = random_configuration(rng);
  const CostContext context = c.context();
  BasisSpec spec = spec_named(name, name == "protection_softmin" ? NeighbourKind::all : kind);
  const auto f = make_basis_function(spec);
  // The first prepare sizes the per-plan sets; later ones, and every evaluation, do not allocate.
  f->prepare(c.agents, context);
  Eigen::Matrix2Xd moved = c.agents;
  moved.array() += 0.01;
  Eigen::Matrix2Xd grad(2, c.agents.cols());
  Eigen::Matrix2Xd robots(2, c.agents.cols() + 1);
  robots.setZero();
  const AllocationCounter counter;
  f->prepare(moved, context);
  double sum = f->value(c.agents, context);
  sum += f->value_and_gradient(c.agents, context, grad);
  // A block of a larger matrix binds to the Ref arguments without a copy.
  sum += f->value(robots.rightCols(c.agents.cols()), context);
  const std::size_t allocations = counter.calls();
  CHECK(allocations == 0);
  CHECK(std::isfinite(sum));
}

TEST_CASE("protection_softmin: hand values and the limit T -> 0 of c1", "[basis][softmin]") {
  // Two agents: one exactly between threat and payload (los -1 up to eps), one behind the
  // payload (los +1): softmin = -T log(e^{1/T} + e^{-1/T}) = -1 - T log(1 + e^{-2/T}).
  const std::vector<Vec2> threats{Vec2(1.0, 0.0)};
  const CostContext context{Vec2(0.0, 0.0), &threats, nullptr};
  Eigen::Matrix2Xd agents(2, 2);
  agents << 0.5, -0.5,
            0.0, 0.0;
  for (double t : {0.05, 0.5, 2.0}) {
    BasisSpec spec = spec_named("protection_softmin", NeighbourKind::all);
    spec.temperature = t;
    const auto f = make_basis_function(spec);
    CHECK(f->value(agents, context) == Approx(-1.0 - t * std::log1p(std::exp(-2.0 / t))).margin(1e-5));
  }
  // No agents: +1 per threat, as c1 counts an uncovered threat.
  const auto f = make_basis_function(spec_named("protection_softmin", NeighbourKind::all));
  CHECK(f->value(Eigen::Matrix2Xd(2, 0), context) == 1.0);

  // min_j l_j - T log M <= softmin_T(l) <= min_j l_j per threat, so with the same smoothed
  // cosine c1 - T log(M) T_count <= f <= c1, and f -> c1 as T -> 0.
  TrueCostConfig smoothed;
  smoothed.los_epsilon_m = kDefaultLosEpsilonM;
  Rng rng(derive_seed(4242, {"costs", "softmin-limit"}));
  double largest_gap_small_t = 0.0;
  for (int trial = 0; trial < 200; ++trial) {
    const Configuration c = random_configuration(rng);
    const CostContext ctx = c.context();
    const double c1 = evaluate_true_costs(c.agents, ctx, smoothed).at("protection_raw");
    const double m = static_cast<double>(c.agents.cols());
    const double count = static_cast<double>(c.threats.size());
    for (double t : {1.0, 0.1, 0.01, 1e-4}) {
      BasisSpec spec = spec_named("protection_softmin", NeighbourKind::all);
      spec.temperature = t;
      const double value = make_basis_function(spec)->value(c.agents, ctx);
      INFO("trial " << trial << " T " << t);
      CHECK(value <= c1 + 1e-12);
      CHECK(value >= c1 - t * std::log(m) * count - 1e-12);
      if (t == 1e-4) largest_gap_small_t = std::max(largest_gap_small_t, c1 - value);
    }
  }
  CHECK(largest_gap_small_t <= 1e-4 * std::log(5.0) * 4 + 1e-12);
}

TEST_CASE("per-plan neighbour sets: assigned protection on a hand-made case", "[basis][neighbours]") {
  // Threats at 0, 120 and 240 degrees, 1 m from the payload; four agents 0.3 m from it at 10,
  // 100, 200 and 300 degrees. The agent nearest in angle covers each threat best: 0 -> 10,
  // 120 -> 100, 240 -> 200 (40 degrees off, against 60 for the agent at 300), which is left
  // without a threat.
  const auto at = [](double degrees, double radius) {
    const double a = degrees * std::numbers::pi / 180.0;
    return Vec2(radius * std::cos(a), radius * std::sin(a));
  };
  const std::vector<Vec2> threats{at(0, 1), at(120, 1), at(240, 1)};
  const CostContext context{Vec2(0.0, 0.0), &threats, nullptr};
  Eigen::Matrix2Xd agents(2, 4);
  agents.col(0) = at(10, 0.3);
  agents.col(1) = at(100, 0.3);
  agents.col(2) = at(200, 0.3);
  agents.col(3) = at(300, 0.3);
  const auto los = [&](int agent, int threat) {
    const Vec2 x = agents.col(agent);
    return line_of_sight(threats[static_cast<size_t>(threat)] - x, context.payload - x,
                         kDefaultLosEpsilonM);
  };
  const auto f = make_basis_function(spec_named("protection", NeighbourKind::assigned));
  CHECK_THROWS_AS(f->value(agents, context), std::logic_error);  // not prepared yet
  f->prepare(agents, context);
  CHECK(f->value(agents, context) == Approx(los(0, 0) + los(1, 1) + los(2, 2)).epsilon(1e-14));
  // The sets stay fixed until the next prepare: moving agent 3 onto threat 0's line changes
  // nothing. Preparing again would hand threat 0 to it, but that lowers the assignment's cost
  // sum_j (1 + los) by only 0.031 (agent 0 is 10 degrees off the line): the default hysteresis
  // of 0.05 keeps the sets, a hysteresis of 0 takes the new ones.
  Eigen::Matrix2Xd moved = agents;
  moved.col(3) = at(0, 0.3);
  const double kept = los(0, 0) + los(1, 1) + los(2, 2);
  CHECK(f->value(moved, context) == Approx(kept).epsilon(1e-14));
  f->prepare(moved, context);
  CHECK(f->value(moved, context) == Approx(kept).epsilon(1e-14));
  BasisSpec eager = spec_named("protection", NeighbourKind::assigned);
  eager.neighbours.hysteresis = 0.0;
  const auto f0 = make_basis_function(eager);
  f0->prepare(agents, context);
  f0->prepare(moved, context);
  agents = moved;  // los() now reads the moved positions
  CHECK(f0->value(moved, context) == Approx(los(3, 0) + los(1, 1) + los(2, 2)).epsilon(1e-14));
  // The evaluation must match the prepared sizes.
  CHECK_THROWS_WITH(f->value(moved.leftCols(3), context), Catch::Contains("prepared for 4 agents"));

  // nearest with k = 1: each agent's closest threat by distance, so threats may repeat.
  const auto g = make_basis_function(spec_named("protection", NeighbourKind::nearest));
  g->prepare(moved, context);
  CHECK(g->value(moved, context) ==
        Approx(los(0, 0) + los(1, 1) + los(2, 2) + los(3, 0)).epsilon(1e-14));
}

TEST_CASE("per-plan neighbour sets of obstacles and other agents", "[basis][neighbours]") {
  const double zeta = kDefaultZetaPerM2;
  const std::vector<Vec2> obstacles{Vec2(1.0, 0.0), Vec2(-1.0, 0.0), Vec2(0.0, 2.0)};
  const CostContext context{Vec2(0.0, 0.0), nullptr, &obstacles};
  Eigen::Matrix2Xd agents(2, 2);
  agents << 0.8, -0.5,
            0.0, 0.0;
  const auto gauss = [&](const Vec2& a, const Vec2& b) { return std::exp(-zeta * (a - b).squaredNorm()); };
  // assigned, 3 obstacles to 2 agents (capacity ceil(3/2) = 2): minimal total distance is
  // agent 0 -> obstacle 0 (0.2), agent 1 -> obstacle 1 (0.5), and obstacle 2 to agent 1
  // (|(-0.5, -2)| = 2.06 against 2.15 for agent 0).
  const auto f = make_basis_function(spec_named("obstacle", NeighbourKind::assigned));
  f->prepare(agents, context);
  CHECK(f->value(agents, context) ==
        Approx(gauss(agents.col(0), obstacles[0]) + gauss(agents.col(1), obstacles[1]) +
               gauss(agents.col(1), obstacles[2])));
  // Agent avoidance: with one agent there is no pair; with two, each has the other.
  const auto a = make_basis_function(spec_named("agent_avoidance", NeighbourKind::assigned));
  a->prepare(agents.leftCols(1), context);
  CHECK(a->value(agents.leftCols(1), context) == 0.0);
  a->prepare(agents, context);
  const auto all = make_basis_function(spec_named("agent_avoidance", NeighbourKind::all));
  CHECK(a->value(agents, context) == Approx(all->value(agents, context)));
  // nearest k = 5 with one other agent: the one there is.
  BasisSpec k5 = spec_named("agent_avoidance", NeighbourKind::nearest);
  k5.neighbours.nearest_count = 5;
  const auto n = make_basis_function(k5);
  n->prepare(agents, context);
  CHECK(n->value(agents, context) == Approx(all->value(agents, context)));
}
