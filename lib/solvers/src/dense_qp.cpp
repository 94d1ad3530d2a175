#include "formbench/solvers/dense_qp.hpp"

namespace formbench {

double DenseQp::max_violation(const Eigen::VectorXd& x) const {
  double worst = 0.0;
  if (A_eq.rows() > 0) worst = std::max(worst, (A_eq * x - b_eq).cwiseAbs().maxCoeff());
  if (G.rows() > 0) worst = std::max(worst, (G * x - h).maxCoeff());
  return worst;
}

const char* to_string(QpStatus status) {
  switch (status) {
    case QpStatus::kNotSet: return "not_set";
    case QpStatus::kOptimal: return "optimal";
    case QpStatus::kInfeasible: return "infeasible";
    case QpStatus::kIterationLimit: return "iteration_limit";
    case QpStatus::kNumericalError: return "numerical_error";
  }
  return "unknown";
}

}  // namespace formbench
