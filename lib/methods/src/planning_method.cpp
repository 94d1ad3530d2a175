#include "planning_method.hpp"

#include <cmath>
#include <stdexcept>

#include "builtin_method_kinds.hpp"
#include "formbench/core/fields.hpp"
#include "formbench/core/printf_text.hpp"

namespace formbench {
namespace {
/// Theorem 1: weights cannot change the planner's minimiser where A = [grad f_i] is singular.
/// sigma_min below this (relative to the largest singular value) counts as rank-deficient.
constexpr double kRankDeficientRelative = 1e-6;

std::vector<double> as_vector(const Eigen::VectorXd& v) { return {v.data(), v.data() + v.size()}; }

/// Uniform on the probability simplex: normalised i.i.d. exponentials (Dirichlet(1, ..., 1)).
Eigen::VectorXd uniform_simplex(int n, Rng& rng) {
  Eigen::VectorXd w(n);
  for (int i = 0; i < n; ++i) {
    double u = rng.uniform01();
    while (u <= 0.0) u = rng.uniform01();
    w[i] = -std::log(u);
  }
  return w / w.sum();
}

struct PlanningSummary final : MethodSummary {
  std::vector<double> weights_final;
  std::vector<std::string> basis;
  long plans = 0, rank_deficient_plans = 0;
  double mean_sigma_min = 0.0;
  double adam_iterations_mean = 0.0;  ///< Adam steps per plan
  int adam_iterations_p95 = 0, adam_iterations_max = 0;
  std::string observed_true_cost;  ///< "" for FP
  AdaptiveWeightsStats adaptive;
  double forgetting_final = 0.0, tau_x_final_m = 0.0;
  std::optional<CertificateSummary> certificate;

