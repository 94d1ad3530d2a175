#include "formbench/planner/formation_planner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

namespace formbench {

FormationPlanner::FormationPlanner(const FormationPlannerConfig& config, BasisSet basis,
                                   const Arena& arena, int num_agents)
    : config_(config),
      basis_(std::move(basis)),
      arena_(arena),
      num_agents_(num_agents),
      adam_(config.adam) {
  config_.validate();
  if (num_agents < 1) {
    throw std::invalid_argument("the formation planner needs at least one agent, got " +
                                std::to_string(num_agents));
  }
  if (2.0 * config_.arena_margin_m >= arena.width() ||
      2.0 * config_.arena_margin_m >= arena.height()) {
    throw std::invalid_argument("arena_margin_m " + std::to_string(config_.arena_margin_m) +
                                " leaves no room in a " + std::to_string(arena.width()) + " x " +
                                std::to_string(arena.height()) + " m arena");
  }
  const Eigen::Index n = 2 * static_cast<Eigen::Index>(num_agents);
  const Eigen::Index basis_count = basis_.size();
  x_.setZero(n);
  gradient_.setZero(n);
  values_.setZero(basis_count);
  basis_gradients_.setZero(n, basis_count);
  previous_plan_.setZero(2, num_agents);
  plan_.positions.setZero(2, num_agents);
  plan_.basis_values.setZero(basis_count);
  plan_.basis_gradients.setZero(n, basis_count);
  adam_.reset(n);
}

void FormationPlanner::start_like(const FormationPlanner& other) {
  if (other.num_agents_ != num_agents_) {
    throw std::invalid_argument("formation planner built for " + std::to_string(num_agents_) +
                                " agents cannot start like one of " + std::to_string(other.num_agents_));
  }
  previous_plan_ = other.previous_plan_;
  previous_payload_ = other.previous_payload_;
  has_previous_plan_ = other.has_previous_plan_;
  adam_.copy_state(other.adam_);
}

void FormationPlanner::project_into_arena(Eigen::Ref<Eigen::VectorXd> x) const {
  const double margin = config_.arena_margin_m;
  for (Eigen::Index i = 0; i < x.size(); i += 2) {
    x(i) = std::clamp(x(i), arena_.x_min + margin, arena_.x_max - margin);
    x(i + 1) = std::clamp(x(i + 1), arena_.y_min + margin, arena_.y_max - margin);
  }
}

const FormationPlan& FormationPlanner::plan(const Eigen::Ref<const Eigen::Matrix2Xd>& agents,
                                            const CostContext& context,
                                            const Eigen::Ref<const Eigen::VectorXd>& weights) {
  if (agents.cols() != num_agents_) {
    throw std::invalid_argument("formation planner built for " + std::to_string(num_agents_) +
                                " agents was given " + std::to_string(agents.cols()));
  }
  if (weights.size() != basis_.size()) {
    throw std::invalid_argument("formation planner has " + std::to_string(basis_.size()) +
                                " basis functions but was given " +
                                std::to_string(weights.size()) + " weights");
  }
  for (Eigen::Index i = 0; i < weights.size(); ++i) {
    if (!std::isfinite(weights(i)) || weights(i) < 0.0) {
      throw std::invalid_argument("formation planner weight " + std::to_string(i) +
                                  " must be finite and >= 0, got " + std::to_string(weights(i)));
    }
  }

  prepare(agents, context);
  const Eigen::Index n = x_.size();
  const WarmStart start = config_.adam.warm_start;
  if (start != WarmStart::kCurrentPositions && has_previous_plan_) {
    x_ = Eigen::Map<const Eigen::VectorXd>(previous_plan_.data(), n);
    if (start == WarmStart::kPreviousPlanShifted) {
      // The formation travels with the payload: start where the old plan would be now.
      const Vec2 moved = context.payload - previous_payload_;
      for (Eigen::Index j = 0; j < num_agents_; ++j) x_.segment<2>(2 * j) += moved;
    }
  } else {
    for (Eigen::Index j = 0; j < agents.cols(); ++j) x_.segment<2>(2 * j) = agents.col(j);
  }
  project_into_arena(x_);
  // Carried moments continue from the previous call (its first call starts them at zero).
  if (!config_.adam.carry_moments || !has_previous_plan_) adam_.reset(n);

  const Eigen::Map<const Eigen::Matrix2Xd> x_positions(x_.data(), 2, num_agents_);
  double best = std::numeric_limits<double>::infinity();
  const int iterations = config_.adam.iterations;
  const double tolerance = config_.adam.tolerance_m;  // 0: the fixed count
  int small_steps = 0;                                 // consecutive steps below tolerance
  plan_.iterations = 0;
  for (int k = 0; k <= iterations; ++k) {
    basis_.values_and_gradients(x_positions, context, values_, basis_gradients_);
    const double surrogate = weights.dot(values_);
    // Converged: the last `patience` steps each moved no coordinate by more than the tolerance,
    // so the iterate just evaluated is the last one worth evaluating.
    const bool last = k == iterations || (tolerance > 0.0 && small_steps >= config_.adam.patience);
    if (!last) gradient_.noalias() = basis_gradients_ * weights;
    if (k == 0 || surrogate < best) {
      best = surrogate;
      plan_.positions = x_positions;
      plan_.basis_values = values_;
      // A at the plan, so callers need not evaluate it again: a swap of buffers, not a copy
      // (basis_gradients_ is overwritten by the next evaluation anyway).
      plan_.basis_gradients.swap(basis_gradients_);
      plan_.surrogate = surrogate;
      plan_.best_iteration = k;
    }
    if (last) break;
    const double move = adam_.step(x_, gradient_);
    small_steps = move <= tolerance ? small_steps + 1 : 0;
    ++plan_.iterations;
    project_into_arena(x_);
  }
  previous_plan_ = plan_.positions;
  previous_payload_ = context.payload;
  has_previous_plan_ = true;
  return plan_;
}

}  // namespace formbench
