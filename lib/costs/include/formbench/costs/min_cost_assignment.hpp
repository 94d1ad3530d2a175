#pragma once
// Minimum-cost assignment of n rows to distinct columns of an n x m cost matrix, n <= m:
//     min over injective c: {0..n-1} -> {0..m-1} of sum_r cost(r, c(r)).
// Solved exactly by the Hungarian method (Kuhn-Munkres with row and column potentials and
// shortest augmenting paths, O(n^2 m)). Ties are broken deterministically (the first column
// reached in index order), so equal inputs give equal assignments.
#include <Eigen/Dense>
#include <vector>

namespace formbench {

class MinCostAssignment {
 public:
  /// Writes the column of each row into column_of_row (resized to n) and returns the total cost.
  /// Throws std::invalid_argument when n > m or a cost is not finite. Allocates only when the
  /// matrix is larger than every earlier one.
  double solve(const Eigen::Ref<const Eigen::MatrixXd>& cost, std::vector<int>& column_of_row);

 private:
  // 1-based workspace of the method (index 0 is the virtual start column).
  std::vector<double> row_potential_, column_potential_, slack_;
  std::vector<int> row_of_column_, previous_column_;
  std::vector<char> visited_;
};

}  // namespace formbench
