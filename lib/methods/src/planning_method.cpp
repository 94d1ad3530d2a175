#include "planning_method.hpp"

#include <cmath>
#include <stdexcept>

namespace formbench {
namespace {
/// Theorem 1: weights cannot change the planner's minimiser where A = [grad f_i] is singular.
/// sigma_min below this (relative to the largest singular value) counts as rank-deficient.
constexpr double kRankDeficientRelative = 1e-6;
}  // namespace

PlanningMethod::PlanningMethod(const MethodParameters& params, const Scene& scene,
                               const TrialSettings& settings, const std::string& observed_true_cost,
                               Eigen::VectorXd weights, Rng rng)
    : params_(params),
      scene_(scene),
      settings_(settings),
      observed_(observed_true_cost),
      planner_(params.planner, BasisSet(params.basis), scene.arena, scene.num_agents()),
      controller_(scene.num_agents(), params.controller),
      static_weights_(weights),
      rng_(rng) {
  const int m = scene.num_agents();
  const int n = static_cast<int>(params.basis.size());
  if (!observed_.empty()) adaptive_.emplace(weights, params.adaptive);
  if (params.certificate_enabled) certificate_.emplace(params.certificate, scene.arena);
  agents_.resize(2, m);
  look_agents_.resize(2, m);
  u_.resize(2, m);
  plan_.resize(2, m);
  certified_.resize(2, scene.num_robots());
  basis_now_.resize(n);
  gradients_.resize(2 * m, n);
  svd_ = Eigen::JacobiSVD<Eigen::MatrixXd>(2 * m, n);
  trace_.desired.resize(2, m);
  trace_.weights = weights;
  trace_.basis = Eigen::VectorXd::Constant(n, NAN);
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

  if (in.step % params_.replan_every_steps == 0) {
    planner_.prepare(agents_, ctx);  // per-plan neighbour sets, so f(x_t) and the plan share them
    planner_.basis().values(agents_, ctx, basis_now_);
    if (in.step == params_.faults.nan_basis_at_step) basis_now_[0] = NAN;
    for (int k = 0; k < basis_now_.size(); ++k)
      if (!std::isfinite(basis_now_[k]))
        throw std::runtime_error("basis function '" + planner_.basis().specs()[k].name +
                                 "' returned a non-finite value at step " + std::to_string(in.step));
    double observed_now = NAN;
    if (adaptive_) {
      observed_now = true_cost_value(evaluate_true_costs(agents_, ctx, settings_.true_costs), observed_);
      adaptive_->observe(observed_now, basis_now_, agents_);  // Algorithm 1, lines 1-7
    }
    const Eigen::VectorXd& w = adaptive_ ? adaptive_->weights() : static_weights_;
    const double surrogate_now = w.dot(basis_now_);
    const FormationPlan& plan = planner_.plan(agents_, ctx, w);  // line 9
    plan_ = plan.positions;
    if (adaptive_) {  // lines 10-19
      const double observed_next =
          adaptive_->validates_at_plan()
              ? true_cost_value(evaluate_true_costs(plan_, ctx, settings_.true_costs), observed_)
              : NAN;  // next_state: c*_{t+1} is the next observe()'s
      adaptive_->validate(surrogate_now, observed_next, plan.surrogate, rng_);
    }
    // Theorem 1 diagnostic at the plan.
    planner_.basis().values_and_gradients(plan_, ctx, basis_now_, gradients_);
    svd_.compute(gradients_);  // preallocated: no allocation per step
    const auto& sv = svd_.singularValues();
    const double sigma = sv.size() ? sv[sv.size() - 1] : 0.0;
    const double largest = sv.size() ? sv[0] : 0.0;
    if (!(sigma > kRankDeficientRelative * std::max(largest, 1e-300))) ++rank_deficient_steps_;
    sigma_min_sum_ += sigma;
    ++plans_;
    trace_.sigma_min = sigma;
    trace_.surrogate = plan.surrogate;
    trace_.weights = w;
    trace_.basis = basis_now_;  // f(plan), from values_and_gradients above
    trace_.observed_true_cost = observed_now;
  }
  trace_.desired = plan_;
  controller_.compute(look_agents_, plan_, leader, leader, in.leader_velocity, u_);
  si.block(0, 1, 2, m) = u_;
  if (certificate_) {
    static const std::vector<Vec2> kNone;
    const CertificateStatus status = certificate_->apply(
        *in.lookahead, si, params_.certificate_obstacle_rows ? scene_.obstacles : kNone, certified_);
    (void)status;  // counted inside the certificate; reported in summary()
    si = certified_;
  }
}

nlohmann::json PlanningMethod::summary() const {
  nlohmann::json j;
  j["weights_final"] = std::vector<double>(trace_.weights.data(), trace_.weights.data() + trace_.weights.size());
  j["basis"] = planner_.basis().names();
  j["plans"] = plans_;
  j["theorem1"] = {{"rank_deficient_plans", rank_deficient_steps_},
                   {"mean_sigma_min", plans_ ? sigma_min_sum_ / plans_ : 0.0}};
  if (adaptive_) {
    const AdaptiveWeightsStats& s = adaptive_->stats();
    j["observed_true_cost"] = observed_;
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
                     {"forgetting_final", adaptive_->forgetting()},
                     {"tau_x_final_m", adaptive_->tau_x_m()}};
  }
  if (certificate_)
    j["certificate"] = {{"calls", certificate_->calls()}, {"infeasible", certificate_->infeasible_count()},
                        {"iteration_limit", certificate_->iteration_limit_count()}};
  return j;
}

}  // namespace formbench
