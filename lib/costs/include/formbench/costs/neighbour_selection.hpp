#pragma once
// NeighbourSelection: the neighbour sets N_i of the readings `assigned` and `nearest`
// (neighbour_weight.hpp), chosen from the agents' positions once per plan and then held fixed,
// so the basis function is smooth during Adam's iterations (docs/notes/readings.md).
//
// The input is a cost matrix C (M agents x E entities): C(i, j) >= 0 is how badly agent i suits
// entity j (the basis function decides: a distance, or a line-of-sight term); +inf marks a pair
// that may not be chosen (an agent and itself). The output is a list of (agent, entity) pairs.
//   assigned: every entity goes to exactly one agent, each agent takes at most ceil(E / M)
//             entities, and the total cost is minimal (min-cost assignment, rectangular when
//             E != M: agent i is split into ceil(E/M) identical slots). With E <= M each agent
//             watches at most one entity; with E > M the load is as even as it can be.
//             Forbidden pairs are used only when nothing else is feasible, and then dropped.
//   nearest:  each agent takes its k lowest-cost entities (fewer if fewer are allowed); ties go
//             to the lower entity index.
// Hysteresis h >= 0 (against chattering between plans): a new choice replaces the current one
// only when it is cheaper, at the new costs, by more than h: for assigned, the total over all
// entities; for nearest, each agent's own total. The first update, or one whose sizes differ
// from the current choice's, always takes the new choice.
#include <Eigen/Dense>
#include <span>
#include <vector>

#include "formbench/costs/min_cost_assignment.hpp"
#include "formbench/costs/neighbour_weight.hpp"

namespace formbench {

struct NeighbourPair {
  int agent = 0;
  int entity = 0;
  bool operator==(const NeighbourPair&) const = default;
};

class NeighbourSelection {
 public:
  /// Throws std::invalid_argument unless spec is valid and of kind assigned or nearest.
  explicit NeighbourSelection(const NeighbourSpec& spec);

  /// Choose the pairs from cost (M x E, entries finite >= 0 or +inf). Returns true when the
  /// choice changed. Allocates only when M or E grow.
  bool update(const Eigen::Ref<const Eigen::MatrixXd>& cost);

  /// True after the first update.
  bool ready() const { return ready_; }
  int agents() const { return agents_; }
  int entities() const { return entities_; }
  /// The chosen pairs, ordered by agent, then entity.
  std::span<const NeighbourPair> pairs() const { return pairs_; }
  /// Number of updates that changed the choice (the first one included).
  long changes() const { return changes_; }

 private:
  // `fresh`: no earlier choice of these sizes, so take the new one without hysteresis.
  void choose_assignment(const Eigen::Ref<const Eigen::MatrixXd>& cost, bool fresh);
  void choose_nearest(const Eigen::Ref<const Eigen::MatrixXd>& cost, bool fresh);
  void rebuild_pairs();

  NeighbourSpec spec_;
  bool ready_ = false;
  int agents_ = 0;
  int entities_ = 0;
  long changes_ = 0;
  bool changed_ = false;
  // assigned: owner_[j] = agent of entity j (-1: none); nearest: chosen_[i * width_ + r] =
  // entity (-1: none), width_ = min(k, E).
  int width_ = 0;
  std::vector<int> owner_, candidate_owner_;
  std::vector<int> chosen_, candidate_;
  std::vector<int> order_;
  std::vector<int> slot_of_entity_;
  Eigen::MatrixXd slot_cost_;  // E x (M * capacity), forbidden pairs made finite
  MinCostAssignment solver_;
  std::vector<NeighbourPair> pairs_;
};

}  // namespace formbench
