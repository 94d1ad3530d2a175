#include "formbench/costs/neighbour_selection.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace formbench {
namespace {

size_t sz(Eigen::Index k) { return static_cast<size_t>(k); }

}  // namespace

NeighbourSelection::NeighbourSelection(const NeighbourSpec& spec) : spec_(spec) {
  spec_.validate();
  if (!chosen_per_plan(spec_.kind)) {
    throw std::invalid_argument("a neighbour selection is for kinds assigned and nearest, not " +
                                std::string(to_string(spec_.kind)));
  }
}

bool NeighbourSelection::update(const Eigen::Ref<const Eigen::MatrixXd>& cost) {
  for (Eigen::Index j = 0; j < cost.cols(); ++j) {
    for (Eigen::Index i = 0; i < cost.rows(); ++i) {
      const double c = cost(i, j);
      if (std::isnan(c) || c < 0.0) {
        throw std::invalid_argument("neighbour selection costs must be >= 0 or +inf, got " +
                                    std::to_string(c) + " for agent " + std::to_string(i) +
                                    " and entity " + std::to_string(j));
      }
    }
  }
  const bool sizes_changed =
      !ready_ || cost.rows() != agents_ || cost.cols() != entities_;
  changed_ = sizes_changed;
  if (sizes_changed) {
    agents_ = static_cast<int>(cost.rows());
    entities_ = static_cast<int>(cost.cols());
    owner_.assign(sz(entities_), -1);
    // An agent can take no more than the E entities there are, whatever k is.
    width_ = std::min(spec_.nearest_count, entities_);
    chosen_.assign(sz(agents_) * sz(width_), -1);
    candidate_.assign(sz(width_), -1);
    order_.reserve(sz(entities_));
    pairs_.clear();
    pairs_.reserve(spec_.kind == NeighbourKind::assigned ? sz(entities_) : chosen_.size());
  }
  if (spec_.kind == NeighbourKind::assigned) {
    choose_assignment(cost, sizes_changed);
  } else {
    choose_nearest(cost, sizes_changed);
  }
  ready_ = true;
  if (changed_) {
    ++changes_;
    rebuild_pairs();
  }
  return changed_;
}

void NeighbourSelection::choose_assignment(const Eigen::Ref<const Eigen::MatrixXd>& cost,
                                           bool fresh) {
  const Eigen::Index m = cost.rows();
  const Eigen::Index e = cost.cols();
  if (m == 0 || e == 0) return;  // nothing to assign; owner_ stays all -1
  // A forbidden pair costs more than any assignment of allowed pairs can, so the solver takes
  // one only when no assignment without it exists.
  double largest = 0.0;
  for (Eigen::Index j = 0; j < e; ++j)
    for (Eigen::Index i = 0; i < m; ++i)
      if (std::isfinite(cost(i, j))) largest = std::max(largest, cost(i, j));
  const double forbidden = 1.0 + 2.0 * static_cast<double>(e) * largest;
  const auto pair_cost = [&](int agent, Eigen::Index entity) {
    if (agent < 0) return forbidden;
    const double c = cost(agent, entity);
    return std::isfinite(c) ? c : forbidden;
  };

  const Eigen::Index capacity = (e + m - 1) / m;  // ceil(E / M) slots per agent
  slot_cost_.resize(e, m * capacity);
  for (Eigen::Index s = 0; s < m * capacity; ++s) {
    const int agent = static_cast<int>(s / capacity);
    for (Eigen::Index j = 0; j < e; ++j) slot_cost_(j, s) = pair_cost(agent, j);
  }
  solver_.solve(slot_cost_, slot_of_entity_);
  candidate_owner_.resize(sz(e));
  double candidate_total = 0.0;
  double current_total = 0.0;
  for (Eigen::Index j = 0; j < e; ++j) {
    const int agent = static_cast<int>(slot_of_entity_[sz(j)] / capacity);
    candidate_owner_[sz(j)] = std::isfinite(cost(agent, j)) ? agent : -1;
    candidate_total += pair_cost(candidate_owner_[sz(j)], j);
    current_total += pair_cost(owner_[sz(j)], j);
  }
  if (!fresh && !(candidate_total < current_total - spec_.hysteresis)) return;
  if (candidate_owner_ != owner_) {
    owner_.swap(candidate_owner_);
    changed_ = true;
  }
}

void NeighbourSelection::choose_nearest(const Eigen::Ref<const Eigen::MatrixXd>& cost,
                                        bool fresh) {
  const Eigen::Index m = cost.rows();
  const Eigen::Index e = cost.cols();
  const size_t k = sz(width_);
  for (Eigen::Index i = 0; i < m; ++i) {
    order_.clear();
    for (Eigen::Index j = 0; j < e; ++j)
      if (std::isfinite(cost(i, j))) order_.push_back(static_cast<int>(j));
    const auto take = static_cast<std::ptrdiff_t>(std::min(k, order_.size()));
    std::partial_sort(order_.begin(), order_.begin() + take, order_.end(), [&](int a, int b) {
      return cost(i, a) < cost(i, b) || (cost(i, a) == cost(i, b) && a < b);
    });
    // Each agent's set is kept sorted by entity index (padded with -1), so equal sets compare
    // equal.
    std::fill(candidate_.begin(), candidate_.end(), -1);
    std::copy(order_.begin(), order_.begin() + take, candidate_.begin());
    std::sort(candidate_.begin(), candidate_.begin() + take);
    int* current = chosen_.data() + sz(i) * k;
    if (!fresh) {
      double candidate_total = 0.0;
      double current_total = 0.0;
      for (size_t r = 0; r < k; ++r) {
        if (candidate_[r] >= 0) candidate_total += cost(i, candidate_[r]);
        if (current[r] >= 0) current_total += cost(i, current[r]);
      }
      if (!(candidate_total < current_total - spec_.hysteresis)) continue;
    }
    if (!std::equal(candidate_.begin(), candidate_.end(), current)) {
      std::copy(candidate_.begin(), candidate_.end(), current);
      changed_ = true;
    }
  }
}

void NeighbourSelection::rebuild_pairs() {
  pairs_.clear();
  if (spec_.kind == NeighbourKind::assigned) {
    for (int i = 0; i < agents_; ++i)
      for (int j = 0; j < entities_; ++j)
        if (owner_[sz(j)] == i) pairs_.push_back({i, j});
    return;
  }
  const size_t k = sz(width_);
  for (int i = 0; i < agents_; ++i)
    for (size_t r = 0; r < k; ++r)
      if (const int j = chosen_[sz(i) * k + r]; j >= 0) pairs_.push_back({i, j});
}

}  // namespace formbench