  nlohmann::json to_json() const override {
    nlohmann::json j;
    j["weights_final"] = weights_final;
    j["basis"] = basis;
    j["plans"] = plans;
    j["theorem1"] = {{"rank_deficient_plans", rank_deficient_plans}, {"mean_sigma_min", mean_sigma_min}};
    j["adam_iterations"] = {{"mean", adam_iterations_mean}, {"p95", adam_iterations_p95}, {"max", adam_iterations_max}};
    if (!observed_true_cost.empty()) {
      const AdaptiveWeightsStats& s = adaptive;
      j["observed_true_cost"] = observed_true_cost;
      j["adaptive"] = {{"steps", s.steps},
                       {"gate_open", s.gate_open},
                       {"gate_open_fraction", s.steps ? static_cast<double>(s.gate_open) / s.steps : 0.0},
                       {"fits_ok", s.fits_ok},
                       {"fits_failed", s.fits_failed},
                       {"adopted", s.adopted},
                       {"redraws", s.redraws},
                       {"last_status", s.last_status},
                       {"last_solver_message", s.last_solver_message},
                       {"last_mean_residual", s.last_residual},
                       {"last_scale", s.last_scale},
                       {"last_intercept", s.last_intercept},
                       {"forgetting_final", forgetting_final},
                       {"tau_x_final_m", tau_x_final_m}};
    }
    if (certificate) j["certificate"] = certificate->to_json();
    return j;
  }
  std::string brief() const override {
    std::string text = std::to_string(plans) + " plans";
    text += printf_text(" (Adam steps per plan: mean %.1f, p95 %d)", adam_iterations_mean, adam_iterations_p95);
    if (!observed_true_cost.empty())
      text += ", weights adopted " + std::to_string(adaptive.adopted) + " times observing " + observed_true_cost;
    return text;
  }
};

/// A weight list given in `section` at `key`: one positive weight per basis function, summing
/// to 1 (a list the field list read; nullopt is the kind's default).
void check_weights(const YamlReader& section, const std::string& key, const std::optional<std::vector<double>>& w,
                   std::size_t n) {
  if (!w) return;
  if (w->size() != n)
    section.fail(key, "expected " + std::to_string(n) + " numbers, got " + std::to_string(w->size()));
  double sum = 0;
  for (double x : *w) {
    if (x <= 0) section.fail(key, "weights must be > 0");
    sum += x;
  }
  if (std::fabs(sum - 1.0) > 1e-9) section.fail(key, "weights must sum to 1");
}

/// Both planning kinds: the field list of PlanningParameters, then the checks that need the
/// basis count, located in the weights' section.
std::shared_ptr<MethodParameters> parse_planning(YamlReader& r, bool adaptive) {
  PlanningParameters initial;
  initial.adaptive_kind = adaptive;
  std::shared_ptr<PlanningParameters> p = read_method_parameters(r, std::move(initial));
  const std::size_t n = p->planner.basis.size();
  if (adaptive) {
    const YamlReader aw = r.child("adaptive_weights", true);
    check_weights(aw, "initial_weights", p->initial_weights, n);
    if (n > static_cast<std::size_t>(kMaxWeightBasis))
      r.child("planner").fail("basis", "fp-aw's weight fit takes at most " + std::to_string(kMaxWeightBasis) +
                                           " basis functions, got " + std::to_string(n));
    check_at(aw, [&] { p->adaptive.fit.validate_for(static_cast<int>(n)); });
  } else {
    check_weights(r.child("static_weights", true), "weights", p->static_weights, n);
  }
  return p;
}

std::unique_ptr<FormationMethod> make_fp_aw(const MethodParameters& parameters, const MethodContext& c) {
  const auto& p = dynamic_cast<const PlanningParameters&>(parameters);
  if (c.observed_true_cost.empty()) throw std::invalid_argument("an fp-aw method needs the true cost it observes");
  const int n = static_cast<int>(p.planner.basis.size());
  Eigen::VectorXd w = p.initial_weights ? Eigen::Map<const Eigen::VectorXd>(p.initial_weights->data(), n).eval()
                                        : Eigen::VectorXd::Constant(n, 1.0 / n);
  return std::make_unique<PlanningMethod>(p, c.scene, c.settings, &true_cost(c.observed_true_cost), w,
                                          Rng(c.rng.next_u64()));
}

std::unique_ptr<FormationMethod> make_fp(const MethodParameters& parameters, const MethodContext& c) {
  const auto& p = dynamic_cast<const PlanningParameters&>(parameters);
  const int n = static_cast<int>(p.planner.basis.size());
  Eigen::VectorXd w = p.static_weights ? Eigen::Map<const Eigen::VectorXd>(p.static_weights->data(), n).eval()
                                       : uniform_simplex(n, c.rng);
  return std::make_unique<PlanningMethod>(p, c.scene, c.settings, nullptr, w, Rng(c.rng.next_u64()));
}

}  // namespace

void PlannerSettings::validate() const {
  if (basis.empty()) throw FieldError("basis", "needs at least one basis function");
  check_fields(*this);
}

namespace {
MethodBench planning_bench() {
  MethodBench bench;
  bench.certificate = [](const MethodParameters& p) -> const CertificateSettings* {
    return &dynamic_cast<const PlanningParameters&>(p).certificate;
  };
  bench.planning = [](const MethodParameters& p) -> const PlanningParameters* {
    return &dynamic_cast<const PlanningParameters&>(p);
  };
  return bench;
}
}  // namespace

MethodKind fp_aw_method_kind() {
  MethodKind kind{"fp-aw", "formation planning with adaptive weights (Algorithm 1), Lyapunov controller", true,
                  [](YamlReader& r) { return parse_planning(r, true); }, &make_fp_aw,
                  &write_method_parameters<PlanningParameters>, planning_bench()};
  const ConfigOverrides exact{{"adaptive_weights.weights_solver", "exact"}};
  MethodBenchCase exact_case{"FP-AW (exact)", "fp-aw.yaml", exact};
  exact_case.times_planner = true;
  MethodBenchCase ipopt_case{"FP-AW (ipopt)", "fp-aw.yaml", {{"adaptive_weights.weights_solver", "ipopt"}}};
  ipopt_case.allocates_by_design = true;  // Ipopt allocates by design; exact is the default solver
  kind.bench.cases = {exact_case, ipopt_case};
  // issue 15: the large team (docs/performance.md)
  kind.bench.scaling = {{"FP-AW", "fp-aw.yaml", exact, {}, 1000.0}};
  return kind;
}

MethodKind fp_method_kind() {
  MethodKind kind{"fp", "formation planning with static random weights, Lyapunov controller", false,
                  [](YamlReader& r) { return parse_planning(r, false); }, &make_fp,
                  &write_method_parameters<PlanningParameters>, planning_bench()};
  kind.bench.cases = {{"FP", "fp.yaml", {}}};
  kind.bench.scaling = {{"FP", "fp.yaml", {}, {}, 0.0}};
  return kind;
}

PlanningMethod::PlanningMethod(const PlanningParameters& params, const Scene& scene,
                               const TrialSettings& settings, const TrueCostDefinition* observed,
                               Eigen::VectorXd weights, Rng rng)
    : params_(params),
      scene_(scene),
      settings_(settings),
      observed_(observed),
      planner_(params.planner.planner, BasisSet(params.planner.basis), scene.arena, scene.num_agents()),
      controller_(scene.num_agents(), params.controller),
      certificate_(params.certificate, params.faults, scene),
      static_weights_(weights),
      rng_(rng) {
  const int m = scene.num_agents();
  const int n = static_cast<int>(params.planner.basis.size());
  if (observed_) adaptive_.emplace(weights, params.adaptive);
  agents_.resize(2, m);
  look_agents_.resize(2, m);
  u_.resize(2, m);
  plan_.resize(2, m);
  basis_now_.resize(n);
  svd_ = Eigen::JacobiSVD<Eigen::MatrixXd>(2 * m, n);
  weights_ = weights;
  basis_at_plan_ = Eigen::VectorXd::Constant(n, NAN);
  adam_iteration_counts_.assign(static_cast<std::size_t>(params.planner.planner.adam.iterations) + 1, 0);
  if (params.planner.convergence_probe_iterations > 0) {
    FormationPlannerConfig reference = params.planner.planner;
    reference.adam.iterations = params.planner.convergence_probe_iterations;
    reference.adam.tolerance_m = 0.0;
    probe_.emplace(reference, BasisSet(params.planner.basis), scene.arena, m);
  }
}

void PlanningMethod::step(const MethodStepInput& in, Eigen::Matrix2Xd& si) {
  const int m = scene_.num_agents();
  const CostContext& ctx = *in.context;
  if (in.step == params_.faults.throw_at_step)
    throw std::runtime_error("fault injection: exception thrown at step " + std::to_string(in.step));
  // Observations and plans use the agents' centres (where the true cost is scored); the
  // controller drives their look-ahead points to the plan.
  agents_ = in.poses->block(0, 1, 2, m);
  look_agents_ = in.lookahead->block(0, 1, 2, m);
  const Vec2 leader = in.poses->col(0).head<2>();

  if (in.step % params_.planner.replan_every_steps == 0) {
    PhaseTimer timer(in.profile, &StepProfile::planner_s);
    planner_.prepare(agents_, ctx);  // per-plan neighbour sets, so f(x_t) and the plan share them
    planner_.basis().values(agents_, ctx, basis_now_);
    if (in.step == params_.faults.nan_basis_at_step) basis_now_[0] = NAN;
    for (int k = 0; k < basis_now_.size(); ++k)
      if (!std::isfinite(basis_now_[k]))
        throw std::runtime_error("basis function '" + planner_.basis().specs()[k].name +
                                 "' returned a non-finite value at step " + std::to_string(in.step));
    double observed_now = NAN;
    if (adaptive_) {
      observed_now = evaluate_true_cost(*observed_, agents_, ctx, settings_.true_costs);
      adaptive_->observe(observed_now, basis_now_, agents_);  // Algorithm 1, lines 1-7
    }
    const Eigen::VectorXd& w = adaptive_ ? adaptive_->weights() : static_weights_;
    const double surrogate_now = w.dot(basis_now_);
    if (probe_) {  // the reference plan from the same start, before planner_ moves on
      probe_->start_like(planner_);
      probe_->plan(agents_, ctx, w);
    }
    const FormationPlan& plan = planner_.plan(agents_, ctx, w);  // line 9
    if (probe_) {  // the reference's result lives in probe_ until its next call
      probe_distance_m_ = (plan.positions - probe_->previous_plan()).colwise().norm().maxCoeff();
      probe_surrogate_gap_ = plan.surrogate - probe_->last_plan().surrogate;
    }
    plan_ = plan.positions;
    adam_iterations_ = plan.iterations;
    ++adam_iteration_counts_[static_cast<std::size_t>(plan.iterations)];
    if (adaptive_) {  // lines 10-19
      const double observed_next = adaptive_->validates_at_plan()
                                       ? evaluate_true_cost(*observed_, plan_, ctx, settings_.true_costs)
                                       : NAN;  // next_state: c*_{t+1} is the next observe()'s
      adaptive_->validate(surrogate_now, observed_next, plan.surrogate, rng_);
    }
    // Theorem 1 diagnostic at the plan, from A as the planner evaluated it there.
    basis_now_ = plan.basis_values;
    const Eigen::MatrixXd& gradients = plan.basis_gradients;
    const double sigma = smallest_singular_value(gradients, svd_);
    // With 2M < N gradients (1 or 2 agents and 5 bases) there is no SVD: sigma_min is 0.
    const bool decomposed = gradients.rows() >= gradients.cols();
    const double largest = decomposed && svd_.singularValues().size() ? svd_.singularValues()[0] : 0.0;
    if (!(sigma > kRankDeficientRelative * std::max(largest, 1e-300))) ++rank_deficient_steps_;
    sigma_min_sum_ += sigma;
    ++plans_;
    sigma_min_ = sigma;
    surrogate_ = plan.surrogate;
    weights_ = w;
    basis_at_plan_ = basis_now_;  // f(plan), from values_and_gradients above
    observed_value_ = observed_now;
  }
  {
    PhaseTimer timer(in.profile, &StepProfile::controller_s);
    controller_.compute(look_agents_, plan_, leader, leader, in.leader_velocity, u_);
  }
  si.block(0, 1, 2, m) = u_;
  PhaseTimer timer(in.profile, &StepProfile::certificate_s);
  certificate_.apply(in.step, *in.lookahead, si);
}

std::vector<std::string> PlanningMethod::trace_columns() const {
  std::vector<std::string> names;
  for (int k = 0; k < weights_.size(); ++k) names.push_back("w" + std::to_string(k));
  for (int k = 0; k < basis_at_plan_.size(); ++k) names.push_back("f" + std::to_string(k));
  for (const char* name : {"surrogate", "observed_true_cost", "sigma_min", "adam_iterations"})
    names.emplace_back(name);
  if (probe_) {
    names.emplace_back("probe_distance_m");
    names.emplace_back("probe_surrogate_gap");
  }
  return names;
}

void PlanningMethod::trace_values(std::span<double> out) const {
  std::size_t i = 0;
  for (int k = 0; k < weights_.size(); ++k) out[i++] = weights_[k];
  for (int k = 0; k < basis_at_plan_.size(); ++k) out[i++] = basis_at_plan_[k];
  out[i++] = surrogate_;
  out[i++] = observed_value_;
  out[i++] = sigma_min_;
  out[i++] = adam_iterations_;
  if (probe_) {
    out[i++] = probe_distance_m_;
    out[i++] = probe_surrogate_gap_;
  }
}

std::unique_ptr<MethodSummary> PlanningMethod::summary() const {
  auto s = std::make_unique<PlanningSummary>();
  s->weights_final = as_vector(weights_);
  s->basis = planner_.basis().names();
  s->plans = plans_;
  s->rank_deficient_plans = rank_deficient_steps_;
  s->mean_sigma_min = plans_ ? sigma_min_sum_ / plans_ : 0.0;
  // Mean and nearest-rank 95th percentile from the per-count tallies.
  long seen = 0, total = 0;
  const long rank95 = (95 * plans_ + 99) / 100;
  for (std::size_t k = 0; k < adam_iteration_counts_.size(); ++k) {
    const long count = adam_iteration_counts_[k];
    if (count == 0) continue;
    total += count * static_cast<long>(k);
    if (seen < rank95 && seen + count >= rank95) s->adam_iterations_p95 = static_cast<int>(k);
    seen += count;
    s->adam_iterations_max = static_cast<int>(k);
  }
  s->adam_iterations_mean = plans_ ? static_cast<double>(total) / plans_ : 0.0;
  if (adaptive_) {
    s->observed_true_cost = observed_->name;
    s->adaptive = adaptive_->stats();
    s->forgetting_final = adaptive_->forgetting();
    s->tau_x_final_m = adaptive_->tau_x_m();
  }
  s->certificate = certificate_.summary();
  return s;
}

}  // namespace formbench
