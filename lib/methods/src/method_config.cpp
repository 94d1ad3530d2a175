#include "formbench/methods/method_config.hpp"

#include <cmath>

#include "formbench/core/atomic_file.hpp"
#include "formbench/core/input_error.hpp"
#include "formbench/core/yaml_reader.hpp"
#include "formbench/methods/method_parameters.hpp"

namespace formbench {

UndirectedGraph affine_graph(AffineGraphKind kind) {
  switch (kind) {
    case AffineGraphKind::kComplete: return UndirectedGraph::complete(5);
    case AffineGraphKind::kWheel: return UndirectedGraph::box_wheel();
    case AffineGraphKind::kSpokesDiagonals: {
      UndirectedGraph g(5);  // L=0, FL=1, FR=2, RR=3, RL=4
      for (int i = 1; i <= 4; ++i) g.add_edge(0, i);
      g.add_edge(1, 3);
      g.add_edge(2, 4);
      return g;
    }
  }
  return UndirectedGraph::complete(5);
}

const std::vector<std::string>& known_method_kinds() {
  static const std::vector<std::string> kinds = {"fp-aw", "fp", "fs", "af"};
  return kinds;
}

namespace {

/// Run a struct's validate(), turning its std::invalid_argument into a located InputError.
template <typename Config>
void validate_at(const Config& c, const YamlReader& r) {
  try {
    c.validate();
  } catch (const std::invalid_argument& e) {
    r.fail_section(e.what());
  }
}

std::array<double, 2> range(YamlReader& r, const std::string& key, std::array<double, 2> fallback) {
  const auto v = r.numbers(key, 2, std::vector<double>{fallback[0], fallback[1]});
  if (v[0] > v[1]) r.fail(key, "needs low <= high");
  return {v[0], v[1]};
}

IpoptOptions read_ipopt_options(YamlReader& r) {
  IpoptOptions options = default_ipopt_options();
  YAML::Node n = r.raw("ipopt");
  if (!n.IsDefined() || n.IsNull()) return options;
  if (!n.IsMap()) r.fail("ipopt", "expected a map of Ipopt options");
  for (const auto& kv : n) {
    const std::string key = kv.first.as<std::string>();
    if (!kv.second.IsScalar()) r.fail("ipopt", "option '" + key + "' must be a scalar");
    const std::string s = kv.second.Scalar();
    char* end = nullptr;
    const long long i = std::strtoll(s.c_str(), &end, 10);
    if (!s.empty() && *end == '\0') {
      if (key == "tol" || key.find("tol") != std::string::npos || key.find("bound") != std::string::npos)
        options[key] = static_cast<double>(i);  // Ipopt's numeric options reject integer setters
      else
        options[key] = static_cast<int>(i);
      continue;
    }
    const double d = std::strtod(s.c_str(), &end);
    if (!s.empty() && *end == '\0') {
      if (!std::isfinite(d)) r.fail("ipopt", "option '" + key + "' must be finite");
      options[key] = d;
      continue;
    }
    options[key] = s;
  }
  return options;
}

std::vector<BasisSpec> read_basis(YamlReader& planner) {
  std::vector<BasisSpec> out;
  std::vector<YamlReader> items = planner.children("basis");
  if (items.empty()) planner.fail("basis", "needs at least one basis function");
  for (YamlReader& b : items) {
    BasisSpec spec;
    spec.name = b.choice("name", basis_function_names());
    spec.zeta_per_m2 = b.number("zeta_per_m2", spec.zeta_per_m2);
    spec.los_epsilon_m = b.number("los_epsilon_m", spec.los_epsilon_m);
    YamlReader nb = b.child("neighbours", true);
    spec.neighbours.kind = neighbour_kind_from_string(
        nb.choice("kind", {"all", "within_radius"}, to_string(spec.neighbours.kind)));
    spec.neighbours.radius_m = nb.number("radius_m", spec.neighbours.radius_m);
    spec.neighbours.cutoff_width_m = nb.number("cutoff_width_m", spec.neighbours.cutoff_width_m);
    nb.finish();
    validate_at(spec, b);
    b.finish();
    out.push_back(spec);
  }
  return out;
}

std::optional<std::vector<double>> read_weights(YamlReader& r, const std::string& key,
                                                std::size_t n, const std::string& default_text) {
  if (!r.has(key)) {
    r.string(key, default_text);
    return std::nullopt;
  }
  YAML::Node node = r.raw(key);
  if (node.IsScalar() && node.Scalar() == default_text) return std::nullopt;
  std::vector<double> w = r.numbers(key, n);
  double sum = 0;
  for (double x : w) {
    if (x <= 0) r.fail(key, "weights must be > 0");
    sum += x;
  }
  if (std::fabs(sum - 1.0) > 1e-9) r.fail(key, "weights must sum to 1");
  return w;
}

void read_planner(YamlReader& root, MethodParameters& p) {
  YamlReader planner = root.child("planner");
  p.basis = read_basis(planner);
  YamlReader adam = planner.child("adam", true);
  AdamConfig& a = p.planner.adam;
  a.learning_rate = adam.number("learning_rate", a.learning_rate);
  a.beta1 = adam.number("beta1", a.beta1);
  a.beta2 = adam.number("beta2", a.beta2);
  a.epsilon = adam.number("epsilon", a.epsilon);
  a.iterations = static_cast<int>(adam.integer("iterations", 1, 100000, a.iterations));
  a.warm_start_from_previous_plan =
      adam.choice("warm_start", {"previous_plan", "current_positions"},
                  a.warm_start_from_previous_plan ? "previous_plan" : "current_positions") ==
      "previous_plan";
  validate_at(a, adam);
  adam.finish();
  p.planner.arena_margin_m = planner.number("arena_margin_m", p.planner.arena_margin_m);
  p.replan_every_steps = static_cast<int>(planner.integer("replan_every_steps", 1, 100000, 1));
  validate_at(p.planner, planner);
  planner.finish();
}

void read_controller(YamlReader& root, MethodParameters& p) {
  YamlReader c = root.child("controller", true);
  p.controller.gain_per_s = c.number("gain_per_s", p.controller.gain_per_s);
  p.controller.speed_limit_m_s = c.number("speed_limit_m_s", p.controller.speed_limit_m_s);
  p.controller.agent_agent_edges = c.boolean("agent_agent_edges", p.controller.agent_agent_edges);
  validate_at(p.controller, c);
  c.finish();
}

void read_box(YamlReader& root, MethodParameters& p) {
  YamlReader b = root.child("box", true);
  p.box.half_length_m = b.number("half_length_m", p.box.half_length_m);
  p.box.half_width_m = b.number("half_width_m", p.box.half_width_m);
  p.box.orientation = box_orientation_from_string(
      b.choice("orientation", {"world_fixed", "leader_heading"}, to_string(p.box.orientation)));
  p.box.heading_min_speed_m_s = b.number("heading_min_speed_m_s", p.box.heading_min_speed_m_s);
  p.box.heading_time_constant_s = b.number("heading_time_constant_s", p.box.heading_time_constant_s);
  validate_at(p.box, b);
  b.finish();
}

void read_certificate(YamlReader& root, MethodParameters& p, bool default_enabled) {
  YamlReader c = root.child("barrier_certificate", true);
  p.certificate_enabled = c.boolean("enabled", default_enabled);
  BarrierCertificateConfig& bc = p.certificate;
  bc.barrier_gain = c.number("barrier_gain", bc.barrier_gain);
  bc.safety_radius_m = c.number("safety_radius_m", bc.safety_radius_m);
  bc.magnitude_limit_m_s = c.number("magnitude_limit_m_s", bc.magnitude_limit_m_s);
  bc.boundary_gain_factor = c.number("boundary_gain_factor", bc.boundary_gain_factor);
  bc.boundary = c.boolean("boundary", bc.boundary);
  p.certificate_obstacle_rows = c.boolean("obstacle_rows", true);
  bc.obstacle_safety_radius_m = c.number("obstacle_safety_radius_m", bc.obstacle_safety_radius_m);
  bc.obstacle_gain = c.number("obstacle_gain", bc.obstacle_gain);
  bc.on_infeasible = infeasible_certificate_policy_from_string(
      c.choice("on_infeasible", {"stop", "pass_nominal"}, to_string(bc.on_infeasible)));
  bc.warm_start = c.boolean("warm_start", bc.warm_start);
  p.certificate_fail_on_infeasible = c.boolean("fail_on_infeasible", false);
  validate_at(bc, c);
  c.finish();
}

void read_faults(YamlReader& root, MethodParameters& p) {
  YamlReader f = root.child("fault_injection", true);
  p.faults.nan_basis_at_step = static_cast<int>(f.integer("nan_basis_at_step", -1, 1 << 30, -1));
  p.faults.throw_at_step = static_cast<int>(f.integer("throw_at_step", -1, 1 << 30, -1));
  p.faults.infeasible_certificate_at_step =
      static_cast<int>(f.integer("infeasible_certificate_at_step", -1, 1 << 30, -1));
  f.finish();
}

}  // namespace

MethodConfig parse_method_config(const YAML::Node& root, const std::string& file,
                                 std::shared_ptr<const std::set<std::string>> overridden) {
  YamlReader r(root, file, "", std::move(overridden));
  MethodConfig m;
  m.source_file = file;
  m.name = r.string("name");
  if (!is_safe_file_component(m.name) || m.name.find("__") != std::string::npos)
    r.fail("name", "must be a plain name usable in file names (no '/', '..' or '__'), got '" + m.name + "'");
  m.kind = r.choice("kind", known_method_kinds());
  auto p = std::make_shared<MethodParameters>();
  r.string("description", std::string());
  if (m.kind == "fp-aw" || m.kind == "fp") {
    read_planner(r, *p);
    const std::size_t n = p->basis.size();
    if (m.kind == "fp-aw") {
      m.observes_true_cost = true;
      YamlReader aw = r.child("adaptive_weights", true);
      AdaptiveWeightsConfig& a = p->adaptive;
      a.fit.fit = *fit_mode_from_string(aw.choice("fit", {"simplex", "scaled", "affine"}, to_string(a.fit.fit)));
      a.fit.solver = *weights_solver_from_string(
          aw.choice("weights_solver", {"ipopt", "exact"}, to_string(a.fit.solver)));
      a.fit.weight_lower_bound = aw.number("weight_lower_bound", a.fit.weight_lower_bound);
      a.fit.min_scale = aw.number("min_scale", a.fit.min_scale);
      a.fit.regularization = aw.number("regularization", a.fit.regularization);
      a.fit.ipopt = read_ipopt_options(aw);
      a.tau_c = aw.number("tau_c", a.tau_c);
      a.tau_x_m = aw.number("tau_x_m", a.tau_x_m);
      a.tau_e = aw.number("tau_e", a.tau_e);
      a.forgetting = aw.number("forgetting", a.forgetting);
      a.forgetting_range = range(aw, "forgetting_range", a.forgetting_range);
      a.tau_x_range_m = range(aw, "tau_x_range_m", a.tau_x_range_m);
      a.fail_on_solver_failure = aw.boolean("fail_on_solver_failure", a.fail_on_solver_failure);
      p->initial_weights = read_weights(aw, "initial_weights", n, "uniform");
      validate_at(a, aw);
      try {
        a.fit.validate_for(static_cast<int>(n));
      } catch (const std::invalid_argument& e) {
        aw.fail_section(e.what());
      }
      aw.finish();
    } else {
      YamlReader sw = r.child("static_weights", true);
      p->static_weights = read_weights(sw, "weights", n, "uniform_simplex");
      sw.finish();
    }
    read_controller(r, *p);
    read_certificate(r, *p, false);
  } else {
    read_box(r, *p);
    if (m.kind == "fs") {
      read_controller(r, *p);
    } else {
      YamlReader a = r.child("affine", true);
      AffineFormationConfig& c = p->affine;
      c.follower_gain_per_s = a.number("follower_gain_per_s", c.follower_gain_per_s);
      c.leader_gain_per_s = a.number("leader_gain_per_s", c.leader_gain_per_s);
      c.speed_limit_m_s = a.number("speed_limit_m_s", c.speed_limit_m_s);
      c.leader_frame = affine_leader_frame_from_string(
          a.choice("leader_frame", {"world_fixed", "leader_heading"}, to_string(c.leader_frame)));
      const std::string graph = a.choice("graph", {"complete", "spokes_diagonals", "wheel"}, "complete");
      p->affine_graph = graph == "complete"           ? AffineGraphKind::kComplete
                        : graph == "spokes_diagonals" ? AffineGraphKind::kSpokesDiagonals
                                                      : AffineGraphKind::kWheel;
      validate_at(c, a);
      // An invalid stress design is a config error now, not a silent bad controller later.
      try {
        AffineFormationController probe(box_nominal_configuration(p->box),
                                        affine_graph(p->affine_graph), c);
      } catch (const std::invalid_argument& e) {
        a.fail("graph", std::string("invalid affine formation design: ") + e.what());
      }
      a.finish();
    }
    read_certificate(r, *p, true);
  }
  read_faults(r, *p);
  r.finish();
  m.resolved = r.resolved();
  m.parameters = p;
  return m;
}

MethodConfig load_method_config(const std::string& file,
                                const std::vector<std::pair<std::string, std::string>>& overrides) {
  YAML::Node root = load_yaml_file(file);
  auto overridden = std::make_shared<std::set<std::string>>();
  for (const auto& [k, v] : overrides) overridden->insert(apply_yaml_override(root, k, v));
  return parse_method_config(root, file, overridden);
}

}  // namespace formbench
