#pragma once
// The symmetric eigenvalue problem and the SVD as plain functions: Eigen's solvers are class
// templates that cost several seconds of compile time in every translation unit that uses them,
// so the library's eigenvalue checks (stress_matrix.cpp, stress_check.cpp) and the tests'
// references call these instead (only the eigenvector step of stress_matrix.cpp's search uses
// Eigen's solver directly; in the unity build it shares the same instantiation).
#include <Eigen/Core>

namespace formbench {

/// Eigenvalues of the symmetric matrix m (its lower triangle is read), ascending.
Eigen::VectorXd symmetric_eigenvalues(const Eigen::MatrixXd& m);

/// Singular values of a, descending, and its full left singular vectors U (Jacobi SVD).
struct LeftSingular {
  Eigen::VectorXd values;
  Eigen::MatrixXd u;
};
LeftSingular left_singular(const Eigen::MatrixXd& a);

}  // namespace formbench
