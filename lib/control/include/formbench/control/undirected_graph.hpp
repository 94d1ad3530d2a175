#pragma once
// UndirectedGraph: the sensing graph of the affine formation (a simple graph on n nodes; node 0
// is the physical leader in the box formation). Edges are stored once, as (i, j) with i < j.
#include <string>
#include <utility>
#include <vector>

namespace formbench {

class UndirectedGraph {
 public:
  explicit UndirectedGraph(int num_nodes);
  static UndirectedGraph complete(int num_nodes);
  /// Wheel on the box: spokes 0-i and the perimeter 1-2-3-4-1 (no diagonals), n = 5.
  static UndirectedGraph box_wheel();

  /// Adds {i, j}; a repeated edge is ignored. Throws std::invalid_argument on i == j or an index
  /// outside [0, n).
  void add_edge(int i, int j);
  /// Removes {i, j} if present.
  void remove_edge(int i, int j);
  bool has_edge(int i, int j) const;

  int num_nodes() const { return num_nodes_; }
  int num_edges() const { return static_cast<int>(edges_.size()); }
  bool is_complete() const { return num_edges() == num_nodes_ * (num_nodes_ - 1) / 2; }
  const std::vector<std::pair<int, int>>& edges() const { return edges_; }
  /// "0-1 0-2 ..." for messages.
  std::string describe() const;

 private:
  void check_node(int i) const;

  int num_nodes_;
  std::vector<std::pair<int, int>> edges_;
  std::vector<char> adjacency_;  ///< n x n, row-major
};

}  // namespace formbench
