#pragma once
// DenseQp: the small convex quadratic programs formbench solves (barrier certificate, weight fits).
//
//   minimize    1/2 x^T H x + f^T x
//   subject to  A_eq x = b_eq,   G x <= h
//
// The formulation knows no solver: QpSolver implementations (the exact Goldfarb-Idnani dual
// active-set method, and Ipopt behind an adapter) take it and return a QpResult.
#include <Eigen/Dense>
#include <string>
#include <vector>

namespace formbench {

struct DenseQp {
  Eigen::MatrixXd H;     ///< n x n, symmetric positive definite for the exact solver
  Eigen::VectorXd f;     ///< n
  Eigen::MatrixXd A_eq;  ///< m_eq x n (may have 0 rows)
  Eigen::VectorXd b_eq;  ///< m_eq
  Eigen::MatrixXd G;     ///< m_in x n (may have 0 rows)
  Eigen::VectorXd h;     ///< m_in

  int num_variables() const { return static_cast<int>(f.size()); }
  /// Objective 1/2 x'Hx + f'x.
  double objective(const Eigen::VectorXd& x) const { return 0.5 * x.dot(H * x) + f.dot(x); }
  /// Largest constraint violation of x (0 when feasible).
  double max_violation(const Eigen::VectorXd& x) const;
};

enum class QpStatus { kNotSet, kOptimal, kInfeasible, kIterationLimit, kNumericalError };
const char* to_string(QpStatus status);

struct QpResult {
  QpStatus status = QpStatus::kNotSet;
  Eigen::VectorXd x;
  double objective = 0.0;
  int iterations = 0;
  std::string message;  ///< solver-specific detail (Ipopt's own return code as text)
  bool ok() const { return status == QpStatus::kOptimal; }
};

}  // namespace formbench
