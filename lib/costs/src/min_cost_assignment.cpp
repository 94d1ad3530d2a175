#include "formbench/costs/min_cost_assignment.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace formbench {

double MinCostAssignment::solve(const Eigen::Ref<const Eigen::MatrixXd>& cost,
                                std::vector<int>& column_of_row) {
  const int n = static_cast<int>(cost.rows());
  const int m = static_cast<int>(cost.cols());
  if (n > m) {
    throw std::invalid_argument("min-cost assignment needs rows <= columns, got " +
                                std::to_string(n) + " x " + std::to_string(m));
  }
  if (!cost.allFinite()) throw std::invalid_argument("min-cost assignment costs must be finite");
  column_of_row.resize(static_cast<size_t>(n));
  if (n == 0) return 0.0;

  const auto sz = [](int k) { return static_cast<size_t>(k); };
  row_potential_.assign(sz(n + 1), 0.0);
  column_potential_.assign(sz(m + 1), 0.0);
  row_of_column_.assign(sz(m + 1), 0);  // 0 = free; row_of_column_[0] is the row being inserted
  previous_column_.assign(sz(m + 1), 0);
  slack_.resize(sz(m + 1));
  visited_.resize(sz(m + 1));
  constexpr double kInfinity = std::numeric_limits<double>::infinity();

  // Insert rows one at a time; each insertion grows a shortest-path tree over the reduced costs
  // cost(r, c) - u_r - v_c >= 0 until it reaches a free column, then flips the path.
  for (int row = 1; row <= n; ++row) {
    row_of_column_[0] = row;
    int column = 0;
    std::fill(slack_.begin(), slack_.end(), kInfinity);
    std::fill(visited_.begin(), visited_.end(), 0);
    do {
      visited_[sz(column)] = 1;
      const int r = row_of_column_[sz(column)];
      double delta = kInfinity;
      int next = 0;
      for (int c = 1; c <= m; ++c) {
        if (visited_[sz(c)]) continue;
        const double reduced = cost(r - 1, c - 1) - row_potential_[sz(r)] - column_potential_[sz(c)];
        if (reduced < slack_[sz(c)]) {
          slack_[sz(c)] = reduced;
          previous_column_[sz(c)] = column;
        }
        if (slack_[sz(c)] < delta) {
          delta = slack_[sz(c)];
          next = c;
        }
      }
      for (int c = 0; c <= m; ++c) {
        if (visited_[sz(c)]) {
          row_potential_[sz(row_of_column_[sz(c)])] += delta;
          column_potential_[sz(c)] -= delta;
        } else {
          slack_[sz(c)] -= delta;
        }
      }
      column = next;
    } while (row_of_column_[sz(column)] != 0);
    do {  // flip the augmenting path back to the start
      const int previous = previous_column_[sz(column)];
      row_of_column_[sz(column)] = row_of_column_[sz(previous)];
      column = previous;
    } while (column != 0);
  }

  double total = 0.0;
  for (int c = 1; c <= m; ++c) {
    const int r = row_of_column_[sz(c)];
    if (r == 0) continue;
    column_of_row[sz(r - 1)] = c - 1;
  }
  // Summed in row order so the total does not depend on the column layout.
  for (int r = 0; r < n; ++r) total += cost(r, column_of_row[sz(r)]);
  return total;
}

}  // namespace formbench
